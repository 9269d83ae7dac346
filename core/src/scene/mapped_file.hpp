#pragma once
// The whole content of a file, mapped read-only into memory for the readers that parse it in
// place (no copy, and pages the page cache already holds cost no read).
#include <cstddef>
#include <string>
#include <string_view>

namespace sombra {

class MappedFile {
 public:
  // Throws InputError(path, ...) when the file cannot be opened or mapped.
  explicit MappedFile(const std::string& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view bytes() const { return {static_cast<const char*>(data_), size_}; }

 private:
  void* data_ = nullptr;
  size_t size_ = 0;
};

}  // namespace sombra
