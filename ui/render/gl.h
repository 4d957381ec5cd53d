#pragma once
// The GL 3.3 core API as loaded by glad. Include this instead of <GL/gl.h> in renderer internals;
// public headers of ui/render never include it, so window code may use FLTK's GL headers freely.

#include <glad/gl.h>
