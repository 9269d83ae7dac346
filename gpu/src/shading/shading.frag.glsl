#version 460
#extension GL_GOOGLE_include_directive : require
// Deferred shading as a fragment pass (glsl/shaded_pixel.glslh): one fragment per pixel of
// shading.vert.glsl's triangle, into the shaded image as colour attachment 0.
layout(location = 0) out vec4 shaded;

#include "shaded_pixel.glslh"

void main() { shaded = shadedPixel(ivec2(gl_FragCoord.xy)); }
