#pragma once
// sombra methods' report: every method's traits and whether a device runs it.
#include <nlohmann/json.hpp>

#include "sombra/gpu/renderer.hpp"

namespace sombra::cli {

// What `sombra methods --json` prints for `renderer`'s device: "device", "ofts_coverage"
// and "methods", one entry per method of gpu::methodTraits() in order.
nlohmann::json methodsReport(const gpu::Renderer& renderer);

}  // namespace sombra::cli
