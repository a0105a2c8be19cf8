// Byte-level loads and stores for the three C3D processor types. The
// processor type fixes the byte order of every 16-bit word and the float
// format: Intel = little-endian IEEE, MIPS = big-endian IEEE, DEC = little-
// endian words with VAX F-floats. Loads go through explicit byte shifts so
// they are alignment-free and independent of the host's byte order.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>

namespace md::io::detail {

enum class Processor : uint8_t { Intel = 84, Dec = 85, Mips = 86 };

const char* processorName(Processor p);

inline uint16_t loadU16LE(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
inline uint16_t loadU16BE(const uint8_t* p) { return static_cast<uint16_t>((p[0] << 8) | p[1]); }
inline uint32_t loadU32LE(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
         (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}
inline uint32_t loadU32BE(const uint8_t* p) {
  return (static_cast<uint32_t>(p[0]) << 24) | (static_cast<uint32_t>(p[1]) << 16) |
         (static_cast<uint32_t>(p[2]) << 8) | static_cast<uint32_t>(p[3]);
}

// VAX F-float: sign, 8-bit exponent (bias 128) and a 0.1fff mantissa, stored
// as two little-endian 16-bit words with the high word first. With the words
// swapped the bit layout is IEEE's, and the value is a quarter of the IEEE
// reading (exponent bias 128 vs 127 and the hidden bit at 2^-1 vs 2^0).
inline float decodeVaxFloat(const uint8_t* p) {
  const uint32_t bits = (static_cast<uint32_t>(p[1]) << 24) | (static_cast<uint32_t>(p[0]) << 16) |
                        (static_cast<uint32_t>(p[3]) << 8) | static_cast<uint32_t>(p[2]);
  const uint32_t exponent = (bits >> 23) & 0xffu;
  if (exponent > 2) return std::bit_cast<float>(bits - (2u << 23));  // exact: exponent - 2
  if (exponent == 0) return 0.0f;  // VAX zero (a set sign bit would be a reserved operand)
  // Exponent 1 or 2: the result is an IEEE subnormal; compute it explicitly.
  const float mantissa = 1.0f + static_cast<float>(bits & 0x7fffffu) / 8388608.0f;
  const float v = std::ldexp(mantissa, static_cast<int>(exponent) - 129);
  return (bits & 0x80000000u) ? -v : v;
}

// Inverse of decodeVaxFloat for normal values (used by tests to make DEC files).
inline void encodeVaxFloat(float v, uint8_t* out) {
  uint32_t bits = 0;
  if (v != 0.0f && std::isfinite(v)) {
    uint32_t ieee = std::bit_cast<uint32_t>(v);
    const uint32_t exponent = (ieee >> 23) & 0xffu;
    if (exponent != 0 && exponent < 254) bits = ieee + (2u << 23);
  }
  out[0] = static_cast<uint8_t>(bits >> 16);
  out[1] = static_cast<uint8_t>(bits >> 24);
  out[2] = static_cast<uint8_t>(bits);
  out[3] = static_cast<uint8_t>(bits >> 8);
}

inline uint16_t loadU16(const uint8_t* p, Processor pr) {
  return pr == Processor::Mips ? loadU16BE(p) : loadU16LE(p);
}
inline int16_t loadI16(const uint8_t* p, Processor pr) {
  return static_cast<int16_t>(loadU16(p, pr));  // modular conversion, defined in C++20
}
inline float loadFloat(const uint8_t* p, Processor pr) {
  switch (pr) {
    case Processor::Intel:
      return std::bit_cast<float>(loadU32LE(p));
    case Processor::Mips:
      return std::bit_cast<float>(loadU32BE(p));
    case Processor::Dec:
      return decodeVaxFloat(p);
  }
  return 0.0f;
}

inline void storeU16LE(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
}
inline void storeFloatLE(uint8_t* p, float v) {
  const uint32_t b = std::bit_cast<uint32_t>(v);
  p[0] = static_cast<uint8_t>(b);
  p[1] = static_cast<uint8_t>(b >> 8);
  p[2] = static_cast<uint8_t>(b >> 16);
  p[3] = static_cast<uint8_t>(b >> 24);
}

// The residual word of a float-storage point is a float holding an integer.
// Casting an out-of-range float to an integer is undefined behaviour, so the
// range is checked first; nullopt means "not a 16-bit word" (e.g. 32768.0, NaN).
inline std::optional<int16_t> residualWordFromFloat(float r) {
  if (!(r >= -32768.0f && r <= 32767.0f)) return std::nullopt;  // also rejects NaN
  return static_cast<int16_t>(static_cast<int32_t>(r));
}

}  // namespace md::io::detail
