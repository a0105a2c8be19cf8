#include "io/C3dReader.h"

#include "io/ReadError.h"
#include "io/TakeSummary.h"
#include "io/VerticalAxis.h"
#include "io/detail/C3dBinary.h"
#include "io/detail/C3dParameters.h"
#include "io/detail/FileBytes.h"
#include "io/detail/HugePages.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace md::io {

using detail::C3dParameters;
using detail::Processor;

bool looksLikeC3d(std::span<const uint8_t> head) { return head.size() >= 2 && head[1] == 0x50; }

namespace {

constexpr size_t kBlock = 512;
// The data section is decoded in chunks of whole frames of about this many
// bytes: the full reader's are read into one reused buffer; the summary's
// decode into one small enough to stay in the cache.
constexpr size_t kChunk = size_t{1} << 20, kSummaryChunk = size_t{64} << 10;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// The 512-byte header, words decoded in the file's byte order.
struct Header {
  unsigned points = 0, analogPerFrame = 0, first = 0, last = 0, dataStart = 0;
  float scale = 0, rate = 0;
};

Header readHeader(const uint8_t* b, Processor p) {
  Header h;
  h.points = detail::loadU16(b + 2, p);
  h.analogPerFrame = detail::loadU16(b + 4, p);
  h.first = detail::loadU16(b + 6, p);
  h.last = detail::loadU16(b + 8, p);
  h.scale = detail::loadFloat(b + 12, p);
  h.dataStart = detail::loadU16(b + 16, p);
  h.rate = detail::loadFloat(b + 20, p);
  return h;
}

bool plausibleRate(double r) { return std::isfinite(r) && r > 0.0 && r <= 1e6; }

// Without a usable processor byte: the encoding whose header frame rate and
// frame range make sense.
Processor guessProcessor(const uint8_t* b) {
  for (Processor p : {Processor::Intel, Processor::Dec, Processor::Mips}) {
    const Header h = readHeader(b, p);
    if (plausibleRate(h.rate) && h.last >= h.first) return p;
  }
  return Processor::Intel;
}

// POINT:UNITS -> factor to millimetres and the canonical unit name.
double unitFactor(const std::string& raw, std::string& unit, std::vector<std::string>& warnings,
                  bool present) {
  std::string u = lower(raw);
  u.erase(std::remove_if(u.begin(), u.end(), [](unsigned char c) { return std::isspace(c); }),
          u.end());
  if (u.empty()) {
    unit = "mm";
    warnings.push_back(std::string(present ? "POINT:UNITS is blank" : "no POINT:UNITS") +
                       "; assuming millimetres");
    return 1.0;
  }
  if (u == "mm" || u.rfind("mil", 0) == 0) return unit = "mm", 1.0;
  if (u == "cm" || u.rfind("cent", 0) == 0) return unit = "cm", 10.0;
  // "m", "meters", "metres" and truncations such as "mete" (Peak Performance).
  if (u == "m" || u.rfind("met", 0) == 0) return unit = "m", 1000.0;
  if (u == "in" || u.rfind("inch", 0) == 0) return unit = "in", 25.4;
  unit = raw;
  warnings.push_back("unknown POINT:UNITS '" + raw + "'; assuming millimetres");
  return 1.0;
}

// Tight decode loop, one instantiation per encoding: no per-sample branching
// on the format and no allocation. A gap (negative residual word, residual
// float outside the 16-bit range, a NaN or infinite float coordinate, or the
// exact triple (0,0,0)) becomes NaN with valid = false. Without Positions
// only the validity is written (what a summary needs: same tests, no stores).
template <Processor P, bool Float, bool Positions>
void decodeFrames(const uint8_t* base, int64_t frames, int points, size_t frameBytes, double factor,
                  double* pos, bool* valid) {
  for (int64_t f = 0; f < frames; ++f) {
    const uint8_t* p = base + static_cast<size_t>(f) * frameBytes;
    [[maybe_unused]] double* out = Positions ? pos + f * 3 * points : nullptr;
    bool* ok = valid + f * points;
    for (int m = 0; m < points; ++m) {
      float x, y, z;
      bool gap;
      // Non-short-circuit tests (& and |): one straight line per sample, no
      // data-dependent branches.
      if constexpr (Float) {
        x = detail::loadFloat(p, P);
        y = detail::loadFloat(p + 4, P);
        z = detail::loadFloat(p + 8, P);
        const float r = detail::loadFloat(p + 12, P);
        // The residual as a word (detail::residualWordFromFloat) is >= 0 with
        // r >= 0 exactly when 0 <= r <= 32767; NaN fails both. A NaN or
        // infinite coordinate is no measurement: a gap, so that valid samples
        // are always finite (found by tests/fuzz/fuzz_c3d).
        const unsigned ok =
            static_cast<unsigned>(r >= 0.0f) & static_cast<unsigned>(r <= 32767.0f) &
            static_cast<unsigned>(std::isfinite(x)) & static_cast<unsigned>(std::isfinite(y)) &
            static_cast<unsigned>(std::isfinite(z));
        gap = ok == 0;
        p += 16;
      } else {
        x = detail::loadI16(p, P);
        y = detail::loadI16(p + 2, P);
        z = detail::loadI16(p + 4, P);
        gap = detail::loadI16(p + 6, P) < 0;
        p += 8;
      }
      gap = gap | ((x == 0.0f) & (y == 0.0f) & (z == 0.0f));
      ok[m] = !gap;
      if constexpr (Positions) {
        out[3 * m] = gap ? kNaN : x * factor;
        out[3 * m + 1] = gap ? kNaN : y * factor;
        out[3 * m + 2] = gap ? kNaN : z * factor;
      }
    }
  }
}

template <Processor P>
void decodeAs(bool isFloat, const uint8_t* base, int64_t frames, int points, size_t frameBytes,
              double factor, double* pos, bool* valid) {
  const auto run = [&](auto decode) {
    decode(base, frames, points, frameBytes, factor, pos, valid);
  };
  if (isFloat)
    pos ? run(decodeFrames<P, true, true>) : run(decodeFrames<P, true, false>);
  else
    pos ? run(decodeFrames<P, false, true>) : run(decodeFrames<P, false, false>);
}

// `pos` null: validity only.
void decodeAny(Processor p, bool isFloat, const uint8_t* base, int64_t frames, int points,
               size_t frameBytes, double factor, double* pos, bool* valid) {
  switch (p) {
    case Processor::Intel:
      return decodeAs<Processor::Intel>(isFloat, base, frames, points, frameBytes, factor, pos,
                                        valid);
    case Processor::Dec:
      return decodeAs<Processor::Dec>(isFloat, base, frames, points, frameBytes, factor, pos,
                                      valid);
    case Processor::Mips:
      return decodeAs<Processor::Mips>(isFloat, base, frames, points, frameBytes, factor, pos,
                                       valid);
  }
}

// The parameter section never runs into the data (sample18 has a record that
// does). Its block count (byte 3 of its header) is not used as a bound: the
// PhoeniX, Peak and Mega files understate it.
size_t parameterLimit(const Header& h, unsigned paramBlock, size_t size) {
  if (h.dataStart > paramBlock) return std::min(size, (h.dataStart - 1) * kBlock);
  return size;
}

// The processor byte of the parameter header (84 Intel, 85 DEC, 86 MIPS), or -1.
int processorCode(std::span<const uint8_t> headerAndParams, size_t size) {
  const unsigned paramBlock = headerAndParams[0];
  const size_t paramStart = paramBlock >= 1 ? (paramBlock - 1) * kBlock : 0;
  const bool have = paramBlock >= 2 && paramStart + 4 <= size;
  return have && paramStart + 3 < headerAndParams.size() ? headerAndParams[paramStart + 3] : -1;
}

// The file as the decoder sees it: `head` holds its first bytes (header and
// parameters at least), view() any other range. Reading a file, the data
// section then streams through one reused buffer instead of being held whole
// beside the positions decoded from it (peak memory: docs/performance.md).
struct ByteSource {
  std::span<const uint8_t> head;
  size_t size = 0;  // of the whole file
  // Bytes [offset, offset + len), valid until the next call; offset + len <= size.
  std::function<const uint8_t*(size_t offset, size_t len)> view;
};

// Share of point samples in the first frames at `offset` that are valid and
// within 100 m of the origin: tells a real data start from a wrong one.
double plausibility(const ByteSource& file, size_t offset, Processor p, bool isFloat, int points,
                    size_t frameBytes, double factor) {
  if (points == 0 || frameBytes == 0 || offset >= file.size) return 0.0;
  const int64_t frames =
      std::min<int64_t>(10, static_cast<int64_t>((file.size - offset) / frameBytes));
  if (frames <= 0) return 0.0;
  std::vector<double> pos(static_cast<size_t>(frames) * 3 * points);
  std::vector<char> valid(static_cast<size_t>(frames) * points);
  static_assert(sizeof(bool) == sizeof(char));
  decodeAny(p, isFloat, file.view(offset, static_cast<size_t>(frames) * frameBytes), frames, points,
            frameBytes, factor, pos.data(), reinterpret_cast<bool*>(valid.data()));
  int64_t good = 0;
  for (size_t i = 0; i < valid.size(); ++i) {
    if (!valid[i]) continue;
    const double* q = &pos[3 * i];
    if (std::abs(q[0]) < 1e5 && std::abs(q[1]) < 1e5 && std::abs(q[2]) < 1e5) ++good;
  }
  return static_cast<double>(good) / static_cast<double>(valid.size());
}

std::vector<std::string> allLabels(const C3dParameters& P) {
  std::vector<std::string> out = P.strings("POINT", "LABELS");
  // LABELS2, LABELS3, ... continue the list beyond 255 points.
  for (int k = 2; k < 1000; ++k) {
    const auto more = P.strings("POINT", "LABELS" + std::to_string(k));
    if (!P.find("POINT", "LABELS" + std::to_string(k))) break;
    out.insert(out.end(), more.begin(), more.end());
  }
  return out;
}

int64_t frameOfTime(double t, double rate) {
  // Time 0 is frame 1 (the C3D/Vicon convention: t = (frame - 1) / rate).
  const double f = std::round(t * rate) + 1.0;
  if (!(std::abs(f) < 9e15)) return 0;
  return static_cast<int64_t>(f);
}

void readEvents(const C3dParameters& P, const uint8_t* b, Processor proc, Take& t) {
  // EVENT group (Vicon style): TIMES is 2 x N (minutes, seconds).
  const auto times = P.numbers("EVENT", "TIMES");
  const auto labels = P.strings("EVENT", "LABELS");
  const auto contexts = P.strings("EVENT", "CONTEXTS");
  size_t n = times.size() / 2;
  if (auto used = P.unsigned16("EVENT", "USED")) n = std::min<size_t>(n, *used);
  for (size_t i = 0; i < n; ++i) {
    Event e;
    e.label = i < labels.size() ? labels[i] : std::string();
    e.context = i < contexts.size() ? contexts[i] : std::string();
    e.time_s = 60.0 * times[2 * i] + times[2 * i + 1];
    if (!std::isfinite(e.time_s)) continue;
    e.frame = frameOfTime(e.time_s, t.rate_hz);
    t.events.push_back(std::move(e));
  }
  // Header events: word 151 count (<= 18), times from byte 304, 4-char labels from byte 396.
  const unsigned count = detail::loadU16(b + 300, proc);
  if (count >= 1 && count <= 18) {
    for (unsigned i = 0; i < count; ++i) {
      Event e;
      e.time_s = detail::loadFloat(b + 304 + 4 * i, proc);
      if (!std::isfinite(e.time_s)) continue;
      e.label = detail::trimPadding(reinterpret_cast<const char*>(b + 396 + 4 * i), 4);
      e.frame = frameOfTime(e.time_s, t.rate_hz);
      const bool dup = std::any_of(t.events.begin(), t.events.end(), [&](const Event& o) {
        return std::abs(o.time_s - e.time_s) < 1e-4 && o.label == e.label;
      });
      if (!dup) t.events.push_back(std::move(e));
    }
  }
  std::stable_sort(t.events.begin(), t.events.end(),
                   [](const Event& a, const Event& b2) { return a.time_s < b2.time_s; });
}

// What the decoder learns before the data section: the take's description
// (everything but positions and validity) and how its frames are stored.
struct Layout {
  Take take;  // no positions yet
  C3dParameters P;
  Processor proc = Processor::Intel;
  bool isFloat = false;
  int points = 0;
  size_t frameBytes = 0, dataOffset = 0;
  int64_t frames = 0;
  double factor = 1.0;

