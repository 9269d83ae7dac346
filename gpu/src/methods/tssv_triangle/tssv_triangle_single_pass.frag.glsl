#version 460
#extension GL_GOOGLE_include_directive : require
#include "tssv_triangle_face_depth.glslh"

void main() { writeFaceDepth(); }
