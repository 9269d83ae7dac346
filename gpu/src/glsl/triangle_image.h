// The layout of the triangle image (triangle_image.glslh, triangle_image.hpp), in the common subset
// of C++ and GLSL (sombra/util/glsl_subset.h).
#ifndef SOMBRA_GPU_GLSL_TRIANGLE_IMAGE_H
#define SOMBRA_GPU_GLSL_TRIANGLE_IMAGE_H

#include "sombra/util/glsl_subset.h"

SOMBRA_GLSL_BEGIN

// Triangle t's three texels are at x = 3 (t % kTrianglesPerImageRow) + k, y = t / kTrianglesPerImageRow.
SOMBRA_CONST uint kTrianglesPerImageRow = 1024u;

SOMBRA_GLSL_END

#endif  // SOMBRA_GPU_GLSL_TRIANGLE_IMAGE_H
