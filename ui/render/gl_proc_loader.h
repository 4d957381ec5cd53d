#pragma once
// How the renderer finds GL functions: the caller passes the context's proc-address lookup
// (glXGetProcAddressARB in a GLX window, OSMesaGetProcAddress offscreen), never a global loader.

namespace glance::render {

// A GL function pointer, as returned by glXGetProcAddress / OSMesaGetProcAddress.
using GlProc = void (*)();

// Looks up a GL function by name in the current context; returns null when it is missing.
// glXGetProcAddressARB takes `const GLubyte*`: wrap it in a lambda that casts the name.
using GlProcLoader = GlProc (*)(const char* name);

}  // namespace glance::render
