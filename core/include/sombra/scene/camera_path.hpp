#pragma once
// Camera flythroughs for benchmarks: keyframes as the thesis' framework writes them, Catmull-Rom
// between them, and orbits made from a scene's bounds.
#include <string>
#include <vector>

#include "sombra/scene/scene.hpp"

namespace sombra {

struct Keyframe {
  glm::vec3 position;
  glm::vec3 direction;  // not zero
  glm::vec3 up;         // not zero, not parallel to direction
};

// Reads one keyframe per non-empty line, "x,y,z,vx,vy,vz,ux,uy,uz" (commas or whitespace; lines
// starting with '#' are comments). Throws InputError(path, ...) naming the line for a missing
// file, a line of another shape, a number that is not finite, a zero view vector, an up vector
// zero or parallel to it, and a file without keyframes.
std::vector<Keyframe> loadKeyframes(const std::string& path);

// Writes one line per keyframe in the form loadKeyframes() reads, each float in the shortest
// form that reads back to the same float, after a '#' comment line naming the columns. Throws
// InputError(path, ...) when the file cannot be written.
void saveKeyframes(const std::string& path, const std::vector<Keyframe>& keyframes);

// `frames` (> 0) cameras along the uniform Catmull-Rom spline through the
// keyframes (at least one), the first and last frames exactly at the first and last keyframes
// and, when (frames - 1) is a multiple of (keyframes - 1), every keyframe exactly at a frame.
// Directions are normalized and up vectors made orthogonal to them; all get `fovYDegrees`.
std::vector<Camera> catmullRomPath(const std::vector<Keyframe>& keyframes, uint32_t frames, float fovYDegrees);

// `frames` (> 0) cameras on a circle around the centre of `bounds` (not empty), in the plane
// perpendicular to +y at 0.3 extents above the centre, far enough for the whole box to fit in
// `fovYDegrees` (1..170), each looking at the centre; one full turn without repeating frame 0.
std::vector<Camera> orbitPath(const Bounds& bounds, uint32_t frames, float fovYDegrees);

}  // namespace sombra
