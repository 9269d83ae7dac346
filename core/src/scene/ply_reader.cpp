#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "readers.hpp"
#include "sombra/util/error.hpp"
#include "soup_assembler.hpp"
#include "text_scanner.hpp"

namespace sombra {
namespace {

enum class Type : uint8_t { I8, U8, I16, U16, I32, U32, F32, F64 };

std::optional<Type> typeNamed(std::string_view name) {
  if (name == "char" || name == "int8") return Type::I8;
  if (name == "uchar" || name == "uint8") return Type::U8;
  if (name == "short" || name == "int16") return Type::I16;
  if (name == "ushort" || name == "uint16") return Type::U16;
  if (name == "int" || name == "int32") return Type::I32;
  if (name == "uint" || name == "uint32") return Type::U32;
  if (name == "float" || name == "float32") return Type::F32;
  if (name == "double" || name == "float64") return Type::F64;
  return std::nullopt;
}

size_t sizeOf(Type type) {
  switch (type) {
    case Type::I8:
    case Type::U8:
      return 1;
    case Type::I16:
    case Type::U16:
      return 2;
    case Type::I32:
    case Type::U32:
    case Type::F32:
      return 4;
    case Type::F64:
      return 8;
  }
  return 0;
}

bool isInteger(Type type) { return type != Type::F32 && type != Type::F64; }

struct Property {
  std::string name;
  Type type = Type::F32;  // of the value, or of each list item
  bool list = false;
  Type countType = Type::U8;
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
};

enum class Format { Ascii, LittleEndian, BigEndian };

struct Header {
  Format format = Format::Ascii;
  std::vector<Element> elements;
  size_t dataOffset = 0;  // first byte after the end_header line
  uint64_t dataLine = 1;  // line number of that byte (ASCII)
};

Header parseHeader(const std::string& path, std::string_view bytes) {
  TextScanner text(bytes);
  const auto fail = [&](const std::string& problem) {
    throw InputError(path, fmt::format("line {} of the PLY header: {}", text.line(), problem));
  };
  if (text.tokenOnLine() != "ply" || !text.tokenOnLine().empty()) fail("does not start with the line 'ply'");
  text.nextLine();
  Header header;
  bool haveFormat = false;
  while (true) {
    if (text.atEnd()) fail(fmt::format("the file ends (at byte {}) before end_header", bytes.size()));
    const std::string_view keyword = text.tokenOnLine();
    if (keyword == "end_header") break;
    if (keyword == "format") {
      const std::string_view format = text.tokenOnLine();
      if (format == "ascii") {
        header.format = Format::Ascii;
      } else if (format == "binary_little_endian") {
        header.format = Format::LittleEndian;
      } else if (format == "binary_big_endian") {
        header.format = Format::BigEndian;
      } else {
        fail(fmt::format("unknown format '{}'", format));
      }
      haveFormat = true;
    } else if (keyword == "element") {
      Element element;
      element.name = text.tokenOnLine();
      const std::string_view count = text.tokenOnLine();
      if (element.name.empty() || parseInteger(count, element.count) != NumberStatus::Ok)
        fail(fmt::format("expected 'element NAME COUNT', got element '{}' '{}'", element.name, count));
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) fail("property before any element");
      Property property;
      std::string_view type = text.tokenOnLine();
      if (type == "list") {
        property.list = true;
        const std::string_view countType = text.tokenOnLine();
        const auto count = typeNamed(countType);
        if (!count || !isInteger(*count)) fail(fmt::format("list count type '{}' is not an integer type", countType));
        property.countType = *count;
        type = text.tokenOnLine();
      }
      const auto value = typeNamed(type);
      if (!value) fail(fmt::format("unknown property type '{}'", type));
      property.type = *value;
      property.name = text.tokenOnLine();
      if (property.name.empty()) fail("property without a name");
      header.elements.back().properties.push_back(std::move(property));
    }  // comment, obj_info and lines unknown to the format are skipped, as Assimp does
    text.nextLine();
  }
  if (!haveFormat) fail("end_header before any format line");
  text.nextLine();
  header.dataOffset = text.offset();
  header.dataLine = text.line();
  return header;
}

// Where the values of an element are and how the reader uses them.
struct Layout {
  const Element* vertex = nullptr;
  const Element* face = nullptr;
  int x = -1, y = -1, z = -1;  // property numbers in vertex
  int indices = -1;            // property number in face
};

Layout findLayout(const std::string& path, const Header& header) {
  Layout layout;
  for (const Element& e : header.elements) {
    if (e.name == "vertex" && !layout.vertex) layout.vertex = &e;
    if (e.name == "face" && !layout.face) layout.face = &e;
  }
  if (!layout.vertex) throw InputError(path, "PLY header has no vertex element");
  for (size_t p = 0; p < layout.vertex->properties.size(); ++p) {
    const Property& property = layout.vertex->properties[p];
    int* slot = property.name == "x"   ? &layout.x
                : property.name == "y" ? &layout.y
                : property.name == "z" ? &layout.z
                                       : nullptr;
    if (slot && !property.list && *slot < 0) *slot = static_cast<int>(p);
  }
  if (layout.x < 0 || layout.y < 0 || layout.z < 0)
    throw InputError(path, "PLY vertex element lacks one of the scalar properties x, y, z");
  if (layout.vertex->count > std::numeric_limits<uint32_t>::max())
    throw InputError(path, fmt::format("PLY has {} vertices, more than 2^32 - 1", layout.vertex->count));
  if (!layout.face) return layout;
  for (size_t p = 0; p < layout.face->properties.size(); ++p) {
    const Property& property = layout.face->properties[p];
    if (property.list && (property.name == "vertex_indices" || property.name == "vertex_index")) {
      if (!isInteger(property.type))
        throw InputError(path, fmt::format("PLY face property '{}' has non-integer indices", property.name));
      layout.indices = static_cast<int>(p);
      break;
    }
  }
  if (layout.indices < 0) throw InputError(path, "PLY face element has no list vertex_indices");
  return layout;
}

uint16_t swapBytes(uint16_t v) { return __builtin_bswap16(v); }
uint32_t swapBytes(uint32_t v) { return __builtin_bswap32(v); }
uint64_t swapBytes(uint64_t v) { return __builtin_bswap64(v); }

// Values of a binary body, bounds-checked; errors name the byte offset.
class BinarySource {
 public:
  BinarySource(const std::string& path, std::string_view bytes, size_t offset, bool bigEndian)
      : path_(path), bytes_(bytes), pos_(offset), swap_(bigEndian != (std::endian::native == std::endian::big)) {}

