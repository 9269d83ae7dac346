// _sombra: the extension module under the Python package sombra (python/sombra/__init__.py holds
// the public functions and turns their keyword arguments into the CLI's flags).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <CLI/CLI.hpp>

#include "bindings.hpp"
#include "data_directory.hpp"
#include "error_message.hpp"
#include "sombra/gpu/methods.hpp"
#include "sombra/util/error.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

PYBIND11_MODULE(_sombra, m) {
  m.doc() = "sombra's C++ library and commands (use the package sombra)";
  m.attr("__version__") = SOMBRA_VERSION;

  // Bad input is a ValueError, a missing device feature a RuntimeError, with the CLI's messages.
  static const py::exception<sombra::InputError>& inputError =
      py::register_exception<sombra::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<sombra::UnsupportedError>(m, "UnsupportedError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const CLI::ParseError& e) {
      PyErr_SetString(inputError.ptr(), e.what());
    } catch (const sombra::InputError& e) {
      // The library names options and inputs its way; as on the CLI, the message names the flag.
      PyErr_SetString(inputError.ptr(), sombra::cli::errorMessage(e).c_str());
    }
  });

  m.def("set_data_directory", &sombra::cli::setDataDirectory, "directory"_a,
        "Where the built-in benchmark suites are (share/sombra of the build or the prefix)");
  m.def(
      "option_schemas",
      [] {
        py::list schemas;
        for (const sombra::gpu::OptionSchema& s : sombra::gpu::methodOptionSchemas())
          schemas.append(py::dict("flag"_a = s.flag, "choices"_a = s.choices, "default"_a = s.defaultValue,
                                  "help"_a = s.help, "value_name"_a = s.valueName));
        return schemas;
      },
      "Every method option: its CLI flag, allowed values, default and help");

  sombra::python::bindScenes(m);
  sombra::python::bindResults(m);
  sombra::python::bindRendering(m);
}
