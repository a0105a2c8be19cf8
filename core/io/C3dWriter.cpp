#include "io/C3dWriter.h"

#include "io/AtomicWrite.h"
#include "io/detail/C3dBinary.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

namespace md::io {

namespace {

using detail::storeFloatLE;
using detail::storeU16LE;

constexpr size_t kBlock = 512;

// Builds the parameter section record by record; each record's link is
// patched when the next one starts, the last link stays 0.
class ParamSection {
 public:
  ParamSection() { bytes_ = {0x01, 0x50, 0x00, 84}; }  // block count patched in finish()

  void group(int id, const std::string& name, const std::string& desc) {
    begin(name, static_cast<int8_t>(-id));
    text(desc);
  }
  void int16s(int group, const std::string& name, const std::vector<int>& dims,
              const std::vector<uint16_t>& v) {
    param(group, name, 2, dims);
    for (uint16_t x : v) {
      uint8_t b[2];
      storeU16LE(b, x);
      bytes_.insert(bytes_.end(), b, b + 2);
    }
    text("");
  }
  void int16(int group, const std::string& name, uint16_t v) { int16s(group, name, {}, {v}); }
  void floats(int group, const std::string& name, const std::vector<int>& dims,
              const std::vector<float>& v) {
    param(group, name, 4, dims);
    for (float x : v) {
      uint8_t b[4];
      storeFloatLE(b, x);
      bytes_.insert(bytes_.end(), b, b + 4);
    }
    text("");
  }
  void real(int group, const std::string& name, float v) { floats(group, name, {}, {v}); }
  // A 2-D char array [len, count] with blank padding.
  void strings(int group, const std::string& name, const std::vector<std::string>& v) {
    size_t len = 1;
    for (const auto& s : v) len = std::max(len, s.size());
    len = std::min<size_t>(len, 255);
    param(group, name, -1, {static_cast<int>(len), static_cast<int>(v.size())});
    for (const auto& s : v) {
      std::string padded = s.substr(0, len);
      padded.resize(len, ' ');
      bytes_.insert(bytes_.end(), padded.begin(), padded.end());
    }
    text("");
  }
  void string(int group, const std::string& name, const std::string& s) {
    param(group, name, -1, {static_cast<int>(std::max<size_t>(1, s.size()))});
    std::string padded = s.empty() ? " " : s;
    bytes_.insert(bytes_.end(), padded.begin(), padded.end());
    text("");
  }

  // Pads to whole blocks and returns the section.
  std::vector<uint8_t> finish() {
    bytes_.push_back(0);  // a zero name length after the last record
    const size_t blocks = (bytes_.size() + kBlock - 1) / kBlock;
    if (blocks > 255) throw std::runtime_error("C3D parameter section too large");
    bytes_.resize(blocks * kBlock, 0);
    bytes_[2] = static_cast<uint8_t>(blocks);
    return std::move(bytes_);
  }
  size_t blocksSoFar() const { return (bytes_.size() + 1 + kBlock - 1) / kBlock; }