  double number(Type type) {
    switch (type) {
      case Type::I8:
        return static_cast<int8_t>(raw<uint8_t>());
      case Type::U8:
        return raw<uint8_t>();
      case Type::I16:
        return static_cast<int16_t>(raw<uint16_t>());
      case Type::U16:
        return raw<uint16_t>();
      case Type::I32:
        return static_cast<int32_t>(raw<uint32_t>());
      case Type::U32:
        return raw<uint32_t>();
      case Type::F32:
        return std::bit_cast<float>(raw<uint32_t>());
      case Type::F64:
        return std::bit_cast<double>(raw<uint64_t>());
    }
    return 0.0;
  }
  // A float property is returned as stored (no round trip through double changes it, NaN aside).
  float coordinate(Type type) {
    return type == Type::F32 ? std::bit_cast<float>(raw<uint32_t>()) : static_cast<float>(number(type));
  }
  int64_t integer(Type type) { return static_cast<int64_t>(number(type)); }
  void skip(Type type, uint64_t count) {
    const uint64_t size = sizeOf(type) * count;
    if (count > bytes_.size() || size > bytes_.size() - pos_) truncated();
    pos_ += size;
  }
  // A cheap mark of the current place, and its description for an error message.
  uint64_t mark() const { return pos_; }
  static std::string where(uint64_t mark) { return fmt::format("byte {}", mark); }
  // Whether `count` records of at least `size` bytes can still follow.
  bool fits(uint64_t count, uint64_t size) const { return size == 0 || count <= (bytes_.size() - pos_) / size; }

 private:
  template <typename T>
  T raw() {
    if (bytes_.size() - pos_ < sizeof(T)) truncated();
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    if constexpr (sizeof(T) > 1) {
      if (swap_) v = swapBytes(v);
    }
    return v;
  }
  [[noreturn]] void truncated() const {
    throw InputError(path_, fmt::format("byte {}: binary PLY data ends early (file size {})", pos_, bytes_.size()));
  }

  const std::string& path_;
  std::string_view bytes_;
  size_t pos_;
  bool swap_;
};

// Values of an ASCII body: whitespace-separated tokens; errors name the line.
class AsciiSource {
 public:
  AsciiSource(const std::string& path, std::string_view bytes, size_t offset, uint64_t line)
      : path_(path), text_(bytes.substr(offset)), firstLine_(line), size_(bytes.size() - offset) {}

  float coordinate(Type) {
    const std::string_view t = next();
    float value = 0.0f;
    const NumberStatus status = parseFloat(t, value);
    if (status == NumberStatus::Malformed) fail(fmt::format("'{}' is not a number", t));
    if (status == NumberStatus::OutOfRange) value = t.front() == '-' ? -INFINITY : INFINITY;
    return value;
  }
  int64_t integer(Type) {
    const std::string_view t = next();
    int64_t value = 0;
    if (parseInteger(t, value) != NumberStatus::Ok) fail(fmt::format("'{}' is not an integer", t));
    return value;
  }
  void skip(Type, uint64_t count) {
    for (uint64_t i = 0; i < count; ++i) next();
  }
  uint64_t mark() const { return text_.line() + firstLine_ - 1; }
  static std::string where(uint64_t mark) { return fmt::format("line {}", mark); }
  // A value takes at least two bytes (a digit and a separator), the last one maybe one.
  bool fits(uint64_t count, uint64_t values) const { return values == 0 || count <= (size_ + 1) / (2 * values); }

