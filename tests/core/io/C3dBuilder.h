// Test helper: builds small C3D images byte by byte in any of the six
// encodings, with knobs for the oddities real files have (disagreeing
// header/parameters, locked names, LABELS2, analog data, big frame counts).
// Deliberately independent of C3dWriter so reader tests do not trust it.
#pragma once

#include "io/detail/C3dBinary.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace md::test {

using io::detail::Processor;

struct RawParam {
  int group;  // group id (positive)
  std::string name;
  int type;  // -1, 1, 2, 4
  std::vector<int> dims;
  std::vector<uint8_t> data;  // already encoded
  bool locked = false;
};

struct C3dBuilder {
  Processor proc = Processor::Intel;
  bool isFloat = true;
  float scale = 0.1f;  // magnitude; sign set by isFloat
  float rate = 100.0f;
  int points = 2;
  int64_t frames = 10;
  int first = 1;
  std::vector<std::string> labels{"Subj:A", "Subj:B"};
  std::optional<std::string> units = std::string("mm");
  int analogChannels = 0;
  int analogRatio = 1;
  bool lockedGroups = false;
  // Stored (x, y, z, residual) of marker m in frame f, in storage units.
  std::function<std::array<float, 4>(int64_t, int)> sample = [](int64_t f, int m) {
    return std::array<float, 4>{float(10 * m + f + 1), float(-2 * f - 3), float(100 + m), 1.0f};
  };
  std::vector<RawParam> extra;
  // Overrides for the oddities.
  std::optional<int> headerPoints, headerLast, paramDataStart, headerDataStart, headerAnalog;
  std::optional<int> pointUsed;  // POINT:USED if different from points
  bool writePointFrames = true;
  std::optional<uint16_t> pointFramesWord;             // stored int16 POINT:FRAMES
  std::optional<float> pointFramesFloat;               // POINT:FRAMES as float instead
  std::optional<std::pair<uint32_t, uint32_t>> trial;  // ACTUAL_START/END_FIELD
  bool noParameters = false;
  size_t labelsPerParam = 255;

  void u16(uint8_t* p, uint16_t v) const {
    if (proc == Processor::Mips) {
      p[0] = uint8_t(v >> 8), p[1] = uint8_t(v);
    } else {
      p[0] = uint8_t(v), p[1] = uint8_t(v >> 8);
    }
  }
  void f32(uint8_t* p, float v) const {
    if (proc == Processor::Dec) return io::detail::encodeVaxFloat(v, p);
    uint32_t b;
    std::memcpy(&b, &v, 4);
    if (proc == Processor::Mips)
      p[0] = uint8_t(b >> 24), p[1] = uint8_t(b >> 16), p[2] = uint8_t(b >> 8), p[3] = uint8_t(b);
    else
      p[0] = uint8_t(b), p[1] = uint8_t(b >> 8), p[2] = uint8_t(b >> 16), p[3] = uint8_t(b >> 24);
  }
  std::vector<uint8_t> i16s(std::vector<int> v) const {
    std::vector<uint8_t> out(2 * v.size());
    for (size_t i = 0; i < v.size(); ++i) u16(&out[2 * i], uint16_t(v[i]));
    return out;
  }
  std::vector<uint8_t> f32s(std::vector<float> v) const {
    std::vector<uint8_t> out(4 * v.size());
    for (size_t i = 0; i < v.size(); ++i) f32(&out[4 * i], v[i]);
    return out;
  }
  static RawParam chars(int g, const std::string& n, const std::vector<std::string>& v) {
    size_t len = 1;
    for (auto& s : v) len = std::max(len, s.size());
    RawParam p{g, n, -1, {int(len), int(v.size())}, {}};
    for (auto& s : v) {
      std::string t = s;
      t.resize(len, ' ');
      p.data.insert(p.data.end(), t.begin(), t.end());
    }
    return p;
  }
  static RawParam text(int g, const std::string& n, const std::string& s) {
    return RawParam{g, n, -1, {int(s.size())}, std::vector<uint8_t>(s.begin(), s.end())};
  }

