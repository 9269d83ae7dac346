// sombra report: the Ch. 8 tables and figures from bench results, made by the repository's
// matplotlib script (share/sombra/report.py, data_directory.hpp) with Debian's python.
#include <spawn.h>
#include <sys/wait.h>

#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "data_directory.hpp"
#include "sombra/util/error.hpp"

extern char** environ;

namespace sombra::cli {
namespace {

constexpr const char* kPython = "/usr/bin/python3";

struct ReportOptions {
  std::vector<std::string> results;
  std::string out = "out/report";
};

void runReport(const ReportOptions& o) {
  const std::filesystem::path script = dataDirectory() / "report.py";
  if (!std::filesystem::exists(script))
    throw std::runtime_error(fmt::format("{}: the report generator is missing from this installation", script.string()));
  for (const std::string& result : o.results)
    if (!std::filesystem::exists(result)) throw InputError(result, "no such results file");
  std::vector<std::string> args{kPython, script.string()};
  args.insert(args.end(), o.results.begin(), o.results.end());
  args.insert(args.end(), {"--out", o.out});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (const int error = posix_spawn(&pid, kPython, nullptr, nullptr, argv.data(), environ); error != 0)
    throw std::runtime_error(fmt::format("cannot run {} (Debian's python3 with python3-matplotlib, scripts/setup): {}",
                                         kPython, std::strerror(error)));
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) == 1)
    throw std::runtime_error(fmt::format("{} failed (exit status {})", script.string(), WIFEXITED(status) ? WEXITSTATUS(status) : -1));
  if (WEXITSTATUS(status) != 0) throw InputError("report", "the results could not be read (see the message above)");
}

}  // namespace

void addReportCommand(CLI::App& app) {
  auto options = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "report", "The thesis' Ch. 8 tables and figures (and Ch. 4's shadow-map tables) from bench CSVs and quality JSONs: "
                "one HTML page, each figure as PNG and SVG, each table as CSV");
  cmd->add_option("results", options->results, "bench CSV files (runs or merged shards), quality.json files")->required();
  cmd->add_option("--out", options->out, "Output directory")->capture_default_str();
  cmd->callback([options] { runReport(*options); });
}

}  // namespace sombra::cli
