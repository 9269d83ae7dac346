#include "sombra/reference/gbuffer.hpp"

#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "flush_denormals.hpp"
#include "packet_tiles.hpp"
#include "sample_position.hpp"
#include "sombra/reference/pinhole_rays.hpp"

namespace sombra {

GBuffer traceGBuffer(const EmbreeScene& embree, const Scene& scene, const Camera& camera, uint32_t width,
                     uint32_t height) {
  GBuffer g;
  g.width = width;
  g.height = height;
  const size_t pixels = size_t(width) * height;
  g.position.assign(pixels, glm::vec3(0.0f));
  g.normal.assign(pixels, glm::vec3(0.0f));
  g.triangle.assign(pixels, GBuffer::kNoHit);
  if (pixels == 0) return g;

  const PinholeRays rays(camera, width, height);
  const PacketTiles tiles{width, height, 4};
  tbb::parallel_for(tbb::blocked_range<uint32_t>(0, tiles.count()), [&](const tbb::blocked_range<uint32_t>& range) {
    const ScopedFlushDenormals flushDenormals;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (uint32_t tile = range.begin(); tile != range.end(); ++tile) {
      alignas(64) int valid[PacketTiles::kLanes];
      RTCRayHit16 packet;
      const uint32_t x0 = tiles.x0(tile), y0 = tiles.y0(tile);
      for (uint32_t lane = 0; lane < PacketTiles::kLanes; ++lane) {
        const uint32_t x = x0 + tiles.laneX[lane], y = y0 + tiles.laneY[lane];
        valid[lane] = x < width && y < height ? -1 : 0;
        const glm::vec3 d = rays.direction(float(x) + 0.5f, float(y) + 0.5f);
        packet.ray.org_x[lane] = rays.origin().x;
        packet.ray.org_y[lane] = rays.origin().y;
        packet.ray.org_z[lane] = rays.origin().z;
        packet.ray.dir_x[lane] = d.x;
        packet.ray.dir_y[lane] = d.y;
        packet.ray.dir_z[lane] = d.z;
        packet.ray.tnear[lane] = 0.0f;
        packet.ray.tfar[lane] = std::numeric_limits<float>::infinity();
        packet.ray.time[lane] = 0.0f;
        packet.ray.mask[lane] = ~0u;
        packet.ray.id[lane] = lane;
        packet.ray.flags[lane] = 0;
        packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
        packet.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect16(valid, embree.handle(), &context, &packet);
      for (uint32_t lane = 0; lane < PacketTiles::kLanes; ++lane) {
        if (!valid[lane] || packet.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) continue;
        const size_t i = size_t(y0 + tiles.laneY[lane]) * width + x0 + tiles.laneX[lane];
        const glm::vec3 d(packet.ray.dir_x[lane], packet.ray.dir_y[lane], packet.ray.dir_z[lane]);
        const uint32_t triangle = packet.hit.primID[lane];
        const glm::uvec3 t = scene.triangles[triangle];
        g.position[i] = samplePosition(rays.origin(), d, scene.positions[t.x], scene.positions[t.y], scene.positions[t.z]);
        g.normal[i] = facingNormal(scene.positions[t.x], scene.positions[t.y], scene.positions[t.z], d);
        g.triangle[i] = triangle;
      }
    }
  });
  embree.throwIfError("rtcIntersect16");
  return g;
}

}  // namespace sombra
