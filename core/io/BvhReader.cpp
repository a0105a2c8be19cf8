#include "io/BvhReader.h"

#include "io/LengthUnit.h"
#include "io/PlausibleSize.h"
#include "io/ReadError.h"
#include "io/detail/TextParse.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>

namespace md::io {

namespace {

using detail::excerpt;
using detail::isBlank;
using detail::isBlankLine;
using detail::LineReader;
using detail::parseDouble;
using detail::parseInt64;
using detail::trim;

struct Token {
  std::string_view text;  // empty at the end of the text
  int64_t line = 0;
};

// Whitespace-separated words with their line numbers; braces are words of
// their own even when glued to a name ("Hips{").
class Tokenizer {
 public:
  explicit Tokenizer(std::string_view s) : s_(s) {}

  Token next() {
    while (pos_ < s_.size() && isBlank(s_[pos_])) {
      if (s_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= s_.size()) return {{}, line_};
    const size_t b = pos_;
    if (s_[pos_] == '{' || s_[pos_] == '}') {
      ++pos_;
    } else {
      while (pos_ < s_.size() && !isBlank(s_[pos_]) && s_[pos_] != '{' && s_[pos_] != '}') ++pos_;
    }
    return {s_.substr(b, pos_ - b), line_};
  }

  Token peek() {
    Tokenizer copy = *this;
    return copy.next();
  }

  // The rest of the current line (after the last token) and the text after it.
  std::string_view restOfLine() const {
    const size_t e = s_.find('\n', pos_);
    return s_.substr(pos_, e == std::string_view::npos ? std::string_view::npos : e - pos_);
  }
  std::string_view afterLine() const {
    const size_t e = s_.find('\n', pos_);
    return e == std::string_view::npos ? std::string_view() : s_.substr(e + 1);
  }
  int64_t line() const { return line_; }

 private:
  std::string_view s_;
  size_t pos_ = 0;
  int64_t line_ = 1;
};

enum class Channel : uint8_t { Xpos, Ypos, Zpos, Xrot, Yrot, Zrot };

bool channelFromName(std::string_view name, Channel& c) {
  static constexpr std::array<std::string_view, 6> kNames = {"xposition", "yposition", "zposition",
                                                             "xrotation", "yrotation", "zrotation"};
  if (name.size() != 9) return false;
  for (size_t i = 0; i < kNames.size(); ++i) {
    bool same = true;
    for (size_t k = 0; k < 9 && same; ++k)
      same = (name[k] | 0x20) == kNames[i][k];  // ASCII case-insensitive
    if (same) {
      c = static_cast<Channel>(i);
      return true;
    }
  }
  return false;
}

struct Joint {
  std::string name;
  int parent = -1;
  bool end_site = false;
  bool has_offset = false;
  bool has_channels = false;
  int64_t line = 0;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  // Column of each position channel in a frame's values, -1 if absent.
  std::array<int, 3> pos_col{-1, -1, -1};
  // Rotation channels in file order: axis (0..2) and column.
  std::array<std::pair<int, int>, 3> rot{};
  int rot_count = 0;
};

// Rotation by `deg` degrees about axis 0/1/2 (right-handed, counter-clockwise).
Eigen::Matrix3d axisRotation(int axis, double deg) {
  const double a = deg * (std::numbers::pi / 180.0);
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  switch (axis) {
    case 0:
      r << 1, 0, 0, 0, c, -s, 0, s, c;
      break;
    case 1:
      r << c, 0, s, 0, 1, 0, -s, 0, c;
      break;
    default:
      r << c, -s, 0, s, c, 0, 0, 0, 1;
      break;
  }
  return r;
}

// BVH frame times are printed with few digits (".0083333"): a rate within
// 1e-4 of a whole number of hertz is that whole number.
double rateFromFrameTime(double frame_time) {
  const double rate = 1.0 / frame_time;
  const double whole = std::round(rate);
  return (whole >= 1 && std::abs(rate - whole) <= 1e-4 * rate) ? whole : rate;
}

class HierarchyParser {
 public:
  HierarchyParser(std::string_view text, const std::filesystem::path& source)
      : tk_(text), source_(source) {}

