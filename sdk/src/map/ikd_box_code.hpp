// Compact, conservative bounding boxes for ikd-Tree nodes: six 16-bit codes, each the offset of a
// box face from the node's own point, rounded outwards. 12 bytes instead of a 24-byte float box.
//
// The code is the upper half of an IEEE float (sign, 8-bit exponent, 7 mantissa bits: "bfloat16"):
// decoding is one shift, it is monotone in the usual sign-magnitude sense, it covers the whole
// float range including the infinities an empty box needs, and a relative precision of 2^-8 only
// loosens a box by < 0.4 % of the face's distance from the node's point. A looser box is still a
// correct bound: it prunes a little less, never wrongly, so searches stay exact.
#pragma once

#include <cstdint>
#include <cstring>
#include <limits>

#include "map/point_map.hpp"

namespace sextant::map {

/// A box stored as offsets from a reference point. Thread-safety: a plain value.
struct BoxCode {
  std::uint16_t min[3] = {kPlusInf, kPlusInf, kPlusInf};     ///< codes of min.x, min.y, min.z
  std::uint16_t max[3] = {kMinusInf, kMinusInf, kMinusInf};  ///< codes of max.x, max.y, max.z

  static constexpr std::uint16_t kPlusInf = 0x7F80U;   ///< +infinity (empty box's min)
  static constexpr std::uint16_t kMinusInf = 0xFF80U;  ///< -infinity (empty box's max)
  static constexpr std::uint16_t kZero = 0x0000U;      ///< +0: a face through the point
};

/// The offset a code stands for.
inline float DecodeOffset(std::uint16_t c) {
  const std::uint32_t bits = static_cast<std::uint32_t>(c) << 16U;
  float f = 0.0F;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

/// The next code towards -infinity (-infinity stays).
inline std::uint16_t CodeDown(std::uint16_t c) {
  if (c == BoxCode::kMinusInf) return c;
  if (c == 0x0000U || c == 0x8000U) return 0x8001U;  // +-0 -> the smallest negative
  if ((c & 0x8000U) != 0) return static_cast<std::uint16_t>(c + 1U);
  return static_cast<std::uint16_t>(c - 1U);
}

/// The next code towards +infinity (+infinity stays).
inline std::uint16_t CodeUp(std::uint16_t c) {
  if (c == BoxCode::kPlusInf) return c;
  if (c == 0x0000U || c == 0x8000U) return 0x0001U;
  if ((c & 0x8000U) != 0) return static_cast<std::uint16_t>(c - 1U);
  return static_cast<std::uint16_t>(c + 1U);
}

/// Truncation of a non-NaN float to a code; `away` rounds the magnitude up instead of down.
inline std::uint16_t TruncateToCode(float v, bool away) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  auto c = static_cast<std::uint16_t>(bits >> 16U);
  if (away && (bits & 0xFFFFU) != 0) c = static_cast<std::uint16_t>(c + 1U);  // 0x7F7F+1 is inf
  return c;
}

/// Code of face `lo` relative to `ref` such that ref + DecodeOffset(code) <= lo, as computed.
inline std::uint16_t EncodeLow(float lo, float ref) {
  const float off = lo - ref;
  std::uint16_t c = TruncateToCode(off, off < 0.0F);
  // The float sum may round up past `lo`: step down until it does not (one step in practice).
  while (ref + DecodeOffset(c) > lo) c = CodeDown(c);
  return c;
}

/// Code of face `hi` relative to `ref` such that ref + DecodeOffset(code) >= hi, as computed.
inline std::uint16_t EncodeHigh(float hi, float ref) {
  const float off = hi - ref;
  std::uint16_t c = TruncateToCode(off, off > 0.0F);
  while (ref + DecodeOffset(c) < hi) c = CodeUp(c);
  return c;
}

/// Encodes `b` (empty: min > max, or exact infinities) relative to `ref`; the decoded box contains b.
inline BoxCode EncodeBox(const Box& b, const MapPoint& ref) {
  BoxCode c;
  if (!(b.min.x <= b.max.x && b.min.y <= b.max.y && b.min.z <= b.max.z)) return c;  // empty
  c.min[0] = EncodeLow(b.min.x, ref.x);
  c.min[1] = EncodeLow(b.min.y, ref.y);
  c.min[2] = EncodeLow(b.min.z, ref.z);
  c.max[0] = EncodeHigh(b.max.x, ref.x);
  c.max[1] = EncodeHigh(b.max.y, ref.y);
  c.max[2] = EncodeHigh(b.max.z, ref.z);
  return c;
}

/// The box a code stands for (empty codes decode to +inf min, -inf max).
inline Box DecodeBox(const BoxCode& c, const MapPoint& ref) {
  return {{ref.x + DecodeOffset(c.min[0]), ref.y + DecodeOffset(c.min[1]),
           ref.z + DecodeOffset(c.min[2])},
          {ref.x + DecodeOffset(c.max[0]), ref.y + DecodeOffset(c.max[1]),
           ref.z + DecodeOffset(c.max[2])}};
}

}  // namespace sextant::map
