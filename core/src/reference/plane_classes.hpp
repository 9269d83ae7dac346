#pragma once
// Triangles that lie in one exact plane, found once per scene so that the referee skips a
// sample's coplanar neighbours (the sample lies exactly in their plane, so none of them crosses
// its segment) before any test. A sufficient condition only: planeClass[s] == planeClass[t]
// implies that every corner of s and of t lies exactly in one plane; coplanar triangles may still
// get different classes (those the float key below puts in different buckets), which the referee
// then decides by its other tests.
//
// Triangles are bucketed by their float plane (unit normal and offset, quantized); the first
// triangle of a bucket with non-collinear corners (CGAL's exact predicate) is its representative,
// and another triangle of the bucket joins its class only where coplanar() (filtered exact) finds
// all three of its corners in the representative's plane. Every other triangle is a class of its
// own (its own index); a collinear triangle never represents one.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace sombra {

// `staticFilter`: every coordinate at most kStaticFilterLimit in magnitude (filtered_sample.hpp).
std::vector<uint32_t> planeClasses(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles,
                                   bool staticFilter);

}  // namespace sombra
