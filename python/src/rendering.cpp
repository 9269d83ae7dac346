// Running methods from Python: one Vulkan device per sombra.Renderer, kept across calls, and the
// CLI's runner, compare, methods and bench code on it. Each call parses its keyword arguments as
// the CLI's flags (arguments.hpp), releases the GIL while it renders and holds the device's lock,
// so that other Python threads run meanwhile but never on the same device at the same time.
#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <pybind11/stl.h>

#include "arguments.hpp"
#include "arrays.hpp"
#include "bench_command.hpp"
#include "bench_run.hpp"
#include "bindings.hpp"
#include "compare_command.hpp"
#include "method_runner.hpp"
#include "methods_command.hpp"
#include "options.hpp"
#include "results.hpp"
#include "sombra/gpu/renderer.hpp"
#include "sombra/reference/embree_scene.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/gbuffer.hpp"
#include "sombra/scene/animation.hpp"
#include "sombra/util/error.hpp"

namespace sombra::python {
namespace {

using namespace pybind11::literals;

py::object toPython(const nlohmann::json& value) { return py::module_::import("json").attr("loads")(value.dump()); }

// sombra.Renderer's device: the Vulkan renderer, created when the first method that runs on it
// needs it (rt-cpu needs none), and the lock every use of it holds.
class Device {
 public:
  Device(const std::string& name, const std::vector<std::string>& disabledFeatures, bool validation)
      : options_{name, validation, disabledFeatures} {}

  // Without the GIL, with the lock held.
  gpu::Renderer& renderer() {
    if (!renderer_) renderer_ = std::make_unique<gpu::Renderer>(options_);
    return *renderer_;
  }
  // The renderer when one of `methods` runs on the device, else nullptr.
  gpu::Renderer* rendererFor(const std::vector<std::string>& methods) {
    for (const std::string& method : methods)
      if (gpu::findMethod(method).onDevice) return &renderer();
    return nullptr;
  }
  std::mutex& lock() { return lock_; }

  // Throws as MethodRunner does when the validation layer reported errors.
  void checkValidation() const {
    if (renderer_ && renderer_->validationErrors() > 0)
      throw std::runtime_error(fmt::format("{} Vulkan validation errors, the first: {}",
                                           renderer_->validationErrors(), renderer_->validationMessages().front()));
  }

 private:
  gpu::DeviceOptions options_;
  std::unique_ptr<gpu::Renderer> renderer_;
  std::mutex lock_;
};

// Runs `work` without the GIL, holding `device`'s lock.
template <class Work>
auto onDevice(Device& device, Work&& work) {
  const py::gil_scoped_release release;
  const std::lock_guard<std::mutex> locked(device.lock());
  return work();
}

struct View {
  Scene scene;  // with the view's camera (and ground)
  std::vector<glm::vec4> lights;
  uint32_t width = 0, height = 0;
};

View applyArguments(const Scene& scene, const RenderArguments& a) {
  View v;
  cli::parseSize(a.size, v.width, v.height);
  v.scene = scene;
  v.lights = cli::applyView(a.view, v.scene);
  return v;
}

Result render(Device& device, const Scene& scene, const std::string& method, const std::vector<std::string>& args) {
  CLI::App app;
  RenderArguments a;
  addRenderArguments(app, a);
  parseArguments(app, args);
  gpu::findMethod(method);
  const cli::MethodRunner check(a.settings, {method});
  const View v = applyArguments(scene, a);
  cli::MethodRendering r = onDevice(device, [&] {
    cli::MethodRunner runner(a.settings, {method}, device.rendererFor({method}));
    return runner.render(method, v.scene, v.lights, v.width, v.height);
  });
  return makeResult(method, v.scene.camera, v.lights,
                    {std::move(r.gbuffer), std::move(r.masks), std::move(r.redecidedPixels), std::move(r.shaded)},
                    toPython(r.timeMs), toPython(r.memoryBytes), r.device);
}

// One GPU method set up for one scene and size (gpu::Session), rendering frame after frame.
class Session {
 public:
  Session(std::shared_ptr<Device> device, const Scene& scene, const std::string& method,
          const std::vector<std::string>& args)
      : device_(std::move(device)), method_(method) {
    CLI::App app;
    RenderArguments a;
    addRenderArguments(app, a);
    parseArguments(app, args);
    if (!gpu::findMethod(method).onDevice)
      throw InputError("--method", fmt::format("{} runs on the CPU, without a session: use sombra.render", method));
    const cli::MethodRunner runner(a.settings, {method});
    const gpu::MethodOptions options = runner.gpuOptions(method, 1);
    // The motion is the still scene's with its ground (which stays), as in a moving bench.
    const double time = a.view.time;
    a.view.time = 0.0;
    View v = applyArguments(scene, a);
    vertexCount_ = v.scene.positions.size();
    animation_ = SceneAnimation::of(v.scene);
    if (time != 0.0) v.scene.positions = cli::motionOf(v.scene).positionsAt(time);
    camera_ = v.scene.camera;
    lights_ = v.lights;
    name_ = v.scene.name;
    session_ = onDevice(*device_, [&] { return device_->renderer().open(v.scene, v.width, v.height, options); });
  }

