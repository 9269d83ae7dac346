#pragma once
// Running a suite's configurations: the tidy per-frame CSV (a row per configuration x frame x
// quantity: each stage's time in ms, each thing the method counts) and the JSON summary, both written after every configuration so that an interrupted
// run keeps what it measured.
#include <string>
#include <vector>

#include "bench_suite.hpp"
#include "method_runner.hpp"
#include "sombra/scene/import.hpp"

namespace sombra::cli {

struct SuiteRunOptions {
  ImportOptions import;  // for every file scene
  std::string csv;
  std::string json;
  std::string shard = "1/1";  // recorded in the summary
};

// The CSV's columns, in order; merge requires the same.
const std::vector<std::string>& benchCsvColumns();

// Renders every configuration of `configurations` (from suiteGrid(suite)) with `runner`,
// showing the progress of the whole list with an estimate of the time left.
void runSuite(const Suite& suite, const std::vector<Configuration>& configurations, MethodRunner& runner,
              const SuiteRunOptions& run);

}  // namespace sombra::cli
