#pragma once
// The keyword arguments of the Python functions arrive here as the CLI's flags and values
// ("--counting", "zfail", "--size", "64x48", ...; the package's __init__.py spells them) and are
// parsed by the CLI's own option definitions, so that every name, value check and message is the
// CLI's: a bad one throws the CLI::ParseError whose message the CLI prints (the module raises it
// as InputError, a ValueError).
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "method_runner.hpp"
#include "options.hpp"

namespace sombra::python {

// Parses `args` with the options added to `app`; throws CLI::ParseError.
void parseArguments(CLI::App& app, std::vector<std::string> args);

// What render, open and compare take besides the scene: --size, the view's flags (--light,
// --camera, --fov, --ground, --time) and every method option. `app` must outlive the settings'
// use (MethodSettings::given reads its flags).
struct RenderArguments {
  std::string size = "1280x720";
  cli::ViewOptions view;
  cli::MethodSettings settings;
};
void addRenderArguments(CLI::App& app, RenderArguments& arguments);

// A frame's view alone: --light, --camera and --fov.
void addFrameArguments(CLI::App& app, cli::ViewOptions& view);

}  // namespace sombra::python
