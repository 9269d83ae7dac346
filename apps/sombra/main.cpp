// sombra: pixel-precise hard shadows from point lights on arbitrary triangle soups.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "commands.hpp"
#include "error_message.hpp"
#include "sombra/util/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"sombra: pixel-precise hard shadows from point lights on arbitrary triangle soups"};
  app.require_subcommand(1);
  sombra::cli::addInfoCommand(app);
  sombra::cli::addSilhouetteCommand(app);
  sombra::cli::addRenderCommand(app);
  sombra::cli::addCompareCommand(app);
  sombra::cli::addBenchCommand(app);
  sombra::cli::addMergeCommand(app);
  sombra::cli::addReportCommand(app);
  sombra::cli::addMethodsCommand(app);
  sombra::cli::addQualityCommand(app);
  sombra::cli::addOctreeCommand(app);
  sombra::cli::addViewCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help exits 0; a bad command line is bad input like any other (exit 2).
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const sombra::InputError& e) {
    // The library names options and inputs its way; the command line knows them as its flags.
    fmt::print(stderr, "sombra: error: {}\n", sombra::cli::errorMessage(e));
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "sombra: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
