#pragma once
// The device's VkPipelineCache, kept between runs in the user's cache directory (cacheDirectory():
// $XDG_CACHE_HOME/sombra, else ~/.cache/sombra), one file per device:
// pipeline-cache-<vendorID>-<deviceID>.bin (hexadecimal IDs). The environment variable
// SOMBRA_PIPELINE_CACHE=off keeps the cache in memory only: no file is read or written.
//
// File layout (little endian): magic "SOMBRAPC", u32 format version, u32 header bytes, u64 data
// bytes, u64 FNV-1a-64 (Fnv1a64) of the data, then the data of vkGetPipelineCacheData. A file that
// is truncated, fails its checksum, or whose data header (VkPipelineCacheHeaderVersionOne) names
// another vendor, device or pipelineCacheUUID (another driver or driver version) is ignored with
// a warning (spdlog) naming the file and the problem; the driver never sees it.
//
// Threading: as the context (one thread at a time); other processes may load and save the same
// file at any time.
#include <cstdint>
#include <filesystem>

#include <vulkan/vulkan_raii.hpp>

namespace sombra::gpu {

class PipelineCache {
 public:
  // An empty cache, or the file's data where it is valid for `properties`' device. The device
  // must outlive the cache.
  PipelineCache(const vk::raii::Device& device, const vk::PhysicalDeviceProperties& properties);
  PipelineCache(const PipelineCache&) = delete;
  PipelineCache& operator=(const PipelineCache&) = delete;

  // Writes the file when the data changed since it was loaded, to a temporary file beside it that
  // is then renamed over it, so no process ever reads half a file. Failures are warnings.
  void save() noexcept;

  const vk::raii::PipelineCache& cache() const { return cache_; }
  // Empty when the cache is kept in memory only.
  const std::filesystem::path& file() const { return file_; }
  // Whether the file existed, was valid and was handed to the driver.
  bool loaded() const { return loaded_; }

 private:
  vk::raii::PipelineCache cache_{nullptr};
  std::filesystem::path file_;
  bool loaded_ = false;
  uint64_t loadedChecksum_ = 0;  // of the data handed to the driver (0 bytes: nothing loaded)
  uint64_t loadedBytes_ = 0;
};

}  // namespace sombra::gpu
