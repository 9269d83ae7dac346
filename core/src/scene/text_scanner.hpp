#pragma once
// Tokens and numbers of the text mesh formats (OBJ, ASCII PLY, ASCII STL), read from the bytes of
// the whole file. Numbers are converted by std::from_chars, so a float is the correctly rounded
// value of the decimal written in the file (what strtof gives), never one ulp off.
#include <charconv>
#include <cstdint>
#include <string_view>
#include <system_error>

namespace sombra {

// Blanks separate tokens on a line; '\r' counts as one so that CRLF files read like LF files.
inline bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

class TextScanner {
 public:
  explicit TextScanner(std::string_view text) : text_(text) {}

  bool atEnd() const { return pos_ >= text_.size(); }
  // 1-based number of the line the next token starts on.
  uint64_t line() const { return line_; }

  // The next token on the current line; empty at the end of the line (the newline is not consumed).
  std::string_view tokenOnLine() {
    while (pos_ < text_.size() && isBlank(text_[pos_])) ++pos_;
    const size_t start = pos_;
    while (pos_ < text_.size() && !isBlank(text_[pos_]) && text_[pos_] != '\n') ++pos_;
    return text_.substr(start, pos_ - start);
  }

  // The next token, on this line or a later one; empty only at the end of the text.
  std::string_view token() {
    skipWhitespace();
    return tokenOnLine();
  }

  // The rest of the current line without surrounding blanks; the newline is not consumed.
  std::string_view restOfLine() {
    while (pos_ < text_.size() && isBlank(text_[pos_])) ++pos_;
    size_t end = pos_;
    while (end < text_.size() && text_[end] != '\n') ++end;
    std::string_view rest = text_.substr(pos_, end - pos_);
    while (!rest.empty() && isBlank(rest.back())) rest.remove_suffix(1);
    pos_ = end;
    return rest;
  }

  // Moves past the next newline (or to the end of the text).
  void nextLine() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    if (pos_ < text_.size()) {
      ++pos_;
      ++line_;
    }
  }

  // Byte offset of the next character.
  size_t offset() const { return pos_; }

 private:
  void skipWhitespace() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
      } else if (!isBlank(c)) {
        break;
      }
      ++pos_;
    }
  }

  std::string_view text_;
  size_t pos_ = 0;
  uint64_t line_ = 1;
};

enum class NumberStatus { Ok, Malformed, OutOfRange };

// Drops one leading '+', which from_chars does not take; false when nothing that could be a
// number is left ("", "+", "+-1").
inline bool stripPlus(std::string_view& token) {
  const bool plus = !token.empty() && token.front() == '+';
  if (plus) token.remove_prefix(1);
  return !token.empty() && !(plus && token.front() == '-');
}

// The whole token as a float, correctly rounded; a leading '+' is allowed (from_chars does not
// take it). "nan" and "inf" parse (the readers report them as not finite); a magnitude too small
// for a float becomes a signed zero, as strtof rounds it, one too large is OutOfRange.
inline NumberStatus parseFloat(std::string_view token, float& value) {
  if (!stripPlus(token)) return NumberStatus::Malformed;
  const char* end = token.data() + token.size();
  const auto [ptr, error] = std::from_chars(token.data(), end, value);
  if (ptr != end) return NumberStatus::Malformed;
  if (error == std::errc::result_out_of_range) {
    double wide = 0.0;
    std::from_chars(token.data(), end, wide);
    if (wide > 1.0 || wide < -1.0) return NumberStatus::OutOfRange;
    value = token.front() == '-' ? -0.0f : 0.0f;
    return NumberStatus::Ok;
  }
  return error == std::errc() ? NumberStatus::Ok : NumberStatus::Malformed;
}

// The whole token as an integer of type T (optional leading '+' or '-' where T is signed).
template <typename T>
NumberStatus parseInteger(std::string_view token, T& value) {
  if (!stripPlus(token)) return NumberStatus::Malformed;
  const char* end = token.data() + token.size();
  const auto [ptr, error] = std::from_chars(token.data(), end, value);
  if (ptr != end) return NumberStatus::Malformed;
  if (error == std::errc::result_out_of_range) return NumberStatus::OutOfRange;
  return error == std::errc() ? NumberStatus::Ok : NumberStatus::Malformed;
}

}  // namespace sombra
