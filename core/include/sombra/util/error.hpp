#pragma once
// Errors that reach the user. Every message names what was being read and what is wrong with it.
#include <stdexcept>
#include <string>

namespace sombra {

// Bad input: a file that is missing, unreadable, malformed, empty, or holds NaN/Inf or
// out-of-range indices; a scene spec that names nothing. `source` is the file path or spec.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& source, const std::string& problem)
      : std::runtime_error(source + ": " + problem), source_(source) {}
  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

// A method or feature that this device (or build) cannot run: names what is missing, never a
// failure of a run that was possible (device loss and out-of-memory stay std::runtime_error).
class UnsupportedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sombra
