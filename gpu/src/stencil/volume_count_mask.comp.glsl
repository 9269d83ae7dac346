#version 460
// The float counter's mask: a surface sample is lit where no volume holds it (count 0); the
// background stays lit.
layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, r32f) uniform readonly image2D counts;
layout(set = 0, binding = 1, r32ui) uniform readonly uimage2D triangles;
layout(set = 0, binding = 2, r8) uniform writeonly image2DArray mask;

layout(push_constant) uniform Parameters { uint maskLayer; } pc;

const uint kNoHit = 0xffffffffu;

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, imageSize(counts)))) return;
  bool shadowed = imageLoad(triangles, pixel).r != kNoHit && imageLoad(counts, pixel).r != 0.0;
  imageStore(mask, ivec3(pixel, pc.maskLayer), vec4(shadowed ? 0.0 : 1.0));
}
