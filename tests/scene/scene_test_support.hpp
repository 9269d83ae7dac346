#pragma once
// Helpers shared by the scene tests: temporary files and InputError checks.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <glm/glm.hpp>
#include <ios>
#include <ostream>
#include <string>

#include "sombra/util/error.hpp"

namespace sombra::test {

// A fresh directory under the system temp dir, removed with its contents on destruction.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "sombra-scene-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // Writes `content` to a file `name` in the directory and returns its path.
  std::string write(const std::string& name, const std::string& content) const {
    const std::filesystem::path file = path_ / name;
    std::ofstream out(file, std::ios::binary);
    out << content;
    return file.string();
  }

 private:
  std::filesystem::path path_;
};

// The message of the InputError that `action` throws; a test failure if it throws none.
inline std::string inputErrorMessage(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return {};
}

inline void expectContains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << text << "' does not contain '" << part << "'";
}

}  // namespace sombra::test

namespace glm {

// Failing checks on glm vectors print their components (exactly, as hex floats) instead of bytes.
template <length_t L, typename T, qualifier Q>
void PrintTo(const vec<L, T, Q>& v, std::ostream* out) {
  *out << "(";
  for (length_t i = 0; i < L; ++i) *out << (i ? ", " : "") << std::hexfloat << v[i] << std::defaultfloat;
  *out << ")";
}

}  // namespace glm
