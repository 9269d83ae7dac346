#include "pipeline_cache.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "sombra/util/cache_directory.hpp"
#include "sombra/util/error.hpp"
#include "sombra/util/fnv_hash.hpp"

namespace sombra::gpu {
namespace {

constexpr char kMagic[8] = {'S', 'O', 'M', 'B', 'R', 'A', 'P', 'C'};
constexpr uint32_t kFormatVersion = 1;

struct FileHeader {
  char magic[8];
  uint32_t version;
  uint32_t headerBytes;
  uint64_t dataBytes;
  uint64_t checksum;
};
static_assert(sizeof(FileHeader) == 32);

uint64_t checksum(const std::vector<uint8_t>& data) {
  Fnv1a64 hash;
  hash.add(data.data(), data.size());
  return hash.value();
}

bool disabled() {
  const char* setting = std::getenv("SOMBRA_PIPELINE_CACHE");
  return setting != nullptr && std::string(setting) == "off";
}

// The cache data of `path`; throws InputError(path, problem) for a file that is not a valid cache
// of this device's driver.
std::vector<uint8_t> readCacheFile(const std::filesystem::path& path, const vk::PhysicalDeviceProperties& device) {
  const std::string name = path.string();
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(name, "cannot open the pipeline cache file");
  FileHeader header{};
  if (!file.read(reinterpret_cast<char*>(&header), sizeof header))
    throw InputError(name, "truncated pipeline cache header");
  if (std::memcmp(header.magic, kMagic, sizeof kMagic) != 0) throw InputError(name, "not a sombra pipeline cache file");
  if (header.version != kFormatVersion || header.headerBytes != sizeof header)
    throw InputError(name, fmt::format("pipeline cache format {} (header {} bytes), expected {} ({} bytes)",
                                       header.version, header.headerBytes, kFormatVersion, sizeof header));
  std::error_code error;
  const uint64_t fileBytes = std::filesystem::file_size(path, error);
  if (error || fileBytes != sizeof header + header.dataBytes)
    throw InputError(name, fmt::format("pipeline cache of {} bytes where its header says {}", fileBytes,
                                       sizeof header + header.dataBytes));
  std::vector<uint8_t> data(header.dataBytes);
  if (!file.read(reinterpret_cast<char*>(data.data()), std::streamsize(data.size())))
    throw InputError(name, "truncated pipeline cache data");
  if (checksum(data) != header.checksum) throw InputError(name, "pipeline cache checksum mismatch (corrupted file)");

  VkPipelineCacheHeaderVersionOne vulkan{};
  if (data.size() < sizeof vulkan) throw InputError(name, "pipeline cache data without its Vulkan header");
  std::memcpy(&vulkan, data.data(), sizeof vulkan);
  if (vulkan.headerVersion != VK_PIPELINE_CACHE_HEADER_VERSION_ONE || vulkan.headerSize < sizeof vulkan ||
      vulkan.headerSize > data.size())
    throw InputError(name, "pipeline cache data with an unknown Vulkan header");
  if (vulkan.vendorID != device.vendorID || vulkan.deviceID != device.deviceID)
    throw InputError(name, fmt::format("pipeline cache of device {:04x}:{:04x}, not of {} ({:04x}:{:04x})",
                                       vulkan.vendorID, vulkan.deviceID, device.deviceName.data(), device.vendorID,
                                       device.deviceID));
  if (std::memcmp(vulkan.pipelineCacheUUID, device.pipelineCacheUUID.data(), VK_UUID_SIZE) != 0)
    throw InputError(name, fmt::format("pipeline cache of another driver or driver version than {}'s "
                                       "(pipelineCacheUUID differs)",
                                       device.deviceName.data()));
  return data;
}

// Writes `bytes` to a fresh temporary file beside `path` and renames it over `path`.
void writeAtomically(const std::filesystem::path& path, const std::vector<char>& bytes) {
  std::filesystem::create_directories(path.parent_path());
  std::error_code ignored;
  std::string temporary = path.string() + ".XXXXXX";
  const int descriptor = ::mkstemp(temporary.data());
  if (descriptor < 0) throw std::system_error(errno, std::generic_category(), "cannot create " + temporary);
  std::FILE* file = ::fdopen(descriptor, "wb");
  if (!file) {
    ::close(descriptor);
    std::filesystem::remove(temporary, ignored);
    throw std::system_error(errno, std::generic_category(), "cannot open " + temporary);
  }
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  if (std::fclose(file) != 0 || !written) {
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error("cannot write " + temporary);
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, ignored);
    throw std::system_error(error, "cannot rename " + temporary);
  }
}

}  // namespace

PipelineCache::PipelineCache(const vk::raii::Device& device, const vk::PhysicalDeviceProperties& properties) {
  std::vector<uint8_t> data;
  if (!disabled()) {
    file_ = cacheDirectory() /
            fmt::format("pipeline-cache-{:04x}-{:04x}.bin", properties.vendorID, properties.deviceID);
    if (std::filesystem::exists(file_)) {
      try {
        data = readCacheFile(file_, properties);
      } catch (const InputError& e) {
        spdlog::warn("{}; ignoring it", e.what());
      }
    }
  }
  cache_ = vk::raii::PipelineCache(device, vk::PipelineCacheCreateInfo({}, data.size(), data.data()));
  loaded_ = !data.empty();
  loadedBytes_ = data.size();
  loadedChecksum_ = checksum(data);
}

void PipelineCache::save() noexcept {
  if (file_.empty()) return;
  try {
    const std::vector<uint8_t> data = cache_.getData();
    const uint64_t sum = checksum(data);
    if (data.size() == loadedBytes_ && sum == loadedChecksum_) return;
    FileHeader header{};
    std::memcpy(header.magic, kMagic, sizeof kMagic);
    header.version = kFormatVersion;
    header.headerBytes = sizeof header;
    header.dataBytes = data.size();
    header.checksum = sum;
    std::vector<char> bytes(sizeof header + data.size());
    std::memcpy(bytes.data(), &header, sizeof header);
    std::memcpy(bytes.data() + sizeof header, data.data(), data.size());
    writeAtomically(file_, bytes);
    loadedBytes_ = data.size();
    loadedChecksum_ = sum;
  } catch (const std::exception& e) {
    spdlog::warn("{}: cannot write the pipeline cache: {}", file_.string(), e.what());
  }
}

}  // namespace sombra::gpu