  // The session's scene moves to `positions` (float32 (N, 3), N its vertex count, finite): the
  // update's milliseconds.
  double updatePositions(const py::object& positions) {
    const std::vector<glm::vec3> p = readVertices(positions, "positions");
    if (p.size() != vertexCount_)
      throw InputError("positions", fmt::format("{} rows, expected the session's {} vertices (Scene.vertices, and "
                                                "the ground's 4 with ground=True)", p.size(), vertexCount_));
    for (size_t i = 0; i < p.size(); ++i)
      if (!std::isfinite(p[i].x) || !std::isfinite(p[i].y) || !std::isfinite(p[i].z))
        throw InputError("positions", fmt::format("row {} is not finite ({}, {}, {})", i, p[i].x, p[i].y, p[i].z));
    return onDevice(*device_, [&] { return session_->updatePositions(p); });
  }

  // The session's scene at `seconds` of its motion (the positions of SceneAnimation::positionsAt).
  double setTime(double seconds) {
    if (!std::isfinite(seconds)) throw InputError("--time", fmt::format("{} is not a finite time", seconds));
    if (!animation_) {
      Scene still;
      still.name = name_;
      cli::motionOf(still);  // throws the CLI's --time error
    }
    const std::vector<glm::vec3> p = animation_->positionsAt(seconds);
    return onDevice(*device_, [&] { return session_->updatePositions(p); });
  }

  uint32_t width() const { return session_->width(); }
  uint32_t height() const { return session_->height(); }
  void resize(uint32_t width, uint32_t height) {
    onDevice(*device_, [&] {
      session_->resize(width, height);
      return 0;
    });
  }

  // The view of --light, --camera and --fov in `args`; the session's own where they are left out.
  Result render(const std::vector<std::string>& args) {
    CLI::App app;
    cli::ViewOptions view;
    addFrameArguments(app, view);
    parseArguments(app, args);
    Scene frame;
    frame.light = lights_.front();
    frame.camera = camera_;
    std::vector<glm::vec4> lights = cli::applyView(view, frame);
    if (view.lights.empty() && view.lightsFile.empty()) lights = lights_;
    auto [g, deviceName] = onDevice(*device_, [&] {
      gpu::Rendering rendering = session_->render(gpu::FrameView{frame.camera, lights});
      device_->checkValidation();
      return std::make_pair(std::move(rendering), device_->renderer().deviceName());
    });
    return makeResult(method_, frame.camera, lights,
                      {std::move(g.gbuffer), std::move(g.masks), std::move(g.redecidedPixels), std::move(g.shaded)},
                      py::cast(g.stageMs), py::cast(g.memoryBytes), deviceName);
  }

