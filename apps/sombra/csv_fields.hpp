#pragma once
// The fields of bench's CSV files (RFC 4180: a field with a comma, a quote or a line break is
// quoted, its quotes doubled), written and read back by merge.
#include <string>
#include <vector>

namespace sombra::cli {

std::string csvField(const std::string& text);
// The fields of one line; throws InputError(where, ...) for an unterminated quote.
std::vector<std::string> splitCsvLine(const std::string& line, const std::string& where);

}  // namespace sombra::cli
