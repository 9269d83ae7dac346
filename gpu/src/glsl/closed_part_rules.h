// The closed parts' rules as the shaders read them (closed_part_rules.hpp, closed_part_rules.glslh),
// in the common subset of C++ and GLSL (sombra/util/glsl_subset.h): per triangle its part
// (kNoClosedPart: none), per part the light's rule in 2 bits, kRulesPerWord parts a word.
#ifndef SOMBRA_GPU_GLSL_CLOSED_PART_RULES_H
#define SOMBRA_GPU_GLSL_CLOSED_PART_RULES_H

#include "sombra/util/glsl_subset.h"

SOMBRA_GLSL_BEGIN

SOMBRA_CONST uint kRulesPerWord = 16u;
SOMBRA_CONST uint kKeepAll = 0u;
SOMBRA_CONST uint kKeepLightFacing = 1u;
SOMBRA_CONST uint kKeepFacingAway = 2u;
SOMBRA_CONST uint kNoClosedPart = 0xffffffffu;

SOMBRA_GLSL_END

#endif  // SOMBRA_GPU_GLSL_CLOSED_PART_RULES_H
