// The C3D parameter section: groups of typed, possibly multi-dimensional
// parameters. Parsed once into a flat list whose values point into the file
// buffer (no copies); lookups are by case-insensitive GROUP:NAME.
#pragma once

#include "io/detail/C3dBinary.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace md::io::detail {

struct C3dParameter {
  std::string group;      // upper-cased group name ("" if the group was never declared)
  std::string name;       // upper-cased parameter name
  int type = 0;           // -1 char, 1 byte, 2 int16, 4 float
  std::vector<int> dims;  // dimensions as stored (first varies fastest)
  const uint8_t* data = nullptr;
  size_t count = 0;    // number of elements (product of dims; 1 for a scalar)
  int64_t offset = 0;  // byte offset of the record in the file, for messages
  bool locked = false;
};

class C3dParameters {
 public:
  // Parses the section starting at byte `start` (its 4-byte header) and ending
  // before byte `limit` (the end of its blocks, the data or the file). Oddities
  // (bad types, records running off the end, broken links) stop or skip with a
  // message in `warnings`; nothing is read outside [start, limit).
  static C3dParameters parse(std::span<const uint8_t> file, size_t start, size_t limit,
                             Processor proc, std::vector<std::string>& warnings);

  const C3dParameter* find(const std::string& group, const std::string& name) const;
  bool empty() const { return params_.empty(); }
  size_t size() const { return params_.size(); }
  int groupCount() const { return groups_; }
  const std::vector<C3dParameter>& all() const { return params_; }

  // Element `i` as a number whatever the stored type (char parameters: nullopt).
  std::optional<double> number(const std::string& group, const std::string& name,
                               size_t i = 0) const;
  // int16 parameters read as unsigned 16-bit (DATA_START 188, FRAMES 0xFFFF).
  std::optional<uint32_t> unsigned16(const std::string& group, const std::string& name,
                                     size_t i = 0) const;
  // All elements as numbers.
  std::vector<double> numbers(const std::string& group, const std::string& name) const;
  // A char array as strings: dims[0] is the string length, the rest the count.
  // Trailing blanks and NULs (the padding) are removed.
  std::vector<std::string> strings(const std::string& group, const std::string& name) const;
  std::optional<std::string> string(const std::string& group, const std::string& name) const;

 private:
  double element(const C3dParameter& p, size_t i) const;
  std::vector<C3dParameter> params_;
  Processor proc_ = Processor::Intel;
  int groups_ = 0;
};

std::string trimPadding(const char* s, size_t n);
// A name fit for a message: non-printable bytes shown as '?'.
std::string printable(const std::string& s);

}  // namespace md::io::detail
