#include "sombra/reference/embree_scene.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include <fmt/core.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace sombra {
namespace {

const char* errorName(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE: return "no error";
    case RTC_ERROR_UNKNOWN: return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
  }
  return "unrecognized error";
}

}  // namespace

// Embree reports the message of an error only to the device's callback; it is kept here until the
// next check turns it into an exception (throwing through Embree's C frames is not allowed).
struct EmbreeScene::ErrorLog {
  std::mutex mutex;
  std::string message;

  static void record(void* user, RTCError code, const char* text) {
    auto* log = static_cast<ErrorLog*>(user);
    const std::lock_guard lock(log->mutex);
    if (log->message.empty()) log->message = fmt::format("{}: {}", errorName(code), text ? text : "");
  }
};

EmbreeScene::EmbreeScene(const Scene& scene) : errors_(std::make_unique<ErrorLog>()) {
  const auto start = std::chrono::steady_clock::now();
  device_ = rtcNewDevice(nullptr);
  if (!device_)
    throw std::runtime_error(fmt::format("Embree: cannot create device: {}", errorName(rtcGetDeviceError(nullptr))));
  rtcSetDeviceErrorFunction(device_, &ErrorLog::record, errors_.get());
  try {
    scene_ = rtcNewScene(device_);
    throwIfError("rtcNewScene");
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    triangleCount_ = uint32_t(scene.triangles.size());
    for (const glm::vec3& p : scene.positions)
      coordinateScale_ = std::max({coordinateScale_, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    if (triangleCount_ > 0) {
      RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
      throwIfError("rtcNewGeometry");
      // Buffers Embree allocates carry the padding its SIMD vertex loads read past the end;
      // a std::vector does not, so the soup is copied rather than shared.
      auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
          geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, sizeof(glm::vec3), scene.positions.size()));
      auto* indices = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
          geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, sizeof(glm::uvec3), scene.triangles.size()));
      if (!vertices || !indices) {
        rtcReleaseGeometry(geometry);
        throwIfError("rtcSetNewGeometryBuffer");
        throw std::runtime_error("Embree: rtcSetNewGeometryBuffer returned no buffer");
      }
      static_assert(sizeof(glm::vec3) == 3 * sizeof(float) && sizeof(glm::uvec3) == 3 * sizeof(uint32_t));
      std::memcpy(vertices, scene.positions.data(), scene.positions.size() * sizeof(glm::vec3));
      std::memcpy(indices, scene.triangles.data(), scene.triangles.size() * sizeof(glm::uvec3));
      vertices_ = vertices;
      indices_ = indices;
      planes_.resize(triangleCount_);
      tbb::parallel_for(tbb::blocked_range<uint32_t>(0, triangleCount_, 1 << 14), [&](const auto& r) {
        for (uint32_t t = r.begin(); t != r.end(); ++t)
          planes_[t] = trianglePlane(corner(t, 0), corner(t, 1), corner(t, 2));
      });
      rtcCommitGeometry(geometry);
      rtcAttachGeometry(scene_, geometry);
      rtcReleaseGeometry(geometry);
      throwIfError("geometry setup");
    }
    rtcCommitScene(scene_);
    throwIfError("rtcCommitScene");
  } catch (...) {
    if (scene_) rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
    throw;
  }
  buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

EmbreeScene::~EmbreeScene() {
  rtcReleaseScene(scene_);
  rtcReleaseDevice(device_);
}

void EmbreeScene::throwIfError(const std::string& operation) const {
  const RTCError code = rtcGetDeviceError(device_);
  if (code == RTC_ERROR_NONE) return;
  std::string message;
  {
    const std::lock_guard lock(errors_->mutex);
    message.swap(errors_->message);
  }
  throw std::runtime_error(
      fmt::format("Embree {} failed: {}", operation, message.empty() ? errorName(code) : message));
}

}  // namespace sombra
