#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "methods/registry.hpp"
#include "sombra/gpu/input_names.hpp"
#include "sombra/gpu/methods.hpp"
#include "sombra/util/error.hpp"

namespace sombra::gpu {

const char* familyName(MethodFamily family) {
  switch (family) {
    case MethodFamily::Reference: return "reference";
    case MethodFamily::RayTraced: return "ray-traced";
    case MethodFamily::ShadowVolume: return "shadow-volume";
    case MethodFamily::ShadowMap: return "shadow-map";
    case MethodFamily::ViewSampleHierarchy: return "view-sample-hierarchy";
    case MethodFamily::ShadowPlaneTree: return "shadow-plane-tree";
    case MethodFamily::LightSpaceGrid: return "light-space-grid";
  }
  throw std::logic_error("unknown method family");
}

bool MethodTraits::takes(MethodOption option) const {
  return std::find(options.begin(), options.end(), option) != options.end();
}

const std::vector<MethodTraits>& methodTraits() {
  static const std::vector<MethodTraits> traits = [] {
    std::vector<MethodTraits> t;
    for (const MethodEntry& entry : methodRegistry()) {
      if (uint32_t(entry.traits.method) != t.size())
        throw std::logic_error("method " + entry.traits.name + " is out of the order of enum Method");
      t.push_back(entry.traits);
    }
    if (t.size() != kMethodCount) throw std::logic_error("a method of enum Method has no row in the registry");
    return t;
  }();
  return traits;
}

const std::vector<std::string>& methodNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const MethodTraits& t : methodTraits()) n.push_back(t.name);
    return n;
  }();
  return names;
}

const MethodTraits& findMethod(Method method) { return methodTraits().at(uint32_t(method)); }

const std::string& methodName(Method method) { return findMethod(method).name; }

Method parseMethod(const std::string& name) { return findMethod(name).method; }

const MethodTraits& findMethod(const std::string& name) {
  for (const MethodTraits& t : methodTraits())
    if (t.name == name) return t;
  throw InputError(input::kMethod,
                   fmt::format("unknown method '{}'; available: {}", name, fmt::join(methodNames(), ", ")));
}

}  // namespace sombra::gpu
