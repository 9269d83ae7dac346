#include "arguments.hpp"

#include <algorithm>

namespace sombra::python {

void parseArguments(CLI::App& app, std::vector<std::string> args) {
  app.set_help_flag();
  // CLI11 takes the arguments last first.
  std::reverse(args.begin(), args.end());
  app.parse(args);
}

void addRenderArguments(CLI::App& app, RenderArguments& arguments) {
  app.add_option("--size", arguments.size);
  cli::addMethodOptions(app, arguments.settings);
  addFrameArguments(app, arguments.view);
  cli::addGroundOption(app, arguments.view.ground);
  cli::addTimeOption(app, arguments.view);
}

void addFrameArguments(CLI::App& app, cli::ViewOptions& view) {
  cli::addLightOption(app, view);
  cli::addCameraOptions(app, view);
}

}  // namespace sombra::python