 private:
  std::shared_ptr<Device> device_;  // outlives session_
  std::string method_;
  std::string name_;  // the scene's, for errors
  size_t vertexCount_ = 0;
  std::optional<SceneAnimation> animation_;
  Camera camera_;
  std::vector<glm::vec4> lights_;
  std::optional<gpu::Session> session_;
};

// The exact referee's masks and compared pixels of each light, for the triangles of `given`'s
// pixels or of the exact G-buffer traced from the view's camera.
py::tuple reference(const Scene& scene, const std::vector<std::string>& args, const std::shared_ptr<GBuffer>& given) {
  CLI::App app;
  RenderArguments a;
  app.add_option("--size", a.size);
  addFrameArguments(app, a.view);
  cli::addGroundOption(app, a.view.ground);
  parseArguments(app, args);
  const View v = applyArguments(scene, a);
  if (given && (given->width != v.width || given->height != v.height))
    throw InputError("--size", fmt::format("{}x{} is not the G-buffer's {}x{}", v.width, v.height, given->width,
                                           given->height));
  std::vector<RefereeMasks> decided;
  {
    const py::gil_scoped_release release;
    const std::vector<uint32_t> triangles =
        given ? given->triangle
              : traceGBuffer(EmbreeScene(v.scene), v.scene, v.scene.camera, v.width, v.height).triangle;
    const ExactReferee referee(v.scene);
    for (const glm::vec4& light : v.lights)
      decided.push_back(referee.decideImage(v.scene.camera, v.width, v.height, light, triangles));
  }
  py::list masks, compared;
  for (RefereeMasks& d : decided) {
    masks.append(owningArray(std::move(d.mask), {py::ssize_t(v.height), py::ssize_t(v.width)}));
    compared.append(owningArray(std::move(d.compared), {py::ssize_t(v.height), py::ssize_t(v.width)}));
  }
  return py::make_tuple(masks, compared);
}

py::object compare(Device& device, const Scene& scene, const std::optional<std::vector<std::string>>& names,
                   const std::vector<std::string>& args) {
  CLI::App app;
  RenderArguments a;
  addRenderArguments(app, a);
  parseArguments(app, args);
  const std::vector<std::string> methods =
      names ? cli::parseMethodList(fmt::format("{}", fmt::join(*names, ","))) : cli::allMethodNames();
  const cli::MethodRunner check(a.settings, methods);
  const View v = applyArguments(scene, a);
  const nlohmann::json report = onDevice(device, [&] {
    cli::MethodRunner runner(a.settings, methods, device.rendererFor(methods));
    return cli::compareMethods(v.scene, v.lights, methods, a.settings, runner, v.width, v.height);
  });
  return toPython(report);
}

// The bench CSV and its summary, kept in memory.
class SuiteText : public cli::SuiteOutput {
 public:
  void appendCsv(const std::string& lines) override { csv += lines; }
  void writeSummary(const nlohmann::json& report) override { summary = report; }

  std::string csv;
  nlohmann::json summary;
};

py::tuple bench(Device& device, const std::vector<std::string>& args) {
  cli::BenchOptions options;
  CLI::App app;
  cli::addBenchOptions(&app, &options);
  parseArguments(app, args);
  cli::BenchPlan plan = cli::planBench(options);
  plan.run.csv = plan.run.json = "";
  const cli::MethodRunner check(plan.settings, plan.methods);
  SuiteText output;
  onDevice(device, [&] {
    cli::MethodRunner runner(plan.settings, plan.methods, device.rendererFor(plan.methods));
    cli::runSuite(plan.suite, plan.configurations, runner, plan.run, output);
    return 0;
  });
  return py::make_tuple(output.csv, toPython(output.summary));
}

}  // namespace

void bindRendering(py::module_& m) {
  py::class_<Device, std::shared_ptr<Device>>(m, "Device")
      .def(py::init<const std::string&, const std::vector<std::string>&, bool>(), "name"_a, "disabled_features"_a,
           "validation"_a)
      .def_property_readonly("name",
                             [](Device& d) { return onDevice(d, [&] { return d.renderer().deviceName(); }); })
      .def_property_readonly("driver",
                             [](Device& d) { return onDevice(d, [&] { return d.renderer().driverName(); }); })
      .def_property_readonly("validation_errors",
                             [](Device& d) { return onDevice(d, [&] { return d.renderer().validationErrors(); }); })
      .def("render", &render, "scene"_a, "method"_a, "args"_a)
      .def("compare", &compare, "scene"_a, "methods"_a, "args"_a)
      .def("bench", &bench, "args"_a)
      .def("methods", [](Device& d) {
        return toPython(onDevice(d, [&] { return cli::methodsReport(d.renderer()); }));
      });

  py::class_<Session>(m, "Session")
      .def(py::init<std::shared_ptr<Device>, const Scene&, const std::string&, const std::vector<std::string>&>(),
           "device"_a, "scene"_a, "method"_a, "args"_a)
      .def_property_readonly("width", &Session::width)
      .def_property_readonly("height", &Session::height)
      .def("resize", &Session::resize, "width"_a, "height"_a)
      .def("update_positions", &Session::updatePositions, "positions"_a)
      .def("set_time", &Session::setTime, "seconds"_a)
      .def("render", &Session::render, "args"_a);

  m.def("reference", &reference, "scene"_a, "args"_a, "gbuffer"_a);
}

}  // namespace sombra::python
