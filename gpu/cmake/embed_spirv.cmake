# cmake -DSPV=in.spv -DCPP=out.cpp -DSYMBOL=name -P embed_spirv.cmake
# Writes out.cpp defining sombra::gpu::shader_<name>(): the SPIR-V words of in.spv.
file(READ ${SPV} hex HEX)
string(LENGTH "${hex}" length)
math(EXPR remainder "${length} % 8")
if(length EQUAL 0 OR NOT remainder EQUAL 0)
  message(FATAL_ERROR "${SPV} is not a SPIR-V module (size ${length} hex digits)")
endif()
# SPIR-V words are little-endian: bytes b0 b1 b2 b3 form 0xb3b2b1b0.
string(REGEX REPLACE "(..)(..)(..)(..)" "0x\\4\\3\\2\\1u," words "${hex}")
file(WRITE ${CPP} "// Generated from ${SPV} by embed_spirv.cmake.\n#include <cstdint>\n#include <vector>\n\n"
  "namespace sombra::gpu {\nconst std::vector<uint32_t>& shader_${SYMBOL}() {\n"
  "  static const std::vector<uint32_t> words = {${words}};\n  return words;\n}\n}  // namespace sombra::gpu\n")