  // n frames from `bytes` into frame-major rows (3 * points doubles, points
  // flags each); with `pos` null, the flags only.
  void decode(const uint8_t* bytes, int64_t n, double* pos, bool* valid) const {
    decodeAny(proc, isFloat, bytes, n, points, frameBytes, factor, pos, valid);
  }
  // Marker m alone (the same decoder over one point per frame): n x 3 positions, n flags.
  void decodeMarker(const uint8_t* bytes, int64_t n, int m, double* pos, bool* valid) const {
    const size_t pointBytes = isFloat ? 16 : 8;
    decodeAny(proc, isFloat, bytes + static_cast<size_t>(m) * pointBytes, n, 1, frameBytes, factor,
              pos, valid);
  }
};

// The header and the parameters: every refusal of a bad file is made here,
// so the full reader and the summary refuse the same files with the same words.
Layout readLayout(const ByteSource& file, const std::filesystem::path& path) {
  Layout L;
  Take& t = L.take;
  t.source = path;
  t.format = "c3d";
  t.name = path.stem().string();
  auto& W = t.warnings;
  const size_t size = file.size;
  const uint8_t* b = file.head.data();
  auto fail = [&](const std::string& what, size_t at) -> void {
    throw ReadError(path, what, ReadError::Where::Byte, static_cast<int64_t>(at));
  };

  if (size == 0) throw ReadError(path, "empty file (0 bytes)");
  if (size < kBlock)
    fail("file is " + std::to_string(size) + " bytes, too short for the 512-byte C3D header", size);
  if (b[1] != 0x50) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "0x%02x", b[1]);
    fail(std::string("not a C3D file (key byte is ") + buf + ", C3D has 0x50)", 1);
  }

  // Processor type: byte 4 of the parameter section header (84 Intel, 85 DEC, 86 MIPS).
  const unsigned paramBlock = b[0];
  const size_t paramStart = paramBlock >= 1 ? (paramBlock - 1) * kBlock : 0;
  const bool haveParamHeader = paramBlock >= 2 && paramStart + 4 <= size;
  Processor proc = Processor::Intel;
  const int code = processorCode(file.head, size);
  if (code >= 84 && code <= 86) {
    proc = static_cast<Processor>(code);
  } else {
    proc = guessProcessor(b);
    W.push_back(std::string(haveParamHeader ? "unknown processor type " + std::to_string(code)
                                            : "no parameter section header") +
                "; guessed " + detail::processorName(proc) + " from the header");
  }
  const Header h = readHeader(b, proc);

  C3dParameters P;
  if (haveParamHeader) {
    const size_t limit = parameterLimit(h, paramBlock, size);
    if (limit > file.head.size()) fail("internal: parameter section not read", limit);
    P = C3dParameters::parse(file.head, paramStart, limit, proc, W);
  }
  if (P.empty())
    W.push_back("no parameters in the file: using the header only (labels blank, names generated)");

  // Points, storage and scale. The sign of POINT:SCALE selects float storage.
  std::vector<int> pointCands;
  if (auto u = P.unsigned16("POINT", "USED")) pointCands.push_back(static_cast<int>(*u));
  if (pointCands.empty() || pointCands.front() != static_cast<int>(h.points))
    pointCands.push_back(static_cast<int>(h.points));
  double scale = h.scale;
  if (auto s = P.number("POINT", "SCALE"); s && std::isfinite(*s) && *s != 0.0) scale = *s;
  if (!std::isfinite(scale) || scale == 0.0) {
    W.push_back("no usable POINT:SCALE; assuming float storage");
    scale = -1.0;
  }
  const bool isFloat = scale < 0.0;
  const size_t word = isFloat ? 4 : 2;

  double rate = h.rate;
  if (auto r = P.number("POINT", "RATE"); r && plausibleRate(*r)) {
    if (plausibleRate(h.rate) && std::abs(*r - h.rate) > 1e-3 * *r)
      W.push_back("POINT:RATE (" + fmt(*r) + ") differs from the header rate (" + fmt(h.rate) +
                  "); using POINT:RATE");
    rate = *r;
  } else if (!P.empty()) {
    W.push_back("no usable POINT:RATE; using the header rate " + fmt(h.rate));
  }
  if (!plausibleRate(rate)) fail("no usable frame rate (header says " + fmt(h.rate) + ")", 20);
  t.rate_hz = rate;

  std::string units = "mm";
  const auto unitParam = P.string("POINT", "UNITS");
  const double unit = unitFactor(unitParam.value_or(""), units, W, unitParam.has_value());
  t.original_unit = units;
  const double factor = (isFloat ? 1.0 : std::abs(scale)) * unit;

  // Analog samples interleaved after each frame's points: skipped by size.
  std::vector<size_t> analogCands;
  if (auto au = P.unsigned16("ANALOG", "USED")) {
    const auto ar = P.number("ANALOG", "RATE");
    if (*au == 0) {
      analogCands.push_back(0);
    } else if (ar && plausibleRate(*ar)) {
      const double ratio = *ar / rate;
      if (std::abs(ratio - std::round(ratio)) < 1e-3 && ratio >= 1.0)
        analogCands.push_back(*au * static_cast<size_t>(std::round(ratio)));
      else
        W.push_back("ANALOG:RATE / POINT:RATE is not a whole number (" + fmt(ratio) + ")");
    }
  }
  if (std::find(analogCands.begin(), analogCands.end(), h.analogPerFrame) == analogCands.end())
    analogCands.push_back(h.analogPerFrame);

  // Frame count: header (16-bit), TRIAL (32-bit as two words), POINT:FRAMES.
  int64_t first = h.first;
  int64_t promised = h.last >= h.first ? static_cast<int64_t>(h.last) - h.first + 1 : 0;
  bool untilEnd = false;
  if (h.last < h.first) {
    W.push_back("header last frame (" + std::to_string(h.last) + ") is before the first (" +
                std::to_string(h.first) + ")");
    untilEnd = true;
  }
  int64_t trialStart = -1, trialCount = -1;
  {
    auto s0 = P.unsigned16("TRIAL", "ACTUAL_START_FIELD", 0),
         s1 = P.unsigned16("TRIAL", "ACTUAL_START_FIELD", 1),
         e0 = P.unsigned16("TRIAL", "ACTUAL_END_FIELD", 0),
         e1 = P.unsigned16("TRIAL", "ACTUAL_END_FIELD", 1);
    if (s0 && s1 && e0 && e1) {
      const int64_t s = *s0 | (static_cast<int64_t>(*s1) << 16);
      const int64_t e = *e0 | (static_cast<int64_t>(*e1) << 16);
      if (e >= s) trialStart = s, trialCount = e - s + 1;
    }
  }
  int64_t paramFrames = -1;
  bool paramFramesFloat = false;
  if (const auto* pf = P.find("POINT", "FRAMES"); pf && pf->count >= 1) {
    if (pf->type == 4) {
      const double v = *P.number("POINT", "FRAMES");
      if (std::isfinite(v) && v >= 0 && v < 4e9) paramFrames = static_cast<int64_t>(v);
      paramFramesFloat = true;
    } else if (auto v = P.unsigned16("POINT", "FRAMES")) {
      paramFrames = *v;
    }
  }
  if (trialCount > 0 && (trialCount > 65535 || h.last == 65535)) {
    first = trialStart;
    promised = trialCount;
    untilEnd = false;
  } else if (paramFramesFloat && paramFrames > 65535) {
    promised = paramFrames;
    untilEnd = false;
  } else if (h.last == 65535 && paramFrames == 65535) {
    untilEnd = true;  // POINT:FRAMES = -1 (0xFFFF): the file length holds the count
  } else if (paramFrames >= 0 && paramFrames != promised && !untilEnd) {
    W.push_back("POINT:FRAMES (" + std::to_string(paramFrames) + ") differs from the header (" +
                std::to_string(promised) + " frames); using the header");
  }
  if (trialCount > 0 && trialCount <= 65535 && h.last != 65535 && trialCount != promised)
    W.push_back("TRIAL:ACTUAL_START/END_FIELD give " + std::to_string(trialCount) +
                " frames, the header " + std::to_string(promised) + "; using the header");

  auto framesAt = [&](size_t offset, size_t frameBytes) -> int64_t {
    if (frameBytes == 0 || offset > size) return 0;
    return static_cast<int64_t>((size - offset) / frameBytes);
  };

  // Points and analog samples per frame: when the parameters and the header
  // disagree, the pair whose frame size fits the promised frames into the file
  // most snugly wins (kyowadengyo: POINT:USED 12, header and data 11).
  int points = pointCands.front();
  size_t analog = analogCands.front();
  if (!untilEnd && (pointCands.size() > 1 || analogCands.size() > 1)) {
    const size_t off = h.dataStart >= 1 ? (h.dataStart - 1) * kBlock : 0;
    auto bytesOf = [&](int p, size_t a) { return (static_cast<size_t>(p) * 4 + a) * word; };
    auto fits = [&](int p, size_t a) { return framesAt(off, bytesOf(p, a)) >= promised; };
    auto slack = [&](int p, size_t a) {
      return static_cast<double>(size) - static_cast<double>(off) -
             static_cast<double>(promised) * static_cast<double>(bytesOf(p, a));
    };
    if (!fits(points, analog)) {
      for (int p : pointCands)
        for (size_t a : analogCands)
          if (fits(p, a) && (!fits(points, analog) || slack(p, a) < slack(points, analog)))
            points = p, analog = a;
    }
  }
  if (pointCands.size() > 1)
    W.push_back("POINT:USED (" + std::to_string(pointCands.front()) +
                ") differs from header word 2 (" + std::to_string(h.points) + "); using " +
                std::to_string(points) + (points == pointCands.front() ? "" : " (fits the file)"));
  if (analog != analogCands.front())
    W.push_back("analog samples per frame: parameters say " + std::to_string(analogCands.front()) +
                ", the header " + std::to_string(h.analogPerFrame) + "; using " +
                std::to_string(analog) + " (fits the file length)");
  const size_t pointBytes = static_cast<size_t>(points) * 4 * word;
  const size_t frameBytes = pointBytes + analog * word;

  // Data start: header word 9 or POINT:DATA_START. Both are checked to lie
  // inside the file (after the parameters); if they disagree, the one whose
  // first frames decode to plausible coordinates wins (ties: the header).
  auto usableStart = [&](uint32_t block) {
    if (block < 2) return false;
    if (haveParamHeader && block <= paramBlock) return false;
    return (static_cast<size_t>(block) - 1) * kBlock <= size;  // == size: no data (0 frames)
  };
  uint32_t dataBlock = h.dataStart;
  if (auto ds = P.unsigned16("POINT", "DATA_START"); ds && *ds != h.dataStart) {
    const bool hOk = usableStart(h.dataStart), pOk = usableStart(*ds);
    if (hOk && pOk) {
      const double ph =
          plausibility(file, (h.dataStart - 1) * kBlock, proc, isFloat, points, frameBytes, factor);
      const double pp =
          plausibility(file, (*ds - 1) * kBlock, proc, isFloat, points, frameBytes, factor);
      if (pp > ph) dataBlock = *ds;
    } else if (pOk) {
      dataBlock = *ds;
    }
    W.push_back("POINT:DATA_START (" + std::to_string(*ds) + ") disagrees with header word 9 (" +
                std::to_string(h.dataStart) + "); using block " + std::to_string(dataBlock));
  }
  if (!usableStart(dataBlock))
    fail("data start block " + std::to_string(dataBlock) + " is outside the file or inside the " +
             "header/parameters (file has " + std::to_string(size) + " bytes)",
         16);
  const size_t dataOffset = (static_cast<size_t>(dataBlock) - 1) * kBlock;

  // Bounded by the file: the frames actually present cap everything we allocate.
  const int64_t inFile = framesAt(dataOffset, frameBytes);
  int64_t frames = promised;
  if (untilEnd) {
    frames = inFile;
    W.push_back("frame count taken from the file length (" + std::to_string(frames) + " frames)");
  } else if (frameBytes > 0 && promised > inFile) {
    fail("truncated: header promises " + std::to_string(promised) + " frames, file holds " +
             std::to_string(inFile),
         size);
  }
  if (frameBytes == 0) frames = std::min<int64_t>(frames, 65535 * 65536LL);
  t.first_frame = first;

  // Labels: only the first POINT:USED of POINT:LABELS (+ LABELS2, ...).
  const auto stored = allLabels(P);
  if (!P.empty() && stored.size() < static_cast<size_t>(points))
    W.push_back("only " + std::to_string(stored.size()) + " labels for " + std::to_string(points) +
                " points; the rest are blank");
  t.labels.resize(points);
  t.names.resize(points);
  int blanks = 0;
  for (int m = 0; m < points; ++m) {
    if (static_cast<size_t>(m) < stored.size()) t.labels[m] = stored[m];
    t.names[m] = cleanMarkerName(t.labels[m]);
    if (t.names[m].empty()) {
      t.names[m] = "#" + std::to_string(m + 1);  // a blank label still needs a handle
      ++blanks;
    }
  }
  if (blanks > 0 && !P.empty())
    W.push_back(std::to_string(blanks) + " blank labels; named #N by position");

  L.P = std::move(P);
  L.proc = proc;
  L.isFloat = isFloat;
  L.points = points;
  L.frameBytes = frameBytes;
  L.dataOffset = dataOffset;
  L.frames = frames;
  L.factor = factor;
  return L;
}

