#pragma once
// What the command line says of an error that reaches it: the library names a method option by
// its MethodOption (OptionError) and an input by its name (sombra/gpu/input_names.hpp); the CLI
// names both by their flags, "--counting: ...", "--light: ...". Other errors say their what().
#include <exception>
#include <string>

namespace sombra::cli {

std::string errorMessage(const std::exception& error);

}  // namespace sombra::cli
