// The G-buffer and the result of a render, with NumPy views of their buffers.
#include "results.hpp"

#include <utility>

#include <fmt/format.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "sombra/util/error.hpp"

namespace sombra::python {

static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "G-buffer vectors are read as (H, W, 3) floats");

namespace {

// A G-buffer of the caller's: triangle IDs (H, W), and optionally positions and normals (H, W, 3).
std::shared_ptr<GBuffer> gbufferFromArrays(const py::object& triangles, const py::object& positions,
                                           const py::object& normals) {
  const py::array ids = py::array::ensure(triangles);
  if (!ids || (ids.dtype().kind() != 'i' && ids.dtype().kind() != 'u') || ids.ndim() != 2)
    throw InputError("triangles", "expected integers of shape (H, W)");
  auto g = std::make_shared<GBuffer>();
  g->height = uint32_t(ids.shape(0));
  g->width = uint32_t(ids.shape(1));
  const size_t pixels = size_t(g->width) * g->height;
  const auto converted = py::array_t<int64_t, py::array::forcecast>::ensure(ids);
  const auto t = converted.unchecked<2>();
  g->triangle.resize(pixels);
  for (py::ssize_t y = 0; y < t.shape(0); ++y)
    for (py::ssize_t x = 0; x < t.shape(1); ++x) {
      const int64_t id = t(y, x);
      if (id < 0 || id > int64_t(GBuffer::kNoHit))
        throw InputError("triangles", fmt::format("pixel ({}, {}) has triangle {}", x, y, id));
      g->triangle[size_t(y) * g->width + size_t(x)] = uint32_t(id);
    }
  const auto vectors = [&](const py::object& object, const char* name) {
    std::vector<glm::vec3> result(pixels, glm::vec3(0.0f));
    if (object.is_none()) return result;
    const py::array a = py::array::ensure(object);
    if (!a || !py::isinstance<py::array_t<float>>(a) || a.ndim() != 3 || a.shape(0) != t.shape(0) ||
        a.shape(1) != t.shape(1) || a.shape(2) != 3)
      throw InputError(name, fmt::format("expected float32 of shape ({}, {}, 3)", g->height, g->width));
    const auto floats = a.cast<py::array_t<float>>();
    const auto v = floats.unchecked<3>();
    for (py::ssize_t y = 0; y < v.shape(0); ++y)
      for (py::ssize_t x = 0; x < v.shape(1); ++x)
        result[size_t(y) * g->width + size_t(x)] = {v(y, x, 0), v(y, x, 1), v(y, x, 2)};
    return result;
  };
  g->position = vectors(positions, "positions");
  g->normal = vectors(normals, "normals");
  return g;
}

}  // namespace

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
      .def(py::init(&gbufferFromArrays), py::arg("triangles"), py::arg("positions") = py::none(),
           py::arg("normals") = py::none(),
           "A G-buffer of your own: triangle IDs (H, W) (NO_HIT on the background), positions and "
           "normals float32 (H, W, 3) (zero where left out)")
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
