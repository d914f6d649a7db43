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

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

/// The code of the box {p, p} relative to p: every face through the reference is offset +0
/// (p - p is +0 for every finite p, and p + 0 == p), as EncodeBox computes it.
inline BoxCode PointBoxCode() {
  BoxCode c;
  for (int a = 0; a < 3; ++a) c.min[a] = c.max[a] = BoxCode::kZero;
  return c;
}

#if defined(__SSE2__)
namespace box_code_simd {
/// TruncateToCode of lanes 0..3 of `off` (in 32-bit lanes), rounded away where `round` is set.
inline __m128i Truncate(__m128 off, __m128 round) {
  const __m128i bits = _mm_castps_si128(off);
  const __m128i exact = _mm_cmpeq_epi32(_mm_and_si128(bits, _mm_set1_epi32(0xFFFF)), _mm_setzero_si128());
  const __m128i up = _mm_andnot_si128(exact, _mm_castps_si128(round));  // -1 where rounded away
  // (16-bit wrap as in the scalar form; it never happens for a non-NaN offset)
  return _mm_and_si128(_mm_sub_epi32(_mm_srli_epi32(bits, 16), up), _mm_set1_epi32(0xFFFF));
}

/// EncodeBox of the box with faces `lo`, `hi` relative to `ref` (lanes 0..2; lane 3 of all three
/// must be 0). The six faces are truncated and checked at once (Update codes a box per rebuilt
/// node); a face whose check fails takes the scalar form's steps from the same code: same codes.
inline BoxCode EncodeFaces(__m128 lo, __m128 hi, __m128 ref) {
  BoxCode c;
  if (_mm_movemask_ps(_mm_cmple_ps(lo, hi)) != 0xF) return c;  // empty (as EncodeBox's test)
  const __m128 off_lo = _mm_sub_ps(lo, ref);
  const __m128 off_hi = _mm_sub_ps(hi, ref);
  const __m128i c_lo = Truncate(off_lo, _mm_cmplt_ps(off_lo, _mm_setzero_ps()));
  const __m128i c_hi = Truncate(off_hi, _mm_cmpgt_ps(off_hi, _mm_setzero_ps()));
  const __m128i d_lo = _mm_slli_epi32(c_lo, 16);  // the decoded offsets' bits
  const __m128i d_hi = _mm_slli_epi32(c_hi, 16);
  const int bad = _mm_movemask_ps(_mm_cmpgt_ps(_mm_add_ps(ref, _mm_castsi128_ps(d_lo)), lo)) |
                  _mm_movemask_ps(_mm_cmplt_ps(_mm_add_ps(ref, _mm_castsi128_ps(d_hi)), hi));
  // Sign-extended 16-bit codes pack without saturation: lanes min0 min1 min2 0 max0 max1 max2 0.
  alignas(16) std::uint16_t codes[8];
  _mm_store_si128(reinterpret_cast<__m128i*>(codes),
                  _mm_packs_epi32(_mm_srai_epi32(d_lo, 16), _mm_srai_epi32(d_hi, 16)));
  std::memcpy(c.min, codes, sizeof c.min);
  std::memcpy(c.max, codes + 4, sizeof c.max);
  if (bad != 0) {  // the float sum rounded past a face: step as EncodeLow / EncodeHigh do
    alignas(16) float rv[4];
    alignas(16) float lv[4];
    alignas(16) float hv[4];
    _mm_store_ps(rv, ref);
    _mm_store_ps(lv, lo);
    _mm_store_ps(hv, hi);
    for (int a = 0; a < 3; ++a) {
      while (rv[a] + DecodeOffset(c.min[a]) > lv[a]) c.min[a] = CodeDown(c.min[a]);
      while (rv[a] + DecodeOffset(c.max[a]) < hv[a]) c.max[a] = CodeUp(c.max[a]);
    }
  }
  return c;
}
}  // namespace box_code_simd
#endif

/// Encodes `b` (empty: min > max, or exact infinities) relative to `ref`; the decoded box contains b.
inline BoxCode EncodeBox(const Box& b, const MapPoint& ref) {
#if defined(__SSE2__)
  return box_code_simd::EncodeFaces(_mm_set_ps(0.0F, b.min.z, b.min.y, b.min.x),
                                    _mm_set_ps(0.0F, b.max.z, b.max.y, b.max.x),
                                    _mm_set_ps(0.0F, ref.z, ref.y, ref.x));
#else
  BoxCode c;
  if (!(b.min.x <= b.max.x && b.min.y <= b.max.y && b.min.z <= b.max.z)) return c;  // empty
  c.min[0] = EncodeLow(b.min.x, ref.x);
  c.min[1] = EncodeLow(b.min.y, ref.y);
  c.min[2] = EncodeLow(b.min.z, ref.z);
  c.max[0] = EncodeHigh(b.max.x, ref.x);
  c.max[1] = EncodeHigh(b.max.y, ref.y);
  c.max[2] = EncodeHigh(b.max.z, ref.z);
  return c;
#endif
}

/// The box a code stands for (empty codes decode to +inf min, -inf max).
inline Box DecodeBox(const BoxCode& c, const MapPoint& ref) {
  return {{ref.x + DecodeOffset(c.min[0]), ref.y + DecodeOffset(c.min[1]),
           ref.z + DecodeOffset(c.min[2])},
          {ref.x + DecodeOffset(c.max[0]), ref.y + DecodeOffset(c.max[1]),
           ref.z + DecodeOffset(c.max[2])}};
}

}  // namespace sextant::map
