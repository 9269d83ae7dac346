// sombra merge: shards of one bench grid (bench --shard i/N) joined into one CSV, in the order of
// the whole grid; a configuration measured twice, another CSV layout or (unless allowed) a method
// measured on another device than in an earlier row is an error naming the files. Methods may run
// on different devices within one grid (rt-cpu's rows name the CPU, the others the GPU).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "bench_run.hpp"
#include "commands.hpp"
#include "csv_fields.hpp"
#include "options.hpp"
#include "sombra/util/error.hpp"

namespace sombra::cli {
namespace {

struct MergeOptions {
  std::vector<std::string> inputs;
  std::string out;
  bool mixedDevices = false;
};

size_t column(const std::string& name) {
  const auto& columns = benchCsvColumns();
  return size_t(std::find(columns.begin(), columns.end(), name) - columns.begin());
}

void runMerge(const MergeOptions& o) {
  const std::string header = fmt::format("{}", fmt::join(benchCsvColumns(), ","));
  const size_t configurationColumn = column("configuration"), deviceColumn = column("device"),
               methodColumn = column("method");
  // Rows by configuration (the grid's index), in their order within it.
  std::map<uint64_t, std::vector<std::string>> rows;
  std::map<uint64_t, std::string> source;
  // Per method, the device of its first row and the file it came from.
  std::map<std::string, std::pair<std::string, std::string>> deviceOf;
  for (const std::string& input : o.inputs) {
    std::ifstream in(input);
    if (!in) throw InputError(input, "cannot read file");
    std::string line;
    // Lines may end in CRLF (as Python's csv module writes them).
    const auto next = [&] {
      if (!std::getline(in, line)) return false;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return true;
    };
    if (!next() || line != header)
      throw InputError(input, "not a sombra bench CSV of this version (its first line is not the expected header)");
    std::map<uint64_t, std::vector<std::string>> mine;
    for (uint64_t number = 2; next(); ++number) {
      const std::string where = fmt::format("{}:{}", input, number);
      const std::vector<std::string> fields = splitCsvLine(line, where);
      if (fields.size() != benchCsvColumns().size())
        throw InputError(where, fmt::format("{} fields, expected {}", fields.size(), benchCsvColumns().size()));
      const auto [first, inserted] = deviceOf.try_emplace(fields[methodColumn], fields[deviceColumn], input);
      if (!inserted && fields[deviceColumn] != first->second.first && !o.mixedDevices)
        throw InputError(where, fmt::format("device '{}' of method {} differs from '{}' of {} (--mixed-devices to merge anyway)",
                                            fields[deviceColumn], fields[methodColumn], first->second.first,
                                            first->second.second));
      uint64_t configuration = 0;
      try {
        configuration = std::stoull(fields[configurationColumn]);
      } catch (const std::exception&) {
        throw InputError(where, fmt::format("configuration '{}' is not a number", fields[configurationColumn]));
      }
      mine[configuration].push_back(line);
    }
    for (auto& [configuration, lines] : mine) {
      if (rows.count(configuration))
        throw InputError(input, fmt::format("configuration {} is also in {}: shards of one grid do not overlap",
                                            configuration, source[configuration]));
      rows[configuration] = std::move(lines);
      source[configuration] = input;
    }
  }
  std::string text = header + "\n";
  size_t count = 0;
  for (const auto& [configuration, lines] : rows)
    for (const std::string& line : lines) {
      text += line + "\n";
      ++count;
    }
  if (std::filesystem::path(o.out).has_parent_path()) createOutputDirectory(std::filesystem::path(o.out).parent_path().string());
  writeText(o.out, text);
  fmt::print("{} files, {} configurations, {} rows -> {}\n", o.inputs.size(), rows.size(), count, o.out);
}

}  // namespace

void addMergeCommand(CLI::App& app) {
  auto options = std::make_shared<MergeOptions>();
  CLI::App* cmd = app.add_subcommand("merge", "Join the CSVs of bench --shard runs into one, in the grid's order");
  cmd->add_option("inputs", options->inputs, "bench CSV files")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", options->out, "Merged CSV")->required();
  cmd->add_flag("--mixed-devices", options->mixedDevices, "Merge results measured on different devices");
  cmd->callback([options] { runMerge(*options); });
}

}  // namespace sombra::cli
