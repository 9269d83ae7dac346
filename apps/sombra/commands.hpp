#pragma once
// Each subcommand lives in its own <name>_command.cpp and registers itself on the app.
#include <CLI/CLI.hpp>

namespace sombra::cli {

void addInfoCommand(CLI::App& app);
void addSilhouetteCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addOctreeCommand(CLI::App& app);
void addCompareCommand(CLI::App& app);
void addBenchCommand(CLI::App& app);
void addMethodsCommand(CLI::App& app);
void addQualityCommand(CLI::App& app);
void addMergeCommand(CLI::App& app);
void addReportCommand(CLI::App& app);
void addViewCommand(CLI::App& app);

}  // namespace sombra::cli
