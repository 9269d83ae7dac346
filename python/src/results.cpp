// The G-buffer and the result of a render, with NumPy views of their buffers.
#include "results.hpp"

#include <utility>

#include "arrays.hpp"
#include "bindings.hpp"

namespace sombra::python {

static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "G-buffer vectors are read as (H, W, 3) floats");

Result makeResult(const std::string& method, const Camera& camera, const std::vector<glm::vec4>& lights,
                  Rendered&& rendered, py::dict stageMs, py::dict memoryBytes, const std::string& device) {
  Result r;
  r.method = method;
  r.camera = camera;
  for (const glm::vec4& l : lights) r.lights.append(py::make_tuple(l.x, l.y, l.z, l.w));
  const py::ssize_t height = rendered.gbuffer.height, width = rendered.gbuffer.width;
  for (std::vector<uint8_t>& mask : rendered.masks) r.masks.append(owningArray(std::move(mask), {height, width}));
  for (const uint64_t count : rendered.redecidedPixels) r.redecidedPixels.append(count);
  Image& shaded = rendered.shaded;
  r.image = owningArray(std::move(shaded.pixels), {py::ssize_t(shaded.height), py::ssize_t(shaded.width), 3});
  r.stageMs = std::move(stageMs);
  r.memoryBytes = std::move(memoryBytes);
  r.device = device;
  r.gbuffer = std::make_shared<GBuffer>(std::move(rendered.gbuffer));
  return r;
}

void bindResults(py::module_& m) {
  py::class_<GBuffer, std::shared_ptr<GBuffer>>(m, "GBuffer",
                                                "The surface sample of every pixel: what its primary ray hit; read only.")
      .def_readonly_static("NO_HIT", &GBuffer::kNoHit)
      .def_property_readonly("width", [](const GBuffer& g) { return g.width; })
      .def_property_readonly("height", [](const GBuffer& g) { return g.height; })
      .def_property_readonly(
          "positions",
          [](const py::object& self) {
            const GBuffer& g = self.cast<const GBuffer&>();
            return readOnlyView(reinterpret_cast<const float*>(g.position.data()),
                                {py::ssize_t(g.height), py::ssize_t(g.width), 3}, self);
          },
          "float32 (H, W, 3), world space; zero on the background")
      .def_property_readonly(
          "normals",
          [](const py::object& self) {
            const GBuffer& g = self.cast<const GBuffer&>();
            return readOnlyView(reinterpret_cast<const float*>(g.normal.data()),
                                {py::ssize_t(g.height), py::ssize_t(g.width), 3}, self);
          },
          "float32 (H, W, 3), unit geometric normals facing the camera; zero on the background")
      .def_property_readonly(
          "triangles",
          [](const py::object& self) {
            const GBuffer& g = self.cast<const GBuffer&>();
            return readOnlyView(g.triangle.data(), {py::ssize_t(g.height), py::ssize_t(g.width)}, self);
          },
          "uint32 (H, W), the scene triangle of each pixel; NO_HIT on the background");

  py::class_<Result>(m, "Result", "What a method produced for one view.")
      .def_readonly("method", &Result::method)
      .def_property_readonly("camera", [](const Result& r) { return r.camera; }, "the view's camera")
      .def_readonly("lights", &Result::lights, "the view's lights, (x, y, z, w) each")
      .def_readonly("masks", &Result::masks, "per light, uint8 (H, W): 1 lit, 0 shadow, row 0 at the top")
      .def_readonly("redecided_pixels", &Result::redecidedPixels,
                    "per light, the pixels the method left in doubt and the exact referee decided")
      .def_readonly("image", &Result::image, "uint8 (H, W, 3): the shaded image")
      .def_readonly("stage_ms", &Result::stageMs, "the stages' times in milliseconds")
      .def_readonly("memory_bytes", &Result::memoryBytes, "bytes of the buffers and images, by owner")
      .def_readonly("device", &Result::device, "the Vulkan device; \"\" for rt-cpu")
      .def_readonly("gbuffer", &Result::gbuffer, "the samples the masks are of")
      .def("__repr__", [](const Result& r) {
        return "<sombra.Result " + r.method + ", " + std::to_string(py::len(r.masks)) + " masks>";
      });
}

}  // namespace sombra::python
