#pragma once
// How 16-ray packets cover an image: tiles of tileWidth x (16 / tileWidth) pixels, row-major,
// lane = row in tile * tileWidth + column in tile. Edge tiles have lanes outside the image.
#include <cstdint>

namespace sombra {

struct PacketTiles {
  static constexpr uint32_t kLanes = 16;

  PacketTiles(uint32_t width, uint32_t height, uint32_t tileWidth)
      : width(width),
        height(height),
        tileWidth(tileWidth),
        tileHeight(kLanes / tileWidth),
        tilesX((width + tileWidth - 1) / tileWidth),
        tilesY((height + tileHeight - 1) / tileHeight) {
    for (uint32_t lane = 0; lane < kLanes; ++lane) {
      laneX[lane] = lane % tileWidth;
      laneY[lane] = lane / tileWidth;
    }
  }

  uint32_t count() const { return tilesX * tilesY; }
  uint32_t x0(uint32_t tile) const { return tile % tilesX * tileWidth; }
  uint32_t y0(uint32_t tile) const { return tile / tilesX * tileHeight; }

  uint32_t width, height;  // image
  uint32_t tileWidth;      // divides 16
  uint32_t tileHeight;
  uint32_t tilesX, tilesY;
  uint32_t laneX[kLanes], laneY[kLanes];  // offsets of each lane in its tile
};

}  // namespace sombra
