// Lengths a file does not state its unit for (BVH): the unit as a user names
// it ("mm", "cm", "m", "in", "ft" or millimetres per unit as a number) and back.
#pragma once

#include <string>
#include <string_view>

namespace md::io {

// The largest unit accepted: 100 m per file unit. Anything larger is a typing
// slip, and would turn a person's positions into numbers that overflow.
inline constexpr double kMaxLengthUnitMm = 1e5;

// Millimetres per unit of `text`: mm, cm, m, in (inch), ft (foot), or a
// positive number of millimetres up to kMaxLengthUnitMm, with or without
// "mm" (e.g. "56.44" for CMU's 1/0.45 inch). Blanks around it are ignored.
// Throws std::invalid_argument naming the text and what is accepted.
double parseLengthUnit(std::string_view text);

// The unit's name when it is one of those above ("cm"), else its millimetres
// as the shortest number that reads back the same ("56.44 mm").
std::string lengthUnitName(double unit_mm);

}  // namespace md::io
