#version 460
// Shadow-volume fragments only run the depth test and the stencil operations; an empty fragment
// stage keeps every rasterizer running them.
void main() {}