  std::vector<Joint> joints;
  int channels = 0;
  std::vector<std::string> warnings;

  // Parses up to and including MOTION; the tokenizer then sits on that line.
  void run() {
    Token t = tk_.next();
    if (t.text.empty()) throw ReadError(source_, "empty file: not a BVH file");
    if (t.text != "HIERARCHY")
      throw error(t.line, "not a BVH file: expected HIERARCHY, found " + excerpt(t.text));
    std::vector<int> open;  // explicit stack: deep nesting cannot overflow the call stack
    while (true) {
      t = tk_.next();
      if (t.text.empty()) {
        if (!open.empty())
          throw error(t.line, "file ends inside joint " + excerpt(joints[open.back()].name) +
                                  ": missing '}'");
        throw error(t.line, "file ends before MOTION");
      }
      if (open.empty()) {
        if (t.text == "ROOT") {
          open.push_back(addJoint(readName(t), -1, false, t.line));
        } else if (t.text == "MOTION") {
          if (joints.empty()) throw error(t.line, "MOTION before any ROOT");
          return;
        } else {
          throw error(t.line, "expected ROOT or MOTION, found " + excerpt(t.text));
        }
        continue;
      }
      Joint& cur = joints[open.back()];
      const int curIndex = open.back();
      if (t.text == "OFFSET") {
        if (cur.has_offset) throw error(t.line, "second OFFSET in " + excerpt(cur.name));
        for (int a = 0; a < 3; ++a) cur.offset[a] = number(t.line, "OFFSET");
        cur.has_offset = true;
      } else if (t.text == "CHANNELS") {
        readChannels(cur, t.line);
      } else if (t.text == "JOINT") {
        if (cur.end_site) throw error(t.line, "JOINT inside an End Site");
        open.push_back(addJoint(readName(t), curIndex, false, t.line));
      } else if (t.text == "End") {
        if (cur.end_site) throw error(t.line, "End Site inside an End Site");
        const Token site = tk_.next();
        if (site.text != "Site")
          throw error(site.line, "expected 'Site' after 'End', found " + excerpt(site.text));
        expectOpenBrace("End Site");
        open.push_back(addJoint(endSiteName(cur.name), curIndex, true, t.line));
      } else if (t.text == "}") {
        if (!joints[open.back()].has_offset)
          warnings.push_back("line " + std::to_string(joints[open.back()].line) + ": " +
                             excerpt(joints[open.back()].name) + " has no OFFSET; zero used");
        open.pop_back();
      } else if (t.text == "MOTION" || t.text == "ROOT") {
        throw error(t.line,
                    std::string(t.text) + " inside joint " + excerpt(cur.name) + ": missing '}'");
      } else {
        throw error(t.line, "unexpected " + excerpt(t.text) + " in joint " + excerpt(cur.name));
      }
    }
  }

  Tokenizer& tokenizer() { return tk_; }

  ReadError error(int64_t line, const std::string& what) const {
    return ReadError(source_, what, ReadError::Where::Line, line);
  }

 private:
  // A name is the rest of its keyword's line up to '{' (names may hold blanks).
  std::string readName(const Token& keyword) {
    std::string name;
    while (true) {
      const Token p = tk_.peek();
      if (p.text.empty() || p.line != keyword.line || p.text == "{") break;
      tk_.next();
      if (!name.empty()) name += ' ';
      name += p.text;
    }
    if (name.empty()) throw error(keyword.line, std::string(keyword.text) + " without a name");
    expectOpenBrace(std::string(keyword.text) + " " + name);
    return name;
  }

