#version 460
// Shadow-volume triangles in homogeneous world coordinates: w = 1 on the surface and the light
// caps, w = 0 for the points at infinity of the sides and dark caps.
layout(location = 0) in vec4 position;

layout(push_constant) uniform View { mat4 viewProjection; } view;

void main() { gl_Position = view.viewProjection * position; }
