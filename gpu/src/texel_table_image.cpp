#include "texel_table_image.hpp"

#include <cstring>

#include "texel_image_rows.hpp"

namespace sombra::gpu {

Image createTexelTable(const Context& context, uint64_t texels, uint32_t width, vk::ImageUsageFlags usage) {
  return context.createImage(width, uint32_t(texelImageRows(texels, width)), vk::Format::eR32G32B32A32Uint,
                             vk::ImageUsageFlagBits::eStorage | usage, vk::ImageAspectFlagBits::eColor);
}

Image uploadTexelTable(const Context& context, const std::vector<glm::uvec4>& texels, uint32_t width) {
  const uint64_t rows = texelImageRows(texels.size(), width);
  Image image = createTexelTable(context, texels.size(), width, vk::ImageUsageFlagBits::eTransferDst);
  const vk::DeviceSize bytes = texelImageBytes(texels.size(), width);
  const Buffer staging = context.createBuffer(bytes, vk::BufferUsageFlagBits::eTransferSrc, Memory::HostVisible);
  std::memset(staging.mapped, 0, bytes);
  std::memcpy(staging.mapped, texels.data(), texels.size() * sizeof(glm::uvec4));
  using Stage = vk::PipelineStageFlagBits2;
  using Access = vk::AccessFlagBits2;
  const auto color = vk::ImageAspectFlagBits::eColor;
  context.submitAndWait([&](vk::CommandBuffer cmd) {
    imageBarrier(cmd, *image.image, color, vk::ImageLayout::eUndefined, vk::ImageLayout::eGeneral, Stage::eNone, {},
                 Stage::eCopy, Access::eTransferWrite);
    cmd.copyBufferToImage(*staging.buffer, *image.image, vk::ImageLayout::eGeneral,
                          vk::BufferImageCopy(0, 0, 0, vk::ImageSubresourceLayers(color, 0, 0, 1), {0, 0, 0},
                                              vk::Extent3D(width, uint32_t(rows), 1)));
    memoryBarrier(cmd, Stage::eCopy, Access::eTransferWrite, Stage::eAllCommands, Access::eMemoryRead);
  });
  return image;
}

}  // namespace sombra::gpu