 private:
  std::string_view next() {
    const std::string_view t = text_.token();
    if (t.empty()) fail("ASCII PLY data ends early");
    return t;
  }
  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(path_, fmt::format("{}: {}", where(mark()), problem));
  }

  const std::string& path_;
  TextScanner text_;
  uint64_t firstLine_;
  size_t size_;
};

// Fewest bytes (binary) or values (ASCII) one instance of the element takes: lists count as empty.
uint64_t minimumRecord(const Element& element, bool binary) {
  uint64_t size = 0;
  for (const Property& p : element.properties) size += binary ? sizeOf(p.list ? p.countType : p.type) : 1;
  return size;
}

template <typename Source>
void readBody(const std::string& path, const Header& header, const Layout& layout, Source& source, Scene& scene) {
  SoupAssembler out(path, scene);
  const bool binary = header.format != Format::Ascii;
  out.beginMesh("mesh 0", glm::vec3(1.0f));
  // Splitting a polygon needs its corners' positions: faces that come before the vertices are
  // kept as read until the vertices are there.
  std::vector<uint32_t> polygon, deferredCorners, deferredSizes;
  bool haveVertices = false, haveFaces = layout.face == nullptr;
  for (const Element& element : header.elements) {
    if (!source.fits(element.count, minimumRecord(element, binary)))
      throw InputError(path, fmt::format("{}: PLY element '{}' declares {} items, more than the rest of the file holds",
                                         Source::where(source.mark()), element.name, element.count));
    const bool isVertex = &element == layout.vertex, isFace = &element == layout.face;
    if (isVertex) scene.positions.reserve(element.count);
    if (isFace) scene.triangles.reserve(element.count);
    for (uint64_t i = 0; i < element.count; ++i) {
      float xyz[3] = {0.0f, 0.0f, 0.0f};
      for (size_t p = 0; p < element.properties.size(); ++p) {
        const Property& property = element.properties[p];
        const int slot = !isVertex               ? -1
                         : p == size_t(layout.x) ? 0
                         : p == size_t(layout.y) ? 1
                         : p == size_t(layout.z) ? 2
                                                 : -1;
        if (slot >= 0) {
          const uint64_t at = source.mark();
          xyz[slot] = source.coordinate(property.type);
          if (!std::isfinite(xyz[slot]))
            throw InputError(path, fmt::format("{}: vertex {} coordinate {} is not finite ({})", Source::where(at), i,
                                               property.name, xyz[slot]));
          continue;
        }
        if (!property.list) {
          source.skip(property.type, 1);
          continue;
        }
        const uint64_t at = source.mark();
        const int64_t count = source.integer(property.countType);
        if (count < 0 || !source.fits(uint64_t(count), binary ? sizeOf(property.type) : 1))
          throw InputError(path, fmt::format("{}: {} {} list '{}' has {} items, more than the rest of the file holds",
                                             Source::where(at), element.name, i, property.name, count));
        if (!isFace || p != size_t(layout.indices)) {
          source.skip(property.type, uint64_t(count));
          continue;
        }
        polygon.clear();
        for (int64_t k = 0; k < count; ++k) {
          const uint64_t at = source.mark();
          const int64_t index = source.integer(property.type);
          if (index < 0 || uint64_t(index) >= layout.vertex->count)
            throw InputError(path, fmt::format("{}: face {} vertex index {} out of range ({} vertices)",
                                               Source::where(at), i, index, layout.vertex->count));
          polygon.push_back(static_cast<uint32_t>(index));
        }
        if (haveVertices) {
          out.polygon(polygon);
        } else {
          deferredCorners.insert(deferredCorners.end(), polygon.begin(), polygon.end());
          deferredSizes.push_back(static_cast<uint32_t>(count));
        }
      }
      if (isVertex) scene.positions.emplace_back(xyz[0], xyz[1], xyz[2]);
    }
    haveVertices |= isVertex;
    haveFaces |= isFace;
    if (haveVertices && haveFaces) break;  // whatever follows is not needed
  }
  size_t next = 0;
  for (const uint32_t n : deferredSizes) {
    polygon.assign(deferredCorners.begin() + next, deferredCorners.begin() + next + n);
    out.polygon(polygon);
    next += n;
  }
  out.finish();
}

}  // namespace

Scene readPly(const std::string& path, std::string_view bytes) {
  const Header header = parseHeader(path, bytes);
  const Layout layout = findLayout(path, header);
  Scene scene;
  if (header.format == Format::Ascii) {
    AsciiSource source(path, bytes, header.dataOffset, header.dataLine);
    readBody(path, header, layout, source, scene);
  } else {
    BinarySource source(path, bytes, header.dataOffset, header.format == Format::BigEndian);
    readBody(path, header, layout, source, scene);
  }
  return scene;
}

}  // namespace sombra
