#version 460
// Shadow-map pass: world positions go to the geometry shader, which projects them per layer.
layout(location = 0) in vec3 position;
layout(location = 0) out vec3 world;

void main() {
  world = position;
  gl_Position = vec4(position, 1.0);
}
