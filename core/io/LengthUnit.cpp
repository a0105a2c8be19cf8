#include "io/LengthUnit.h"

#include "io/detail/TextParse.h"

#include <cctype>
#include <cmath>
#include <stdexcept>

namespace md::io {

namespace {

struct Named {
  const char* name;
  double mm;
};
// The names a user types; lengthUnitName gives the first of each.
constexpr Named kUnits[] = {{"mm", 1.0}, {"cm", 10.0}, {"m", 1000.0}, {"in", 25.4}, {"ft", 304.8}};

}  // namespace

double parseLengthUnit(std::string_view text) {
  std::string t(detail::trim(text));
  for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const Named& u : kUnits)
    if (t == u.name) return u.mm;
  // A number of millimetres, with or without its "mm".
  std::string_view number = t;
  if (number.size() > 2 && number.substr(number.size() - 2) == "mm") {
    number.remove_suffix(2);
    number = detail::trim(number);
  }
  double mm = 0;
  if (detail::parseDouble(number, mm) && std::isfinite(mm) && mm > 0 && mm <= kMaxLengthUnitMm)
    return mm;
  throw std::invalid_argument("unknown length unit '" + std::string(text) +
                              "': give mm, cm, m, in, ft or the millimetres per unit (e.g. 56.44)");
}

std::string lengthUnitName(double unit_mm) {
  for (const Named& u : kUnits)
    if (unit_mm == u.mm) return u.name;
  std::string s;
  detail::appendShortest(s, unit_mm);
  return s + " mm";
}

}  // namespace md::io
