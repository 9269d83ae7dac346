#version 460
// gpu_shared_pipelines_test's probe: writes its specialization constant into the first `count`
// words of `words`, so that which pipeline ran shows in the buffer.
layout(local_size_x = 64) in;

layout(constant_id = 0) const uint kWord = 1u;

layout(set = 0, binding = 0, std430) writeonly buffer Words { uint words[]; };
layout(set = 0, binding = 1, std430) readonly buffer Unused { uint unused[]; };

layout(push_constant) uniform Constants { uint count; } pc;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i < pc.count) words[i] = kWord;
}