  void expectOpenBrace(const std::string& what) {
    const Token b = tk_.next();
    if (b.text != "{")
      throw error(b.line, "expected '{' after " + what + ", found " +
                              (b.text.empty() ? std::string("end of file") : excerpt(b.text)));
  }

  // "<parent>_end", then "_end2", "_end3", ...: the per-parent counter keeps
  // this linear even for thousands of End Sites under one joint.
  std::string endSiteName(const std::string& parent) {
    int& k = endSites_[parent];
    std::string name;
    do {
      ++k;
      name = parent + "_end" + (k == 1 ? std::string() : std::to_string(k));
    } while (used_.count(name));
    return name;
  }

  int addJoint(std::string name, int parent, bool end_site, int64_t line) {
    Joint j;
    used_.insert(name);
    j.name = std::move(name);
    j.parent = parent;
    j.end_site = end_site;
    j.line = line;
    joints.push_back(std::move(j));
    return static_cast<int>(joints.size()) - 1;
  }

  double number(int64_t line, const char* what) {
    const Token v = tk_.next();
    double d = 0;
    if (v.text.empty() || v.line != line || !parseDouble(v.text, d) || !std::isfinite(d))
      throw error(line, std::string(what) + " needs 3 numbers, found " +
                            (v.text.empty() || v.line != line ? std::string("end of line")
                                                              : excerpt(v.text)));
    return d;
  }

  void readChannels(Joint& cur, int64_t line) {
    if (cur.end_site) throw error(line, "an End Site has no CHANNELS");
    if (cur.has_channels) throw error(line, "second CHANNELS in " + excerpt(cur.name));
    cur.has_channels = true;
    const Token n = tk_.next();
    int64_t count = 0;
    if (!parseInt64(n.text, count) || count < 0 || count > 6)
      throw error(n.line, "CHANNELS count must be 0 to 6, found " + excerpt(n.text));
    bool seen[6] = {};
    for (int64_t k = 0; k < count; ++k) {
      const Token c = tk_.next();
      Channel ch;
      if (!channelFromName(c.text, ch))
        throw error(c.line,
                    "unknown channel " + excerpt(c.text) + " (expected Xposition .. Zrotation)");
      const int i = static_cast<int>(ch);
      if (seen[i]) throw error(c.line, "channel " + excerpt(c.text) + " listed twice");
      seen[i] = true;
      if (i < 3)
        cur.pos_col[i] = channels;
      else
        cur.rot[cur.rot_count++] = {i - 3, channels};
      ++channels;
    }
  }

