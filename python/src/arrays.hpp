#pragma once
// NumPy arrays over sombra's buffers without copying them: either the array owns the buffer (moved
// into a capsule) or it views memory that a Python object keeps alive.
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace sombra::python {

namespace py = pybind11;

// A C-contiguous array of `shape` over `data`, which the array owns from now on.
template <class T>
py::array owningArray(std::vector<T>&& data, const std::vector<py::ssize_t>& shape) {
  auto* owned = new std::vector<T>(std::move(data));
  const py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(shape, owned->data(), owner);
}

// A read-only C-contiguous array of `shape` over `data`, which `owner` keeps alive and unchanged.
template <class T>
py::array readOnlyView(const T* data, const std::vector<py::ssize_t>& shape, const py::handle owner) {
  py::array_t<T> view(shape, data, owner);
  py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return view;
}

// The rows of a float32 (N, 3) array of any strides; throws InputError(name, ...) naming the
// dtype or shape otherwise. Finiteness is the caller's to check.
std::vector<glm::vec3> readVertices(const py::object& object, const char* name);

}  // namespace sombra::python
