#version 460
#extension GL_EXT_ray_query : require
#extension GL_GOOGLE_include_directive : require
// One shadow ray per G-buffer sample towards the light, tMin 0 and no offset: candidate hits on
// the sample's own triangle are skipped, and so are the contact hits that only the rounding of the
// sample point produces, with the rule and tolerances of the CPU reference (shadow_tracer.cpp),
// and the hits that the light-plane rules of shadow_tracer.hpp exclude, decided by facing() on
// the same planes as the CPU; any other hit ends the query.
layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform accelerationStructureEXT scene;
layout(set = 0, binding = 1, rgba32f) uniform readonly image2D positions;
layout(set = 0, binding = 2, r32ui) uniform readonly uimage2D triangles;
layout(set = 0, binding = 3, r8) uniform writeonly image2DArray mask;
layout(set = 0, binding = 4, std430) readonly buffer Positions { float coordinates[]; };
layout(set = 0, binding = 5, std430) readonly buffer Triangles { uint indices[]; };
// Per triangle, topology's trianglePlane(): the planes the stencil methods decide facing on.
layout(set = 0, binding = 6, std430) readonly buffer Planes { vec4 planes[]; };

layout(push_constant) uniform Light {
  vec4 light;  // homogeneous: w != 0 point light at xyz / w, w = 0 direction towards it
  uvec2 size;
  float roundingTolerance;  // 4 ulps of the scene's largest coordinate, world units
  float coplanarTolerance;  // 64 such ulps
  uint maskLayer;           // the light's
} pc;

#include "shadow_volume_math.glslh"

const uint kNoHit = 0xffffffffu;

vec3 corner(uint triangle, uint k) {
  uint v = indices[3 * triangle + k];
  return vec3(coordinates[3 * v], coordinates[3 * v + 1], coordinates[3 * v + 2]);
}

#include "occluder_filter.glslh"

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(uvec2(pixel), pc.size))) return;
  uint own = imageLoad(triangles, pixel).r;
  if (own == kNoHit) {
    imageStore(mask, ivec3(pixel, pc.maskLayer), vec4(1.0));
    return;
  }
  vec3 origin = imageLoad(positions, pixel).xyz;
  vec3 direction;
  float tMax;
  if (pc.light.w != 0.0) {
    direction = pc.light.xyz / pc.light.w - origin;
    tMax = 1.0;
  } else {
    direction = pc.light.xyz;
    tMax = 1e30;
  }
  vec4 ownPlane = planes[own];
  bool inLightPlane = ownPlane != vec4(0.0) && facing(ownPlane, pc.light) == 0;
  vec3 own3 = faceNormal(own);
  vec3 ownUnit = dot(own3, own3) > 0.0 ? normalize(own3) : vec3(0.0);
  rayQueryEXT query;
  rayQueryInitializeEXT(query, scene, gl_RayFlagsTerminateOnFirstHitEXT, 0xff, origin, 0.0, direction, tMax);
  while (rayQueryProceedEXT(query)) {
    if (rayQueryGetIntersectionTypeEXT(query, false) != gl_RayQueryCandidateIntersectionTriangleEXT) continue;
    uint hit = uint(rayQueryGetIntersectionPrimitiveIndexEXT(query, false));
    if (hit == own || facing(planes[hit], pc.light) == 0 || (inLightPlane && touchesPlaneOnly(hit, ownPlane)))
      continue;
    if (!isContact(ownUnit, hit, rayQueryGetIntersectionTEXT(query, false), direction, pc.roundingTolerance,
                   pc.coplanarTolerance))
      rayQueryConfirmIntersectionEXT(query);
  }
  bool occluded = rayQueryGetIntersectionTypeEXT(query, true) != gl_RayQueryCommittedIntersectionNoneEXT;
  imageStore(mask, ivec3(pixel, pc.maskLayer), vec4(occluded ? 0.0 : 1.0));
}
