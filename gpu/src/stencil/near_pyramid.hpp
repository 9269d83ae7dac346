#pragma once
// When z-pass can count a view: no shadow-volume side may come near the camera.
//
// Z-pass counts, at each pixel, the camera's own count plus the volume faces rasterized in front
// of the sample. A side whose plane passes through the camera is seen edge on and rasterizes
// nothing, while the camera's count, with the camera on the volume's boundary, says in or out for
// the whole image (half the image inverted); one passing within rounding of the camera gets its
// clipped vertices near the eye, whose rounding is amplified by the division by their tiny view
// depth (columns of wrong pixels at the image's edge). Neither happens when every side keeps
// farther from the camera than the near plane's rectangle does: every point of a side in view then
// has a view depth beyond the near plane, as the G-buffer's own triangles have (near_plane.hpp).
//
// A side of a silhouette or triangle edge e is {X + t (X - L) : X on e, t >= 0} for a point light
// L ({X - t L.xyz} for a directional one). If a side point Y lies within r of the camera C, then
// X = (Y + t L) / (1 + t) lies in the convex hull of L and the ball of radius r around C, a cone
// that is the union of the balls of radius r (1 - s) around C + s (L - C), s in [0, 1] (for a
// directional light X = Y + t L.xyz lies within r of the ray from C towards L.xyz). So when no
// triangle edge meets that cone, no side of any method (the silhouette's edges and the
// per-triangle volumes' are all triangle edges; clipped sides are parts of them) comes within r of
// the camera. The cone is covered by capsules around the pieces [1 - 2^-k, 1 - 2^-(k+1)] of the
// segment, of radius r 2^-k, for k < 40; its tip, within 2^-40 of the segment's length from the
// light, is left out: an edge through the light has a side that collapses into the line of the
// edge (its far corners are the edge's own points seen from the light, at infinity in opposite
// directions), and a light so close to an edge without being on it is below the float resolution
// of a scene's lights and vertices.
#include <glm/glm.hpp>

#include "sombra/scene/scene.hpp"
#include "sombra/scene/triangle_tree.hpp"
#include "sombra/topology/adjacency.hpp"

namespace sombra::gpu {

// Whether a side of `light`'s volume may come within `reach` of `eye`: some edge with a side meets
// the cone above. `tree` and `adjacency` are those of `scene`, all in the scene's local frame, as
// are `eye` and `light`. False only when no side can.
bool volumeSidesMayReachCamera(const Scene& scene, const TriangleTree& tree, const EdgeAdjacency& adjacency,
                               const glm::vec3& eye, float reach, const glm::vec4& light);

}  // namespace sombra::gpu
