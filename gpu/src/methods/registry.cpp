#include "methods/registry.hpp"

#include <fmt/format.h>

#include "methods/cpusv/cpusv_method.hpp"
#include "methods/cssv/cssv_method.hpp"
#include "methods/gssv/gssv_method.hpp"
#include "methods/hssv/hssv_method.hpp"
#include "methods/rt/rt_method.hpp"
#include "methods/tssv/tssv_method.hpp"
#include "methods/tssv_triangle/tssv_triangle_method.hpp"
#include "sombra/util/error.hpp"

namespace sombra::gpu {
namespace {

StencilCounting counting(const MethodOptions& options) {
  return options.zPass ? StencilCounting::ZPass : StencilCounting::ZFail;
}

}  // namespace

const std::vector<MethodEntry>& methodRegistry() {
  static const std::vector<MethodEntry> entries = {
      {"rt",
       [](const Context& c, const Scene& s, const GBufferPass& g, const MethodOptions& o) {
         return createRtMethod(c, s, g, o.rebuildEveryFrame);
       }},
      {"cssv",
       [](const Context& c, const Scene& s, const GBufferPass& g, const MethodOptions& o) {
         return createCssvMethod(c, s, g, counting(o));
       },
       true},
      {"cpusv",
       [](const Context& c, const Scene& s, const GBufferPass& g, const MethodOptions& o) {
         return createCpusvMethod(c, s, g, counting(o), o.algorithm, o.kernel);
       },
       true},
      {"hssv",
       [](const Context& c, const Scene& s, const GBufferPass& g, const MethodOptions& o) {
         return createHssvMethod(c, s, g, counting(o));
       },
       true},
      {"gssv",
       [](const Context& c, const Scene& s, const GBufferPass& g, const MethodOptions& o) {
         return createGssvMethod(c, s, g, counting(o));
       },
       true},
      {"tssv",
       [](const Context& c, const Scene& s, const GBufferPass& g, const MethodOptions& o) {
         return createTssvMethod(c, s, g, counting(o));
       },
       true},
      {"tssv-triangle-two-pass",
       [](const Context& c, const Scene& s, const GBufferPass& g, const MethodOptions& o) {
         return createTssvTriangleMethod(c, s, g, counting(o), TrianglePasses::Two);
       },
       true},
      {"tssv-triangle-single-pass",
       [](const Context& c, const Scene& s, const GBufferPass& g, const MethodOptions& o) {
         return createTssvTriangleMethod(c, s, g, counting(o), TrianglePasses::Single);
       },
       true},
  };
  return entries;
}

std::unique_ptr<ShadowMethod> createMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer,
                                           const MethodOptions& options) {
  for (const MethodEntry& entry : methodRegistry()) {
    if (entry.name != options.method) continue;
    if (options.zPass && !entry.stencil)
      throw InputError("--zpass", fmt::format("method {} does not count shadow volumes in a stencil buffer", entry.name));
    return entry.create(context, scene, gbuffer, options);
  }
  throw InputError("--method", fmt::format("unknown GPU method '{}'; available: {}", options.method,
                                           fmt::join(methodNames(), ", ")));
}

bool isStencilMethod(const std::string& name) {
  for (const MethodEntry& entry : methodRegistry())
    if (entry.name == name) return entry.stencil;
  return false;
}

const std::vector<std::string>& methodNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const MethodEntry& entry : methodRegistry()) n.push_back(entry.name);
    return n;
  }();
  return names;
}

}  // namespace sombra::gpu
