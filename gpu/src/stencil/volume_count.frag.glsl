#version 460
#extension GL_GOOGLE_include_directive : require
// The float counter's volume fragment: what the stencil operations of countingState() add, as a
// colour that the pipeline's additive blending sums. Z-fail counts faces behind the sample (their
// fragments pass the pipeline's inverted depth test): back +1, front -1; z-pass those in front:
// front +1, back -1.
#include "volume_count.glslh"

void main() { writeVolumeCount(); }
