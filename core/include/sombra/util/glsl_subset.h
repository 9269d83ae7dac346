// The common subset of C++ and GLSL. A header written in it (named *.h: topology/facing.h, the
// push-constant blocks under gpu/src/) is #included by shaders (GL_GOOGLE_include_directive) and
// by C++ alike, so that a constant, a function or a push-constant block has one definition.
//
// In C++ the GLSL types live in sombra::glsl: uint, and vec4, uvec4, uvec2 and mat4 as glm's with
// the base alignments of std430 (16, 16, 8, 16), so that a struct of them, floats, ints and uints
// (and arrays of these) has the offsets and size of the GLSL struct or block with the same members
// (push constants and storage buffers are laid out by std430).
// There is no vec3: its std430 size (12) and alignment (16) differ from any C++ type's. Each block's
// or struct's header asserts its offsets and size (std430's, by hand) with offsetof and sizeof.
//
// SOMBRA_GLSL_BEGIN and SOMBRA_GLSL_END open and close namespace sombra::glsl in C++, where a
// shared header's definitions live (nothing in GLSL).
//   SOMBRA_PUSH_CONSTANTS(Name) members SOMBRA_END_PUSH_CONSTANTS(instance)
// declares `layout(push_constant) uniform Name { members } instance;` in GLSL and
// `struct Name { members };` in C++.
// SOMBRA_CONST is `const` in GLSL and `inline constexpr` in C++, SOMBRA_INLINE nothing and
// `inline`; SOMBRA_PRECISE is GLSL's `precise` (C++ builds with -ffp-contract=off instead).
#ifndef SOMBRA_UTIL_GLSL_SUBSET_H
#define SOMBRA_UTIL_GLSL_SUBSET_H

#ifdef __cplusplus

#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

namespace sombra::glsl {

using uint = std::uint32_t;

struct alignas(16) vec4 : glm::vec4 {
  using glm::vec4::vec4;
  vec4() = default;
  constexpr vec4(const glm::vec4& v) : glm::vec4(v) {}
};

struct alignas(16) uvec4 : glm::uvec4 {
  using glm::uvec4::uvec4;
  uvec4() = default;
  constexpr uvec4(const glm::uvec4& v) : glm::uvec4(v) {}
};

struct alignas(8) uvec2 : glm::uvec2 {
  using glm::uvec2::uvec2;
  uvec2() = default;
  constexpr uvec2(const glm::uvec2& v) : glm::uvec2(v) {}
};

struct alignas(16) mat4 : glm::mat4 {
  using glm::mat4::mat4;
  mat4() = default;
  constexpr mat4(const glm::mat4& m) : glm::mat4(m) {}
};

}  // namespace sombra::glsl

#define SOMBRA_GLSL_BEGIN namespace sombra::glsl {
#define SOMBRA_GLSL_END }
#define SOMBRA_INLINE inline
#define SOMBRA_CONST inline constexpr
#define SOMBRA_PRECISE
#define SOMBRA_PUSH_CONSTANTS(Name) struct Name {
#define SOMBRA_END_PUSH_CONSTANTS(instance) };

#else

#define SOMBRA_GLSL_BEGIN
#define SOMBRA_GLSL_END
#define SOMBRA_INLINE
#define SOMBRA_CONST const
#define SOMBRA_PRECISE precise
#define SOMBRA_PUSH_CONSTANTS(Name) layout(push_constant) uniform Name {
#define SOMBRA_END_PUSH_CONSTANTS(instance) } instance;

#endif

#endif  // SOMBRA_UTIL_GLSL_SUBSET_H
