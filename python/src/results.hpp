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

namespace sombra::python {

namespace py = pybind11;

struct Result {
  std::string method;
  py::list masks;   // per light: uint8 (H, W), 1 lit, 0 shadow, row 0 at the top
  py::array image;  // uint8 (H, W, 3): the shaded image
  py::dict stageMs;
  py::dict memoryBytes;
  std::string device;  // "" for the CPU methods
  std::shared_ptr<GBuffer> gbuffer;
};

// Needs the GIL. `stageMs` maps stage names to milliseconds, `memoryBytes` owners to bytes.
Result makeResult(const std::string& method, GBuffer&& gbuffer, std::vector<std::vector<uint8_t>>&& masks,
                  Image&& shaded, py::dict stageMs, py::dict memoryBytes, const std::string& device);

}  // namespace sombra::python
