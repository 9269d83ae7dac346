#include "error_message.hpp"

#include <utility>

#include "sombra/gpu/input_names.hpp"
#include "sombra/gpu/method_options.hpp"
#include "sombra/util/error.hpp"

namespace sombra::cli {
namespace {

// The flag of each input the library names.
const char* flagOfInput(const std::string& input) {
  namespace in = gpu::input;
  for (const auto& [name, flag] : {std::pair{in::kMethod, "--method"}, std::pair{in::kLight, "--light"},
                                   std::pair{in::kCamera, "--camera"}, std::pair{in::kTiming, "--timing"},
                                   std::pair{in::kDevice, "--device"},
                                   std::pair{in::kDisabledFeature, "--disable-feature"}})
    if (input == name) return flag;
  return nullptr;
}

}  // namespace

std::string errorMessage(const std::exception& error) {
  if (const auto* option = dynamic_cast<const gpu::OptionError*>(&error))
    return gpu::optionSchema(option->option()).flag + ": " + option->problem();
  if (const auto* input = dynamic_cast<const InputError*>(&error))
    if (const char* flag = flagOfInput(input->source())) {
      // what() is "<source>: <problem>".
      const std::string what = input->what();
      return flag + what.substr(input->source().size());
    }
  return error.what();
}

}  // namespace sombra::cli