 private:
  void begin(const std::string& name, int8_t id) {
    if (linkAt_) {
      const size_t link = bytes_.size() - linkAt_;
      if (link > 32767) throw std::runtime_error("C3D parameter '" + name + "' too large");
      storeU16LE(&bytes_[linkAt_], static_cast<uint16_t>(link));
    }
    bytes_.push_back(static_cast<uint8_t>(name.size()));
    bytes_.push_back(static_cast<uint8_t>(id));
    bytes_.insert(bytes_.end(), name.begin(), name.end());
    linkAt_ = bytes_.size();
    bytes_.push_back(0);
    bytes_.push_back(0);
  }
  void param(int group, const std::string& name, int8_t type, const std::vector<int>& dims) {
    begin(name, static_cast<int8_t>(group));
    bytes_.push_back(static_cast<uint8_t>(type));
    bytes_.push_back(static_cast<uint8_t>(dims.size()));
    for (int d : dims) bytes_.push_back(static_cast<uint8_t>(d));
  }
  void text(const std::string& desc) {
    bytes_.push_back(static_cast<uint8_t>(desc.size()));
    bytes_.insert(bytes_.end(), desc.begin(), desc.end());
  }
  std::vector<uint8_t> bytes_;
  size_t linkAt_ = 0;
};

std::string screenX(Axis v) { return v == Axis::X ? "+Y" : "+X"; }
std::string screenY(Axis v) {
  return std::string("+") + (v == Axis::X ? 'X' : v == Axis::Y ? 'Y' : 'Z');
}

enum Group { kPoint = 1, kAnalog = 2, kTrial = 3, kEvent = 4 };

std::vector<uint8_t> parameters(const Take& t, uint16_t dataStart) {
  const int64_t frames = t.frameCount();
  const int points = t.markerCount();
  const int64_t first = t.first_frame;
  const int64_t last = first + frames - 1;
  ParamSection s;
  s.group(kPoint, "POINT", "3-D point parameters");
  s.int16(kPoint, "USED", static_cast<uint16_t>(points));
  s.real(kPoint, "SCALE", -1.0f);  // negative: float storage
  s.real(kPoint, "RATE", static_cast<float>(t.rate_hz));
  s.int16(kPoint, "DATA_START", dataStart);
  // Up to 65,535 frames as the usual 16-bit word (read unsigned); beyond that a float.
  if (frames <= 65535)
    s.int16(kPoint, "FRAMES", static_cast<uint16_t>(frames));
  else
    s.real(kPoint, "FRAMES", static_cast<float>(frames));
  for (int start = 0, k = 1; start < points || k == 1; start += 255, ++k) {
    std::vector<std::string> chunk(t.labels.begin() + start,
                                   t.labels.begin() + std::min(points, start + 255));
    s.strings(kPoint, k == 1 ? "LABELS" : "LABELS" + std::to_string(k), chunk);
  }
  s.string(kPoint, "UNITS", "mm");
  s.string(kPoint, "X_SCREEN", screenX(t.vertical));
  s.string(kPoint, "Y_SCREEN", screenY(t.vertical));

  s.group(kAnalog, "ANALOG", "Analog data parameters");
  s.int16(kAnalog, "USED", 0);
  s.real(kAnalog, "RATE", static_cast<float>(t.rate_hz));

  // The true first and last frame as 32-bit numbers, two 16-bit words, low first.
  s.group(kTrial, "TRIAL", "Trial frame range");
  auto split = [](int64_t v) {
    const auto u = static_cast<uint32_t>(std::clamp<int64_t>(v, 0, 0xffffffffLL));
    return std::vector<uint16_t>{static_cast<uint16_t>(u & 0xffff), static_cast<uint16_t>(u >> 16)};
  };
  s.int16s(kTrial, "ACTUAL_START_FIELD", {2}, split(first));
  s.int16s(kTrial, "ACTUAL_END_FIELD", {2}, split(std::max(first, last)));

  if (!t.events.empty()) {
    const size_t n = std::min<size_t>(t.events.size(), 255);
    std::vector<std::string> labels, contexts;
    std::vector<float> times;
    for (size_t i = 0; i < n; ++i) {
      const auto& e = t.events[i];
      labels.push_back(e.label);
      contexts.push_back(e.context);
      const double minutes = std::floor(e.time_s / 60.0);  // keeps float precision for long takes
      times.push_back(static_cast<float>(minutes));
      times.push_back(static_cast<float>(e.time_s - 60.0 * minutes));
    }
    s.group(kEvent, "EVENT", "Events");
    s.int16(kEvent, "USED", static_cast<uint16_t>(n));
    s.strings(kEvent, "LABELS", labels);
    s.strings(kEvent, "CONTEXTS", contexts);
    s.floats(kEvent, "TIMES", {2, static_cast<int>(n)}, times);
  }
  return s.finish();
}

}  // namespace

std::vector<uint8_t> encodeC3d(const Take& t) {
  const int64_t frames = t.frameCount();
  const int points = t.markerCount();
  if (points > 65535) throw std::runtime_error("C3D holds at most 65535 points");
  if (t.positions.cols() != 3 * points || t.valid.cols() != points || t.valid.rows() != frames)
    throw std::runtime_error("take shape is inconsistent (labels, positions, validity)");

  // The parameter size does not depend on DATA_START's value: build once to size it.
  const size_t paramBlocks = parameters(t, 0).size() / kBlock;
  const size_t dataBlock = 2 + paramBlocks;  // header is block 1, parameters from block 2
  if (dataBlock > 65535) throw std::runtime_error("C3D parameter section too large");
  const std::vector<uint8_t> params = parameters(t, static_cast<uint16_t>(dataBlock));

  const size_t dataBytes = static_cast<size_t>(frames) * points * 16;
  const size_t total = (dataBlock - 1) * kBlock + (dataBytes + kBlock - 1) / kBlock * kBlock;
  std::vector<uint8_t> out(total, 0);

  uint8_t* h = out.data();
  h[0] = 2;
  h[1] = 0x50;
  const int64_t first = frames > 0 ? std::clamp<int64_t>(t.first_frame, 0, 65535) : 1;
  const int64_t last = frames > 0 ? std::min<int64_t>(t.first_frame + frames - 1, 65535) : 0;
  storeU16LE(h + 2, static_cast<uint16_t>(points));
  storeU16LE(h + 4, 0);  // analog samples per frame
  storeU16LE(h + 6, static_cast<uint16_t>(first));
  storeU16LE(h + 8, static_cast<uint16_t>(std::max<int64_t>(last, 0)));
  storeFloatLE(h + 12, -1.0f);
  storeU16LE(h + 16, static_cast<uint16_t>(dataBlock));
  storeFloatLE(h + 20, static_cast<float>(t.rate_hz));
  storeU16LE(h + 298, 12345);  // word 150: events use 4-character labels
  std::copy(params.begin(), params.end(), out.begin() + kBlock);

  uint8_t* p = out.data() + (dataBlock - 1) * kBlock;
  for (int64_t f = 0; f < frames; ++f) {
    const double* row = t.positions.row(f).data();
    for (int m = 0; m < points; ++m, p += 16) {
      if (!t.valid(f, m)) {
        storeFloatLE(p + 12, -1.0f);  // coordinates stay 0
        continue;
      }
      storeFloatLE(p, static_cast<float>(row[3 * m]));
      storeFloatLE(p + 4, static_cast<float>(row[3 * m + 1]));
      storeFloatLE(p + 8, static_cast<float>(row[3 * m + 2]));
      storeFloatLE(p + 12, 0.0f);
    }
  }
  return out;
}

void writeC3d(const Take& take, const std::filesystem::path& path) {
  const std::vector<uint8_t> bytes = encodeC3d(take);
  writeAtomically(path,
                  std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace md::io
