#pragma once
// Tests that read ../shared/scenes report an absent scene instead of passing over it in silence:
// a test notes each file it lacks, checks every scene it has, and then ends as skipped (GTEST_SKIP,
// which ctest lists as skipped) naming the files; a failure among the scenes it had still fails it.
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace sombra::test {

class MissingScenes {
 public:
  // True when the file `path` exists; else notes it.
  bool present(const std::string& path) {
    if (std::filesystem::exists(path)) return true;
    note(path);
    return false;
  }
  void note(const std::string& path) { paths_.push_back(path); }
  // Call last in the test: skips it, naming the absent files, when there are any.
  void skipIfAny() const {
    if (!paths_.empty()) GTEST_SKIP() << "absent, not checked: " << fmt::format("{}", fmt::join(paths_, ", "));
  }

 private:
  std::vector<std::string> paths_;
};

}  // namespace sombra::test