  Tokenizer tk_;
  const std::filesystem::path& source_;
  std::set<std::string> used_;
  std::map<std::string, int> endSites_;
};

}  // namespace

bool looksLikeBvh(std::span<const uint8_t> head) {
  return detail::startsWithWord(head, "HIERARCHY");
}

Take parseBvh(std::string_view text, const std::filesystem::path& source, const BvhOptions& options,
              BvhSkeleton* skeleton) {
  if (!(options.unit_mm > 0) || !std::isfinite(options.unit_mm))
    throw std::invalid_argument("BvhOptions::unit_mm must be a positive number of millimetres");
  HierarchyParser h(text, source);
  h.run();
  auto& joints = h.joints;
  const int nch = h.channels;
  const int m = static_cast<int>(joints.size());

  Take take;
  take.source = source;
  take.format = "bvh";
  take.name = source.stem().string();
  take.warnings = std::move(h.warnings);
  take.original_unit = lengthUnitName(options.unit_mm);
  take.vertical = Axis::Z;  // rotated from the file's y-up below

  // MOTION, "Frames: N", "Frame Time: t", then one line of values per frame.
  Tokenizer& tk = h.tokenizer();
  const int64_t motionLine = tk.line();
  if (!isBlankLine(tk.restOfLine()))
    throw h.error(motionLine, "unexpected " + excerpt(trim(tk.restOfLine())) + " after MOTION");
  LineReader lines(tk.afterLine());
  auto lineNo = [&] { return motionLine + lines.lineNumber(); };
  std::string_view line;
  auto nextNonBlank = [&](const char* what) {
    while (lines.next(line))
      if (!isBlankLine(line)) return;
    throw h.error(lineNo() + 1, std::string("file ends before ") + what);
  };
  auto valueAfter = [&](std::string_view key, const char* what) {
    nextNonBlank(what);
    std::string_view l = trim(line);
    if (!l.starts_with(key))
      throw h.error(lineNo(), std::string("expected ") + what + ", found " + excerpt(l));
    l = trim(l.substr(key.size()));
    if (!l.empty() && l.front() == ':') l = trim(l.substr(1));
    return l;
  };
  int64_t declared = 0;
  if (const auto v = valueAfter("Frames", "'Frames:'"); !parseInt64(v, declared) || declared < 0)
    throw h.error(lineNo(), "Frames must be a whole number, found " + excerpt(v));
  double frameTime = 0;
  if (const auto v = valueAfter("Frame Time", "'Frame Time:'");
      !parseDouble(v, frameTime) || !(frameTime > 0) || !std::isfinite(frameTime))
    throw h.error(lineNo(), "Frame Time must be a positive number of seconds, found " + excerpt(v));
  take.rate_hz = rateFromFrameTime(frameTime);
  const int64_t dataStart = lineNo();  // line number just before the first data line
  const std::string_view data = lines.rest();

  if (nch == 0) throw h.error(motionLine, "the hierarchy declares no CHANNELS");
  // Size by the lines present, never by "Frames:" (which may lie).
  int64_t frames = 0;
  {
    LineReader scan(data);
    std::string_view l;
    while (scan.next(l)) frames += !isBlankLine(l);
  }
  if (frames == 0) throw h.error(dataStart + 1, "no motion data after Frame Time");
  if (frames != declared)
    take.warnings.push_back("Frames: says " + std::to_string(declared) + " but the file holds " +
                            std::to_string(frames) + " frame lines; using the lines present");
  if (static_cast<double>(frames) * m * 3.0 > 4.0 * static_cast<double>(text.size()) + (1 << 20))
    throw ReadError(source, std::to_string(frames) + " frames of " + std::to_string(m) +
                                " joints are far more than the file's " +
                                std::to_string(text.size()) + " bytes can hold");

  take.labels.reserve(m);
  take.names.reserve(m);
  for (const auto& j : joints) {
    take.labels.push_back(j.name);
    take.names.push_back(cleanMarkerName(j.name));
  }
  take.resize(frames, m);
  take.valid.setConstant(true);

  // Per-frame work touches only these preallocated buffers.
  std::vector<double> values(static_cast<size_t>(nch));
  std::vector<Eigen::Matrix3d> world(static_cast<size_t>(m));
  std::vector<Eigen::Vector3d> origin(static_cast<size_t>(m));
  bool replace = options.joint_translation == BvhOptions::JointTranslation::ReplaceOffset;

  LineReader rows(data);
  int64_t f = 0;
  while (rows.next(line)) {
    if (isBlankLine(line)) continue;
    const int64_t at = dataStart + rows.lineNumber();
    int found = 0;
    detail::forEachToken(line, [&](std::string_view tok) {
      if (found < nch) {
        double v;
        if (!parseDouble(tok, v) || !std::isfinite(v))
          throw h.error(at, "bad number " + excerpt(tok) + " (value " + std::to_string(found + 1) +
                                " of " + std::to_string(nch) + ")");
        values[found] = v;
      }
      ++found;
    });
    if (found != nch)
      throw h.error(at, "expected " + std::to_string(nch) + " channel values, found " +
                            std::to_string(found));

    if (f == 0 && options.joint_translation == BvhOptions::JointTranslation::Auto) {
      // Channels that repeat every OFFSET are the full local translation. A
      // root's child that does not repeat its OFFSET is not held against
      // that: under a still root (a game rig's "joint_Root") the first joint
      // carries the body's travel in its channels.
      bool any = false, all = true;
      for (const auto& j : joints) {
        if (j.parent < 0 || (j.pos_col[0] < 0 && j.pos_col[1] < 0 && j.pos_col[2] < 0)) continue;
        bool repeats = true;
        for (int a = 0; a < 3; ++a) {
          const double t = j.pos_col[a] >= 0 ? values[j.pos_col[a]] : j.offset[a];
          repeats = repeats && std::abs(t - j.offset[a]) <= 1e-3 * std::max(1.0, j.offset.norm());
        }
        const bool carrier = joints[static_cast<size_t>(j.parent)].parent < 0;
        if (carrier && !repeats) continue;
        all = all && repeats;
        any = any || j.offset.norm() > 1e-9;
      }
      replace = any && all;
      if (replace)
        take.warnings.push_back(
            "joint position channels repeat the OFFSETs: taken as the full local translation");
    }

    double* out = take.positions.row(f).data();
    for (int i = 0; i < m; ++i) {
      const Joint& j = joints[i];
      // Local translation, in the parent's frame: T(offset + channels) or T(channels).
      Eigen::Vector3d t;
      for (int a = 0; a < 3; ++a) {
        const int c = j.pos_col[a];
        t[a] = c < 0 ? j.offset[a] : (replace && j.parent >= 0 ? 0.0 : j.offset[a]) + values[c];
      }
      // R = R_c1 * R_c2 * R_c3 in channel order.
      Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
      for (int k = 0; k < j.rot_count; ++k)
        r = r * axisRotation(j.rot[k].first, values[j.rot[k].second]);
      if (j.parent < 0) {
        world[i] = r;
        origin[i] = t;
      } else {
        world[i] = world[j.parent] * r;
        origin[i] = origin[j.parent] + world[j.parent] * t;
      }
      // y-up to z-up by +90 degrees about x: (x, y, z) -> (x, -z, y), a proper rotation.
      const Eigen::Vector3d p = origin[i] * options.unit_mm;
      out[3 * i] = p.x();
      out[3 * i + 1] = -p.z();
      out[3 * i + 2] = p.y();
    }
    ++f;
  }

  // The hierarchy travels with the take: the body model draws its bones and
  // finds the legs from it whatever the joints are called (body/SkeletonModel.h).
  take.joint_parent.reserve(static_cast<size_t>(m));
  take.joint_rest.reserve(static_cast<size_t>(m));
  for (const auto& j : joints) {
    take.joint_parent.push_back(j.parent);
    Eigen::Vector3d o = j.offset * options.unit_mm;
    o = Eigen::Vector3d(o.x(), -o.z(), o.y());
    take.joint_rest.push_back(j.parent < 0 ? o
                                           : take.joint_rest[static_cast<size_t>(j.parent)] + o);
  }

  // BVH stores no unit: a skeleton of no person's size was likely read in
  // the wrong one.
  if (auto w = implausibleSizeWarning(take)) take.warnings.push_back(std::move(*w));

  if (skeleton) {
    skeleton->parent.clear();
    skeleton->end_site.clear();
    skeleton->has_translation.clear();
    skeleton->offset_mm.clear();
    for (const auto& j : joints) {
      skeleton->parent.push_back(j.parent);
      skeleton->end_site.push_back(j.end_site);
      skeleton->has_translation.push_back(j.pos_col[0] >= 0 || j.pos_col[1] >= 0 ||
                                          j.pos_col[2] >= 0);
      const Eigen::Vector3d o = j.offset * options.unit_mm;
      skeleton->offset_mm.emplace_back(o.x(), -o.z(), o.y());
    }
    skeleton->translation_replaces_offset = replace;
  }
  return take;
}

Take readBvh(const std::filesystem::path& path, const BvhOptions& options) {
  const std::string text = detail::readTextFile(path);
  return parseBvh(text, path, options);
}

}  // namespace md::io
