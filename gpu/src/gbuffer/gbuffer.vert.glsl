#version 460
// G-buffer pass: the whole triangle soup in one draw, so gl_PrimitiveID is the scene triangle.
layout(location = 0) in vec3 position;

layout(push_constant) uniform View {
  mat4 viewProjection;
  vec4 origin;
  vec4 forward;
  vec4 right;
  vec4 up;
} view;

void main() { gl_Position = view.viewProjection * vec4(position, 1.0); }
