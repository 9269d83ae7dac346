#pragma once
// What a method produced for one view, as Python sees it: NumPy arrays that own the masks and the
// shaded image (moved out of the rendering, no copy), and the G-buffer they were computed on.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "sombra/image/gbuffer.hpp"
#include "sombra/image/image.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra::python {

namespace py = pybind11;

struct Result {
  std::string method;
  Camera camera;    // the view's
  py::list lights;  // (x, y, z, w) each
  py::list masks;   // per light: uint8 (H, W), 1 lit, 0 shadow, row 0 at the top
  py::list redecidedPixels;  // per light: the pixels the method doubted and the referee decided
  py::array image;  // uint8 (H, W, 3): the shaded image
  py::dict stageMs;
  py::dict memoryBytes;
  std::string device;  // "" for the CPU methods
  std::shared_ptr<GBuffer> gbuffer;
};

// What `method` rendered of `camera` and `lights`. Needs the GIL. `stageMs` maps stage names to
// milliseconds, `memoryBytes` owners to bytes.
struct Rendered {
  GBuffer gbuffer;
  std::vector<std::vector<uint8_t>> masks;
  std::vector<uint64_t> redecidedPixels;
  Image shaded;
};
Result makeResult(const std::string& method, const Camera& camera, const std::vector<glm::vec4>& lights,
                  Rendered&& rendered, py::dict stageMs, py::dict memoryBytes, const std::string& device);

}  // namespace sombra::python