// Calls visit(f0, n, bytes) for frames [f0, f0 + n) of the data section, in
// order, in chunks of whole frames of about `chunkBytes`, each through file.view().
template <class Visit>
void forEachChunk(const ByteSource& file, const Layout& L, size_t chunkBytes, Visit&& visit) {
  const int64_t chunk = L.frameBytes > 0
                            ? std::max<int64_t>(1, static_cast<int64_t>(chunkBytes / L.frameBytes))
                            : L.frames;
  for (int64_t f0 = 0; f0 < L.frames; f0 += chunk) {
    const int64_t n = std::min(chunk, L.frames - f0);
    const uint8_t* bytes = L.frameBytes > 0
                               ? file.view(L.dataOffset + static_cast<size_t>(f0) * L.frameBytes,
                                           static_cast<size_t>(n) * L.frameBytes)
                               : file.head.data();
    visit(f0, n, bytes);
  }
}

std::optional<Axis> statedVertical(const C3dParameters& P) {
  if (auto ys = P.string("POINT", "Y_SCREEN")) return parseScreenAxis(*ys);
  return std::nullopt;
}

// Events and the vertical axis: the file's Y_SCREEN (the lab axis pointing up
// on screen), else detect(&why) from the frames.
template <class Detect>
void finish(Layout& L, const uint8_t* header, Detect&& detect) {
  Take& t = L.take;
  readEvents(L.P, header, L.proc, t);
  if (auto stated = statedVertical(L.P)) {
    t.vertical = *stated;
  } else {
    std::string why;
    t.vertical = detect(&why);
    t.warnings.push_back(std::string("no POINT:Y_SCREEN; vertical axis ") + axisName(t.vertical) +
                         " detected (" + why + ")");
  }
}

