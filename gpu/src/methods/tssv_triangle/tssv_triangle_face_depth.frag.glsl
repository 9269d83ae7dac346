#version 460
// The per-triangle methods' fragment stage: the depth their evaluation stage gives the face.
#extension GL_GOOGLE_include_directive : require
#include "tssv_triangle_face_depth.glslh"

void main() { writeFaceDepth(); }
