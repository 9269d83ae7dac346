// Scenes from files, procedural specs and NumPy arrays, and the camera they carry.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "arguments.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "options.hpp"
#include "sombra/scene/default_view.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/scene/validate.hpp"
#include "sombra/util/error.hpp"

namespace sombra::python {
namespace {

using namespace pybind11::literals;

py::tuple toTuple(const glm::vec3& v) { return py::make_tuple(v.x, v.y, v.z); }

glm::vec3 toVec3(const py::sequence& values, const char* name) {
  if (values.size() != 3) throw InputError(name, fmt::format("expected 3 numbers, got {}", values.size()));
  return {values[0].cast<float>(), values[1].cast<float>(), values[2].cast<float>()};
}

std::string shapeText(const py::array& array) {
  std::vector<std::string> sizes;
  for (py::ssize_t d = 0; d < array.ndim(); ++d) sizes.push_back(std::to_string(array.shape(d)));
  return fmt::format("({}{})", fmt::join(sizes, ", "), array.ndim() == 1 ? "," : "");
}

std::string dtypeText(const py::array& array) { return py::str(array.dtype()).cast<std::string>(); }

void checkRows(const py::array& array, const char* name, const char* expected) {
  if (array.ndim() != 2 || array.shape(1) != 3)
    throw InputError(name, fmt::format("shape {}, expected {}", shapeText(array), expected));
}

template <class Index>
std::vector<glm::uvec3> readIndices(const py::array& triangles, size_t vertexCount) {
  const auto converted = py::array_t<Index, py::array::forcecast>::ensure(triangles);
  const auto t = converted.template unchecked<2>();
  std::vector<glm::uvec3> result(size_t(t.shape(0)));
  for (py::ssize_t i = 0; i < t.shape(0); ++i)
    for (py::ssize_t c = 0; c < 3; ++c) {
      const Index index = t(i, c);
      // A negative index converts to one beyond any vertex count.
      if (uint64_t(index) >= vertexCount)
        throw InputError("triangles", fmt::format("triangle {} has index {} out of range with {} vertices", i,
                                                  index, vertexCount));
      result[size_t(i)][c] = uint32_t(index);
    }
  return result;
}

std::vector<glm::uvec3> readTriangles(const py::object& object, size_t vertexCount) {
  const py::array triangles = py::array::ensure(object);
  if (!triangles) throw InputError("triangles", "expected an array of integers, shape (M, 3)");
  const char kind = triangles.dtype().kind();
  if (kind != 'i' && kind != 'u')
    throw InputError("triangles", fmt::format("dtype {}, expected integers", dtypeText(triangles)));
  checkRows(triangles, "triangles", "(M, 3)");
  return kind == 'u' ? readIndices<uint64_t>(triangles, vertexCount) : readIndices<int64_t>(triangles, vertexCount);
}

std::shared_ptr<Scene> sceneFromArrays(const py::object& vertices, const py::object& triangles,
                                       const std::string& name) {
  auto scene = std::make_shared<Scene>();
  scene->name = name;
  scene->positions = readVertices(vertices, "vertices");
  scene->triangles = readTriangles(triangles, scene->positions.size());
  scene->meshes.push_back({name, 0, uint32_t(scene->triangles.size())});
  if (!scene->positions.empty()) setDefaultView(*scene);
  validateScene(*scene);
  return scene;
}

}  // namespace

std::vector<glm::vec3> readVertices(const py::object& object, const char* name) {
  const py::array vertices = py::array::ensure(object);
  if (!vertices) throw InputError(name, "expected a NumPy array of float32, shape (N, 3)");
  if (!py::isinstance<py::array_t<float>>(vertices))
    throw InputError(name, fmt::format("dtype {}, expected float32 (the scene's coordinates are floats: "
                                             "convert with .astype(numpy.float32))",
                                             dtypeText(vertices)));
  checkRows(vertices, name, "(N, 3)");
  const auto floats = vertices.cast<py::array_t<float>>();
  const auto v = floats.unchecked<2>();
  std::vector<glm::vec3> positions(size_t(v.shape(0)));
  for (py::ssize_t i = 0; i < v.shape(0); ++i) positions[size_t(i)] = {v(i, 0), v(i, 1), v(i, 2)};
  return positions;
}

void bindScenes(py::module_& m) {
  py::class_<Camera>(m, "Camera", "A pinhole camera: position, view direction, up vector, vertical field of view.")
      .def(py::init([](const py::sequence& position, const py::sequence& direction, const py::sequence& up,
                       float fov) {
             return Camera{toVec3(position, "position"), toVec3(direction, "direction"), toVec3(up, "up"), fov};
           }),
           "position"_a, "direction"_a, "up"_a = py::make_tuple(0.0f, 1.0f, 0.0f), "fov_y_degrees"_a = 50.0f)
      .def_property(
          "position", [](const Camera& c) { return toTuple(c.position); },
          [](Camera& c, const py::sequence& v) { c.position = toVec3(v, "position"); })
      .def_property(
          "direction", [](const Camera& c) { return toTuple(c.direction); },
          [](Camera& c, const py::sequence& v) { c.direction = toVec3(v, "direction"); })
      .def_property(
          "up", [](const Camera& c) { return toTuple(c.up); }, [](Camera& c, const py::sequence& v) { c.up = toVec3(v, "up"); })
      .def_readwrite("fov_y_degrees", &Camera::fovYDegrees)
      .def("__eq__",
           [](const Camera& a, const Camera& b) {
             return a.position == b.position && a.direction == b.direction && a.up == b.up &&
                    a.fovYDegrees == b.fovYDegrees;
           })
      .def("__repr__", [](const Camera& c) {
        return fmt::format("Camera(position=({}, {}, {}), direction=({}, {}, {}), up=({}, {}, {}), fov_y_degrees={})",
                           c.position.x, c.position.y, c.position.z, c.direction.x, c.direction.y, c.direction.z,
                           c.up.x, c.up.y, c.up.z, c.fovYDegrees);
      });

  py::class_<Scene, std::shared_ptr<Scene>>(m, "Scene",
                                            "A triangle soup with its default light and camera; read only.")
      .def_property_readonly("name", [](const Scene& s) { return s.name; })
      .def_property_readonly(
          "vertices",
          [](const py::object& self) {
            const Scene& s = self.cast<const Scene&>();
            return readOnlyView(reinterpret_cast<const float*>(s.positions.data()),
                                {py::ssize_t(s.positions.size()), 3}, self);
          },
          "float32 (N, 3), the positions as stored (not welded)")
      .def_property_readonly(
          "triangles",
          [](const py::object& self) {
            const Scene& s = self.cast<const Scene&>();
            return readOnlyView(reinterpret_cast<const uint32_t*>(s.triangles.data()),
                                {py::ssize_t(s.triangles.size()), 3}, self);
          },
          "uint32 (M, 3), indices into vertices")
      .def_property_readonly("light", [](const Scene& s) { return py::make_tuple(s.light.x, s.light.y, s.light.z, s.light.w); })
      .def_property_readonly("camera", [](const Scene& s) { return s.camera; })
      .def_property_readonly("bounds",
                             [](const Scene& s) {
                               const Bounds b = s.bounds();
                               return py::make_tuple(toTuple(b.min), toTuple(b.max));
                             })
      .def("__len__", [](const Scene& s) { return s.triangles.size(); })
      .def("__repr__", [](const Scene& s) {
        return fmt::format("Scene('{}', {} triangles, {} vertices)", s.name, s.triangles.size(), s.positions.size());
      });

  m.def(
      "load_scene",
      [](const std::string& spec, const std::vector<std::string>& args) {
        ImportOptions import;
        CLI::App app;
        cli::addImportOptions(app, import);
        parseArguments(app, args);
        const py::gil_scoped_release release;
        return std::make_shared<Scene>(loadScene(spec, import));
      },
      "spec"_a, "args"_a);
  m.def("scene_from_arrays", &sceneFromArrays, "vertices"_a, "triangles"_a, "name"_a);
}

}  // namespace sombra::python
