#pragma once
// Running a suite's configurations: the tidy per-frame CSV (a row per configuration x frame x
// quantity: each stage's time in ms, each thing the method counts) and the JSON summary, both written after every configuration so that an interrupted
// run keeps what it measured.
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_suite.hpp"
#include "method_runner.hpp"
#include "sombra/scene/import.hpp"

namespace sombra::cli {

struct SuiteRunOptions {
  ImportOptions import;  // for every file scene
  std::string csv;       // recorded in the summary
  std::string json;
  std::string shard = "1/1";  // recorded in the summary
};

// Where runSuite puts the CSV and the summary as they grow.
class SuiteOutput {
 public:
  virtual ~SuiteOutput() = default;
  // Lines of the CSV, the header first, then each configuration's rows.
  virtual void appendCsv(const std::string& lines) = 0;
  // The summary as it stands, once before the first configuration and after each.
  virtual void writeSummary(const nlohmann::json& summary) = 0;
};

// The files SuiteRunOptions::csv and json, their directories created at the first write.
class SuiteFiles : public SuiteOutput {
 public:
  explicit SuiteFiles(const SuiteRunOptions& run) : csvPath_(run.csv), jsonPath_(run.json) {}
  void appendCsv(const std::string& lines) override;
  void writeSummary(const nlohmann::json& summary) override;

 private:
  std::string csvPath_, jsonPath_;
  std::ofstream csv_;
};

// The CSV's columns, in order; merge requires the same.
const std::vector<std::string>& benchCsvColumns();

// Renders every configuration of `configurations` (from suiteGrid(suite)) with `runner` into
// `output`, showing the progress of the whole list with an estimate of the time left.
void runSuite(const Suite& suite, const std::vector<Configuration>& configurations, MethodRunner& runner,
              const SuiteRunOptions& run, SuiteOutput& output);

}  // namespace sombra::cli