Take decode(const ByteSource& file, const std::filesystem::path& path) {
  Layout L = readLayout(file, path);
  Take& t = L.take;
  const int points = L.points;
  // Every entry is written by the decoder, so skip Take::resize's NaN fill.
  t.positions.resize(L.frames, 3 * static_cast<Eigen::Index>(points));
  t.valid.resize(L.frames, points);
  detail::adviseHugePages(t.positions.data(), static_cast<size_t>(t.positions.size()) * 8);
  detail::adviseHugePages(t.valid.data(), static_cast<size_t>(t.valid.size()));
  forEachChunk(file, L, kChunk, [&](int64_t f0, int64_t n, const uint8_t* bytes) {
    L.decode(bytes, n, t.positions.data() + f0 * 3 * points, t.valid.data() + f0 * points);
  });
  finish(L, file.head.data(), [&](std::string* why) { return detectVerticalAxis(t, why); });
  return std::move(t);
}

// decode()'s frames through a buffer of one small chunk, kept for the gap
// counts and, when the file does not name its vertical axis, the cues to it:
// whole rows only for the frames the point-cloud rule samples, else the head
// and foot markers' columns.
TakeSummary summarizeData(const ByteSource& file, const std::filesystem::path& path,
                          size_t chunkBytes = kSummaryChunk) {
  Layout L = readLayout(file, path);
  const int points = L.points;
  std::optional<VerticalAxisCues> cues;
  if (!statedVertical(L.P)) cues.emplace(L.take, L.frames);
  std::vector<int64_t> gaps(static_cast<size_t>(points), 0);
  std::vector<double> pos;  // rows of a chunk, or one marker's column
  std::unique_ptr<bool[]> valid, column;
  int64_t capacity = 0;
  forEachChunk(file, L, chunkBytes, [&](int64_t f0, int64_t n, const uint8_t* bytes) {
    const auto values = static_cast<size_t>(n) * static_cast<size_t>(points);
    if (n > capacity) {  // the first chunk is the largest
      capacity = n;
      valid = std::make_unique<bool[]>(values);
      column = std::make_unique<bool[]>(static_cast<size_t>(n));
    }
    const bool rows = cues && cues->samples(f0, n);
    if (rows && pos.size() < 3 * values) pos.resize(3 * values);
    L.decode(bytes, n, rows ? pos.data() : nullptr, valid.get());
    addGaps(valid.get(), n, points, gaps);
    if (rows) {
      cues->addFrames(f0, n, pos.data(), valid.get());
    } else if (cues) {
      if (pos.size() < 3 * static_cast<size_t>(n)) pos.resize(3 * static_cast<size_t>(n));
      for (int m : cues->traced()) {
        L.decodeMarker(bytes, n, m, pos.data(), column.get());
        cues->addMarker(m, n, pos.data(), column.get());
      }
    }
  });
  finish(L, file.head.data(), [&](std::string* why) { return cues->decide(why); });
  return describe(L.take, L.frames, std::move(gaps));
}

