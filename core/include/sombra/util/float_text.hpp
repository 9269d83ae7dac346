#pragma once
// Decimal text a user types (lights, cameras, keyframes, method options) as a float, refused with
// one wording wherever it is read: not a number, not finite, or out of float's range.
#include <string>

namespace sombra {

// Reads all of `text` (strtof's syntax) into `value` and returns ""; or returns why it is no
// finite float of normal magnitude, for a message after the text: "is not a number", "is not a
// finite number", "overflows float (its magnitude is above 3.40282e+38)" or "underflows float
// (its magnitude is below the smallest normal float, 1.17549e-38)". Zero is a number.
std::string parseFloat(const std::string& text, float& value);

}  // namespace sombra
