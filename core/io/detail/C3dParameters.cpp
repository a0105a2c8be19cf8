#include "io/detail/C3dParameters.h"

#include <algorithm>
#include <cctype>
#include <map>

namespace md::io::detail {

const char* processorName(Processor p) {
  switch (p) {
    case Processor::Intel:
      return "Intel";
    case Processor::Dec:
      return "DEC";
    case Processor::Mips:
      return "MIPS";
  }
  return "?";
}

namespace {
std::string upper(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}
std::string at(int64_t off) { return " at byte " + std::to_string(off); }
}  // namespace

std::string trimPadding(const char* s, size_t n) {
  while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\0')) --n;
  std::string out(s, n);
  // Labels NUL-padded in the middle (seen in MotionMonitor files) end at the first NUL.
  auto nul = out.find('\0');
  if (nul != std::string::npos) out.resize(nul);
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

std::string printable(const std::string& s) {
  std::string out;
  for (unsigned char c : s) out += (c >= 32 && c < 127) ? static_cast<char>(c) : '?';
  return out;
}

C3dParameters C3dParameters::parse(std::span<const uint8_t> file, size_t start, size_t limit,
                                   Processor proc, std::vector<std::string>& warnings) {
  C3dParameters out;
  out.proc_ = proc;
  const size_t end = std::min(limit, file.size());
  const uint8_t* b = file.data();
  std::map<int, std::string> groupNames;
  size_t pos = start + 4;
  // Each iteration moves strictly forward, so the loop ends within the file.
  while (pos + 2 <= end) {
    const int nameLen = std::abs(static_cast<int8_t>(b[pos]));  // negative: locked
    const bool locked = static_cast<int8_t>(b[pos]) < 0;
    const int id = static_cast<int8_t>(b[pos + 1]);  // negative: group, positive: parameter
    if (nameLen == 0 || id == 0) break;              // the proper end of the section
    const size_t offPos = pos + 2 + static_cast<size_t>(nameLen);
    if (offPos + 2 > end) {
      warnings.push_back("parameter section runs past the end of the file" + at(pos));
      break;
    }
    std::string name = upper(std::string(reinterpret_cast<const char*>(b + pos + 2), nameLen));
    int next = loadI16(b + offPos, proc);
    const size_t body = offPos + 2;
    auto inside = [&](int link) { return link > 0 && offPos + static_cast<size_t>(link) <= end; };
    if (next != 0 && !inside(next)) {
      // Some converters left the link in the source's byte order (sample02 SGI files).
      const int swapped = static_cast<int16_t>(((next & 0xff) << 8) | ((next >> 8) & 0xff));
      if (inside(swapped)) {
        next = swapped;
      } else {
        warnings.push_back("parameter record '" + printable(name) + "' links outside the " +
                           "parameter section (" + std::to_string(next) +
                           "); parameter section ends there" + at(pos));
        next = 0;
      }
    }
    const bool last = next == 0;
    const size_t recordEnd = last ? end : offPos + static_cast<size_t>(next);
    if (id < 0) {
      groupNames[-id] = name;
      ++out.groups_;
    } else if (body + 2 <= end) {
      C3dParameter p;
      p.group = std::to_string(id);  // resolved to the name after the pass
      p.name = name;
      p.type = static_cast<int8_t>(b[body]);
      p.offset = static_cast<int64_t>(pos);
      p.locked = locked;
      const int ndim = b[body + 1];
      size_t q = body + 2;
      bool ok = (p.type == -1 || p.type == 1 || p.type == 2 || p.type == 4) && q + ndim <= end;
      if (!ok) {
        warnings.push_back("parameter '" + printable(name) + "' has an invalid type (" +
                           std::to_string(p.type) + "); skipped" + at(pos));
      } else {
        p.count = 1;
        for (int d = 0; d < ndim; ++d) {
          p.dims.push_back(b[q + d]);
          p.count *= b[q + d];
        }
        q += ndim;
        const size_t bytes = p.count * static_cast<size_t>(std::abs(p.type));
        if (q + bytes > end || (!last && q + bytes > recordEnd)) {
          warnings.push_back("parameter '" + printable(name) +
                             "' data runs past its record; skipped" + at(pos));
        } else {
          p.data = b + q;
          out.params_.push_back(std::move(p));
        }
      }
    }
    if (last || recordEnd <= pos) break;
    pos = recordEnd;
  }
  for (auto& p : out.params_) {
    auto it = groupNames.find(std::stoi(p.group));
    p.group = it == groupNames.end() ? std::string() : it->second;
  }
  return out;
}

const C3dParameter* C3dParameters::find(const std::string& group, const std::string& name) const {
  const std::string g = upper(group), n = upper(name);
  for (const auto& p : params_)
    if (p.name == n && p.group == g) return &p;
  return nullptr;
}

double C3dParameters::element(const C3dParameter& p, size_t i) const {
  const uint8_t* d = p.data;
  switch (p.type) {
    case 1:
      return d[i];
    case 2:
      return loadI16(d + 2 * i, proc_);
    case 4:
      return loadFloat(d + 4 * i, proc_);
    default:
      return 0.0;
  }
}

std::optional<double> C3dParameters::number(const std::string& group, const std::string& name,
                                            size_t i) const {
  const auto* p = find(group, name);
  if (!p || p->type == -1 || i >= p->count) return std::nullopt;
  return element(*p, i);
}

std::optional<uint32_t> C3dParameters::unsigned16(const std::string& group, const std::string& name,
                                                  size_t i) const {
  const auto* p = find(group, name);
  if (!p || p->type == -1 || i >= p->count) return std::nullopt;
  if (p->type == 2) return loadU16(p->data + 2 * i, proc_);
  const double v = element(*p, i);
  if (!(v >= 0.0 && v <= 4294967295.0)) return std::nullopt;
  return static_cast<uint32_t>(v);
}

std::vector<double> C3dParameters::numbers(const std::string& group,
                                           const std::string& name) const {
  std::vector<double> out;
  const auto* p = find(group, name);
  if (!p || p->type == -1) return out;
  out.reserve(p->count);
  for (size_t i = 0; i < p->count; ++i) out.push_back(element(*p, i));
  return out;
}

std::vector<std::string> C3dParameters::strings(const std::string& group,
                                                const std::string& name) const {
  std::vector<std::string> out;
  const auto* p = find(group, name);
  if (!p || p->type != -1) return out;
  const char* c = reinterpret_cast<const char*>(p->data);
  if (p->dims.empty()) {
    out.push_back(trimPadding(c, p->count));
    return out;
  }
  const size_t len = static_cast<size_t>(p->dims[0]);
  if (len == 0) return out;
  const size_t n = p->count / len;
  out.reserve(n);
  for (size_t i = 0; i < n; ++i) out.push_back(trimPadding(c + i * len, len));
  return out;
}

std::optional<std::string> C3dParameters::string(const std::string& group,
                                                 const std::string& name) const {
  const auto* p = find(group, name);
  if (!p || p->type != -1) return std::nullopt;
  return trimPadding(reinterpret_cast<const char*>(p->data), p->count);
}

}  // namespace md::io::detail
