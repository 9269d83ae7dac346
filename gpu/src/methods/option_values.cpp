#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "sombra/gpu/renderer.hpp"
#include "sombra/util/error.hpp"

namespace sombra::gpu {
namespace {

using O = MethodOption;

std::vector<float> parseNumbers(const std::string& flag, const std::string& text) {
  std::vector<float> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    size_t used = 0;
    float v = 0.0f;
    try {
      v = std::stof(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(v))
      throw InputError(flag, fmt::format("'{}' is not a finite number", item));
    values.push_back(v);
  }
  return values;
}

float parseNumber(const std::string& flag, const std::string& text) {
  const std::vector<float> v = parseNumbers(flag, text);
  if (v.size() != 1) throw InputError(flag, fmt::format("expected one number, got '{}'", text));
  return v.front();
}

// `text` as a whole number of at most `digits` decimal digits (so that it fits its field), or
// InputError(flag, ...) naming the `unit` it counts.
uint64_t parseWholeNumber(const std::string& flag, const std::string& text, size_t digits, const char* unit) {
  if (text.empty() || text.size() > digits || text.find_first_not_of("0123456789") != std::string::npos)
    throw InputError(flag, fmt::format("expected a whole number of {}, got '{}'", unit, text));
  return std::stoull(text);
}

std::string choice(MethodOption option, const std::string& value) {
  const OptionSchema& schema = optionSchema(option);
  for (const std::string& c : schema.choices)
    if (c == value) return value;
  throw InputError(schema.flag, fmt::format("'{}' is none of {}", value, fmt::join(schema.choices, ", ")));
}

}  // namespace

std::string optionValue(const MethodOptions& options, MethodOption option) {
  switch (option) {
    case O::Counting: return options.counting;
    case O::RtRebuild: return options.rebuildEveryFrame ? "every-frame" : "once";
    case O::Algorithm: return options.algorithm;
    case O::Kernel: return options.kernel;
    case O::VolumeCounter: return options.volumeCounter;
    case O::SmSize: return fmt::format("{}", options.smSize);
    case O::SmDepthFormat: return options.smDepthFormat;
    case O::DepthBias: return fmt::format("{}", options.depthBias);
    case O::SlopeBias: return fmt::format("{}", options.slopeBias);
    case O::NormalOffset: return fmt::format("{}", options.normalOffset);
    case O::SpotDirection: {
      if (!options.spotDirection) return "";
      const glm::vec3& d = *options.spotDirection;
      return fmt::format("{},{},{}", d.x, d.y, d.z);
    }
    case O::SpotFov: return fmt::format("{}", options.spotFovDegrees);
    case O::CubeCulling: return options.cubeCulling;
    case O::ParaboloidCulling: return options.paraboloidCulling;
    case O::PtsvBranching: return std::to_string(options.ptsvBranching);
    case O::CptsvMemoryReduction: return options.cptsvMemoryReduction;
    case O::MemoryBudget: return std::to_string(options.memoryBudgetMiB);
    case O::DpsvTraversal: return options.dpsvTraversal;
    case O::DpsvCoherent: return options.dpsvCoherent ? "on" : "off";
    case O::DpmSize: return std::to_string(options.dpmSize);
    case O::OftsSize: return std::to_string(options.oftsSize);
    case O::HssvIds: return options.hssvIds;
    case O::GBufferPlanes: return options.gbufferPlanes;
    case O::ShadingGroup: return options.shadingGroup;
    case O::Extrusion: return options.extrusion;
    case O::Scissor: return options.scissor;
    case O::OftsDepthBound: return options.oftsDepthBound ? "on" : "off";
    case O::OftsCoverage: return options.oftsCoverage;
    case O::OftsHeatSize: return std::to_string(options.oftsHeatSize);
    case O::OftsReprojectionThreshold: return std::to_string(options.oftsReprojectionThreshold);
  }
  throw std::logic_error("unknown method option");
}

void setOptionValue(MethodOptions& options, MethodOption option, const std::string& value) {
  const std::string& flag = optionSchema(option).flag;
  switch (option) {
    case O::Counting: options.counting = choice(option, value); return;
    case O::RtRebuild: options.rebuildEveryFrame = choice(option, value) == "every-frame"; return;
    case O::Algorithm: options.algorithm = choice(option, value); return;
    case O::Kernel: options.kernel = choice(option, value); return;
    case O::VolumeCounter: options.volumeCounter = choice(option, value); return;
    case O::SmSize: options.smSize = uint32_t(parseWholeNumber(flag, value, 9, "texels")); return;
    case O::SmDepthFormat: options.smDepthFormat = choice(option, value); return;
    case O::DepthBias: options.depthBias = parseNumber(flag, value); return;
    case O::SlopeBias: options.slopeBias = parseNumber(flag, value); return;
    case O::NormalOffset: options.normalOffset = parseNumber(flag, value); return;
    case O::SpotDirection: {
      if (value.empty()) {
        options.spotDirection.reset();
        return;
      }
      const std::vector<float> v = parseNumbers(flag, value);
      if (v.size() != 3) throw InputError(flag, fmt::format("expected x,y,z, got '{}'", value));
      const glm::vec3 d(v[0], v[1], v[2]);
      if (!(glm::length(d) > 0.0f)) throw InputError(flag, "the spot direction has zero length");
      options.spotDirection = d;
      return;
    }
    case O::SpotFov: options.spotFovDegrees = parseNumber(flag, value); return;
    case O::CubeCulling: options.cubeCulling = choice(option, value); return;
    case O::ParaboloidCulling: options.paraboloidCulling = choice(option, value); return;
    case O::PtsvBranching: options.ptsvBranching = uint32_t(std::stoul(choice(option, value))); return;
    case O::CptsvMemoryReduction: options.cptsvMemoryReduction = choice(option, value); return;
    case O::MemoryBudget: options.memoryBudgetMiB = parseWholeNumber(flag, value, 12, "MiB"); return;
    case O::DpsvTraversal: options.dpsvTraversal = choice(option, value); return;
    case O::DpsvCoherent: options.dpsvCoherent = choice(option, value) == "on"; return;
    case O::GBufferPlanes: options.gbufferPlanes = choice(option, value); return;
    case O::ShadingGroup: options.shadingGroup = choice(option, value); return;
    case O::DpmSize: options.dpmSize = uint32_t(parseWholeNumber(flag, value, 9, "texels")); return;
    case O::OftsSize: options.oftsSize = uint32_t(parseWholeNumber(flag, value, 9, "texels")); return;
    case O::HssvIds: options.hssvIds = choice(option, value); return;
    case O::Extrusion: options.extrusion = choice(option, value); return;
    case O::Scissor: options.scissor = choice(option, value); return;
    case O::OftsDepthBound: options.oftsDepthBound = choice(option, value) == "on"; return;
    case O::OftsCoverage: options.oftsCoverage = choice(option, value); return;
    case O::OftsHeatSize: options.oftsHeatSize = uint32_t(parseWholeNumber(flag, value, 9, "texels")); return;
    case O::OftsReprojectionThreshold:
      options.oftsReprojectionThreshold = uint32_t(parseWholeNumber(flag, value, 9, "samples"));
      return;
  }
  throw std::logic_error("unknown method option");
}

}  // namespace sombra::gpu
