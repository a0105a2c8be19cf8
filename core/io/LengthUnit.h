// Lengths a file does not state its unit for (BVH): the unit as a user names
// it ("cm", "mm", "m", "in" or millimetres per unit as a number) and back.
#pragma once

#include <string>
#include <string_view>

namespace md::io {

// Millimetres per unit of `text`: mm, cm, m, in (inch), ft (foot), or a
// positive number of millimetres (e.g. "56.44" for CMU's 1/0.45 inch).
// Throws std::invalid_argument naming the text and what is accepted.
double parseLengthUnit(std::string_view text);

// The unit's name when it is one of those above ("cm"), else its millimetres
// as the shortest number that reads back the same ("56.44 mm").
std::string lengthUnitName(double unit_mm);

}  // namespace md::io
