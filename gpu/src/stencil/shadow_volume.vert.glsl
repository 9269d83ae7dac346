#version 460
#extension GL_GOOGLE_include_directive : require
// Shadow-volume triangles in homogeneous world coordinates: w = 1 on the surface and the light
// caps, w = 0 for the points at infinity of the sides and dark caps.
layout(location = 0) in vec4 position;

#include "stencil/volume_view.h"

#include "side_clip.glslh"

void main() {
  gl_Position = view.viewProjection * position;
  clipToScene(position, view.clip.low, view.clip.high);
}
