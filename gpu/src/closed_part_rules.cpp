#include "closed_part_rules.hpp"

#include <algorithm>

#include "glsl/closed_part_rules.h"

namespace sombra::gpu {
namespace {

static_assert(ClosedParts::kNoPart == glsl::kNoClosedPart);

constexpr size_t kCachedLights = 8;  // a frame's lights are decided once

// Room for the rules of as many parts as triangles, so that the estimate is exact.
uint64_t partOfBytes(uint64_t triangles) { return sizeof(uint32_t) * std::max<uint64_t>(triangles, 1); }
uint64_t ruleWords(uint64_t parts) { return std::max<uint64_t>((parts + glsl::kRulesPerWord - 1) / glsl::kRulesPerWord, 1); }

}  // namespace

ClosedPartRules::ClosedPartRules(const Context& context, SceneResources& scene, bool enabled) {
  std::vector<uint32_t> partOf(std::max<size_t>(scene.triangleCount(), 1), glsl::kNoClosedPart);
  if (enabled && scene.closedParts().eligibleTriangleCount() > 0) {
    parts_ = &scene.closedParts();
    std::copy(parts_->partOf().begin(), parts_->partOf().end(), partOf.begin());
  }
  partOf_ = context.uploadBuffer(partOf.data(), sizeof(uint32_t) * partOf.size(), vk::BufferUsageFlagBits::eStorageBuffer,
                                 "closed parts");
  rules_ = context.createBuffer(sizeof(uint32_t) * ruleWords(scene.triangleCount()),
                                vk::BufferUsageFlagBits::eStorageBuffer | vk::BufferUsageFlagBits::eTransferDst,
                                Memory::DeviceLocal, "closed-part rules");
}

uint64_t ClosedPartRules::memoryEstimate(uint64_t triangles) {
  return partOfBytes(triangles) + sizeof(uint32_t) * ruleWords(triangles);
}

void ClosedPartRules::record(vk::CommandBuffer cmd, const glm::vec4& worldLight, vk::PipelineStageFlags2 readers) {
  if (!parts_ && cleared_) return;
  using Stage = vk::PipelineStageFlagBits2;
  using Access = vk::AccessFlagBits2;
  // The previous light's readers are done with the rules.
  memoryBarrier(cmd, readers, Access::eShaderStorageRead, Stage::eTransfer, Access::eTransferWrite);
  if (parts_) {
    const std::vector<uint32_t>& words = rulesFor(worldLight);
    constexpr size_t kUpdateWords = 65536 / sizeof(uint32_t);  // vkCmdUpdateBuffer's limit
    for (size_t first = 0; first < words.size(); first += kUpdateWords)
      cmd.updateBuffer<uint32_t>(*rules_.buffer, sizeof(uint32_t) * first,
                                 vk::ArrayProxy<const uint32_t>(uint32_t(std::min(kUpdateWords, words.size() - first)),
                                                                words.data() + first));
    cleared_ = false;
  } else {
    cmd.fillBuffer(*rules_.buffer, 0, VK_WHOLE_SIZE, glsl::kKeepAll);
    cleared_ = true;
  }
  memoryBarrier(cmd, Stage::eTransfer, Access::eTransferWrite, readers, Access::eShaderStorageRead);
}

void ClosedPartRules::positionsMoved() {
  parts_ = nullptr;
  cache_.clear();
}

// The rules for a world light, packed as closed_part_rules.glslh reads them.
const std::vector<uint32_t>& ClosedPartRules::rulesFor(const glm::vec4& light) {
  for (const auto& [cached, words] : cache_)
    if (cached == light) return words;
  const std::vector<ClosedPartKeep> keep = parts_->keep(light);
  std::vector<uint32_t> words(ruleWords(keep.size()), 0);
  for (size_t p = 0; p < keep.size(); ++p) {
    const uint32_t rule = keep[p] == ClosedPartKeep::lightFacing  ? glsl::kKeepLightFacing
                          : keep[p] == ClosedPartKeep::facingAway ? glsl::kKeepFacingAway
                                                                  : glsl::kKeepAll;
    words[p / glsl::kRulesPerWord] |= rule << (2 * (p % glsl::kRulesPerWord));
  }
  if (cache_.size() == kCachedLights) cache_.pop_front();
  cache_.emplace_back(light, std::move(words));
  return cache_.back().second;
}

}  // namespace sombra::gpu
