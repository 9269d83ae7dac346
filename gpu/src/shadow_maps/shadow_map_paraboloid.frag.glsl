#version 460
// Dual-paraboloid maps clip against the hemisphere in the fragment stage (Sec. 4.2): a triangle
// that crosses the paraboloid's base plane keeps only its fragments in front of it.
layout(location = 0) in float hemisphere;

void main() {
  if (hemisphere < 0.0) discard;
}
