#version 460
// The vertex stage of volume draws whose later stages pull their geometry from storage buffers by
// primitive ID: there is nothing to pass on.
void main() {}
