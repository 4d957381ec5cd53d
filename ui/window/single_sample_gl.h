#pragma once
// FLTK 1.3's FL_OPENGL3 path picks the GLX framebuffer config with the MOST samples per pixel
// (Fl_Gl_Choice.cxx, gl3_getvisual). Under Mesa's llvmpipe a 4x multisampled window costs
// two to five times a plain one (measured: clear + swap at 1280x720, 75 vs 1600 frames/s),
// which would sink the viewer's frame rate. This module narrows glXChooseFBConfig's answer to
// single-sample configs, so FLTK still creates its 3.3+ core context, without multisampling.

namespace glance::ui {

// Turns the filter on (the default) or off; GLANCE_GL_MULTISAMPLE=1 in the environment turns it
// off at start-up, for GPUs where multisampling is cheap. Call before the first window shows.
void set_single_sample_gl(bool on);
// Whether the filter is on.
bool single_sample_gl();

}  // namespace glance::ui