  std::vector<uint8_t> params(int dataStart) const {
    std::vector<RawParam> ps;
    ps.push_back({1, "USED", 2, {}, i16s({pointUsed.value_or(points)})});
    ps.push_back({1, "SCALE", 4, {}, f32s({isFloat ? -scale : scale})});
    ps.push_back({1, "RATE", 4, {}, f32s({rate})});
    ps.push_back({1, "DATA_START", 2, {}, i16s({paramDataStart.value_or(dataStart)})});
    if (pointFramesFloat)
      ps.push_back({1, "FRAMES", 4, {}, f32s({*pointFramesFloat})});
    else if (writePointFrames)
      ps.push_back({1, "FRAMES", 2, {}, i16s({int(pointFramesWord.value_or(uint16_t(frames)))})});
    for (size_t s = 0, k = 1; s < labels.size() || k == 1; s += labelsPerParam, ++k) {
      std::vector<std::string> chunk(labels.begin() + s,
                                     labels.begin() + std::min(labels.size(), s + labelsPerParam));
      ps.push_back(chars(1, k == 1 ? "LABELS" : "LABELS" + std::to_string(k), chunk));
    }
    if (units) ps.push_back(text(1, "UNITS", *units));
    ps.push_back({2, "USED", 2, {}, i16s({analogChannels})});
    ps.push_back({2, "RATE", 4, {}, f32s({rate * analogRatio})});
    if (trial) {
      ps.push_back({3,
                    "ACTUAL_START_FIELD",
                    2,
                    {2},
                    i16s({int(trial->first & 0xffff), int(trial->first >> 16)})});
      ps.push_back({3,
                    "ACTUAL_END_FIELD",
                    2,
                    {2},
                    i16s({int(trial->second & 0xffff), int(trial->second >> 16)})});
    }
    for (auto& e : extra) ps.push_back(e);

    std::vector<uint8_t> out{1, 0x50, 0, uint8_t(proc)};
    auto record = [&](const std::string& name, int id, bool locked,
                      const std::vector<uint8_t>& body) {
      out.push_back(uint8_t(locked ? -int(name.size()) : int(name.size())));
      out.push_back(uint8_t(int8_t(id)));
      out.insert(out.end(), name.begin(), name.end());
      uint8_t link[2];
      u16(link, uint16_t(2 + body.size()));
      out.insert(out.end(), link, link + 2);
      out.insert(out.end(), body.begin(), body.end());
    };
    const char* groups[] = {"POINT", "ANALOG", "TRIAL", "EVENT", "FORCE_PLATFORM"};
    for (int g = 0; g < 5; ++g) record(groups[g], -(g + 1), lockedGroups, {0});
    for (auto& p : ps) {
      std::vector<uint8_t> body{uint8_t(int8_t(p.type)), uint8_t(p.dims.size())};
      for (int d : p.dims) body.push_back(uint8_t(d));
      body.insert(body.end(), p.data.begin(), p.data.end());
      body.push_back(0);  // description length
      record(p.name, p.group, p.locked, body);
    }
    out.push_back(0);
    out.push_back(0);
    out.resize((out.size() + 511) / 512 * 512, 0);
    out[2] = uint8_t(out.size() / 512);
    return out;
  }

  std::vector<uint8_t> build() const {
    std::vector<uint8_t> par =
        noParameters ? std::vector<uint8_t>{1, 0x50, 0, uint8_t(proc)} : params(0);
    par.resize((par.size() + 511) / 512 * 512, 0);
    const int dataStart = 2 + int(par.size() / 512);
    if (!noParameters) par = params(dataStart);
    const size_t word = isFloat ? 4 : 2;
    const size_t analog = size_t(analogChannels) * analogRatio;
    const size_t frameBytes = (size_t(points) * 4 + analog) * word;
    std::vector<uint8_t> out(size_t(dataStart - 1) * 512 + size_t(frames) * frameBytes, 0);
    out[0] = 2;
    out[1] = 0x50;
    u16(&out[2], uint16_t(headerPoints.value_or(points)));
    u16(&out[4], uint16_t(headerAnalog.value_or(int(analog))));
    u16(&out[6], uint16_t(first));
    u16(&out[8], uint16_t(headerLast.value_or(int(std::min<int64_t>(first + frames - 1, 65535)))));
    f32(&out[12], isFloat ? -scale : scale);
    u16(&out[16], uint16_t(headerDataStart.value_or(dataStart)));
    u16(&out[18], uint16_t(analogRatio));
    f32(&out[20], rate);
    std::copy(par.begin(), par.end(), out.begin() + 512);
    uint8_t* p = out.data() + size_t(dataStart - 1) * 512;
    for (int64_t f = 0; f < frames; ++f) {
      for (int m = 0; m < points; ++m) {
        auto s = sample(f, m);
        for (int k = 0; k < 4; ++k, p += word) {
          if (isFloat)
            f32(p, s[k]);
          else
            u16(p, uint16_t(int16_t(s[k])));
        }
      }
      for (size_t a = 0; a < analog; ++a, p += word) {
        if (isFloat)
          f32(p, 12345.0f + float(a));
        else
          u16(p, uint16_t(1000 + a));
      }
    }
    return out;
  }
};

// A corrupted copy of `good` for the i-th of a run of mutations: a few random
// bytes changed, mostly in the header and parameters where the structure
// lives, and every 7th copy cut short.
template <class Rng>
std::vector<uint8_t> mutatedC3d(const std::vector<uint8_t>& good, Rng& rng, int i) {
  auto bytes = good;
  const int flips = 1 + int(rng() % 8);
  for (int k = 0; k < flips; ++k) {
    const size_t at =
        (rng() % 4) ? rng() % std::min<size_t>(bytes.size(), 1536) : rng() % bytes.size();
    bytes[at] = uint8_t(rng());
  }
  if (i % 7 == 0) bytes.resize(rng() % bytes.size());
  return bytes;
}

}  // namespace md::test
