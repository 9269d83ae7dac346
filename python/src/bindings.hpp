#pragma once
// The parts of the extension module _sombra, each defined in its own file; module.cpp calls them.
#include <pybind11/pybind11.h>

namespace sombra::python {

// Camera, Scene, load_scene, scene_from_arrays.
void bindScenes(pybind11::module_& m);
// GBuffer and Result: what a method produced for one view.
void bindResults(pybind11::module_& m);
// Device (sombra.Renderer's), Session, and the functions that run methods: render, open,
// reference, compare, methods, bench.
void bindRendering(pybind11::module_& m);

}  // namespace sombra::python