// Calls use(ByteSource) over the bytes in memory.
template <class Use>
auto fromMemory(std::span<const uint8_t> file, Use&& use) {
  ByteSource src{file, file.size(), [file](size_t offset, size_t) { return file.data() + offset; }};
  return use(src);
}

// Calls use(ByteSource) over the file: its head read at once, the rest
// through one reused buffer.
template <class Use>
auto fromFile(const std::filesystem::path& path, Use&& use) {
  detail::FileReader f(path);
  // The head: the header block and the parameter section as readLayout()
  // bounds it (the whole file when the data start does not lie after the parameters).
  std::vector<uint8_t> head = f.read(0, std::min<size_t>(f.size(), kBlock));
  if (head.size() == kBlock && head[1] == 0x50) {
    const unsigned paramBlock = head[0];
    const size_t paramStart = paramBlock >= 1 ? (paramBlock - 1) * kBlock : 0;
    if (paramStart + 4 <= f.size()) {
      const std::vector<uint8_t> ph = f.read(paramStart, 4);
      const int code = paramBlock >= 2 ? ph[3] : -1;
      const Processor proc =
          code >= 84 && code <= 86 ? static_cast<Processor>(code) : guessProcessor(head.data());
      const size_t want = parameterLimit(readHeader(head.data(), proc), paramBlock, f.size());
      if (want > head.size()) head = f.read(0, std::max(want, paramStart + 4));
    }
  }
  std::vector<uint8_t> buffer;
  ByteSource src{head, f.size(), [&](size_t offset, size_t len) -> const uint8_t* {
                   if (offset + len <= head.size()) return head.data() + offset;
                   f.readInto(offset, len, buffer);
                   return buffer.data();
                 }};
  return use(src);
}

}  // namespace

Take decodeC3d(std::span<const uint8_t> file, const std::filesystem::path& path) {
  return fromMemory(file, [&](const ByteSource& src) { return decode(src, path); });
}

Take readC3d(const std::filesystem::path& path) {
  return fromFile(path, [&](const ByteSource& src) { return decode(src, path); });
}

TakeSummary summarizeC3d(std::span<const uint8_t> file, const std::filesystem::path& path) {
  return fromMemory(file, [&](const ByteSource& src) { return summarizeData(src, path); });
}

TakeSummary summarizeC3d(const std::filesystem::path& path) {
  return fromFile(path, [&](const ByteSource& src) { return summarizeData(src, path); });
}

namespace detail {

TakeSummary summarizeC3d(std::span<const uint8_t> file, const std::filesystem::path& path,
                         size_t chunkBytes) {
  return fromMemory(file,
                    [&](const ByteSource& src) { return summarizeData(src, path, chunkBytes); });
}

}  // namespace detail

}  // namespace md::io
