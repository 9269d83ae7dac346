#include "sombra/image/image.hpp"

#include <stdexcept>

#include <fmt/core.h>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

#include "sombra/util/error.hpp"

namespace sombra {

Image maskImage(uint32_t width, uint32_t height, const std::vector<uint8_t>& mask) {
  if (mask.size() != size_t(width) * height)
    throw std::invalid_argument(fmt::format("maskImage: mask has {} values, {}x{} needs {}", mask.size(),
                                            width, height, size_t(width) * height));
  Image image(width, height, 1);
  for (size_t i = 0; i < mask.size(); ++i) image.pixels[i] = mask[i] ? 255 : 0;
  return image;
}

void writePng(const std::string& path, const Image& image) {
  if ((image.channels != 1 && image.channels != 3) ||
      image.pixels.size() != size_t(image.width) * image.height * image.channels || image.width == 0 ||
      image.height == 0)
    throw std::invalid_argument(fmt::format("writePng: {}x{} image with {} channels has {} bytes", image.width,
                                            image.height, image.channels, image.pixels.size()));
  const int stride = int(image.width * image.channels);
  if (!stbi_write_png(path.c_str(), int(image.width), int(image.height), int(image.channels),
                      image.pixels.data(), stride))
    throw InputError(path, "cannot write PNG file");
}

}  // namespace sombra
