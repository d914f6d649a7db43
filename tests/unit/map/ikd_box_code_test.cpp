// The ikd-Tree's coded boxes: conservative (the decoded box always contains the encoded one),
// tight (looser by at most ~2^-7 of each face's offset), exact where it matters (a face through
// the reference point, empty boxes, infinities), and the code steps are monotone.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "map/ikd_box_code.hpp"
#include "map/ikd_node_pool.hpp"
#include "map/map_geometry.hpp"
#include "map_test_support.hpp"

namespace sextant::map {
namespace {

using testing::Rng;

float Ulp(float v) { return std::nextafter(v, std::numeric_limits<float>::infinity()) - v; }

bool IsNanCode(std::uint16_t c) { return (c & 0x7F80U) == 0x7F80U && (c & 0x007FU) != 0; }

// A coordinate of a random magnitude between 1e-6 and 1e6 m, either sign.
float RandomCoord(Rng& rng) {
  const float e = testing::Uniform(rng, -6.0F, 6.0F);
  const float mag = std::pow(10.0F, e);
  return (rng() & 1U) != 0 ? mag : -mag;
}

TEST(IkdBoxCode, StepsAreStrictlyMonotone) {
  for (std::uint32_t i = 0; i <= 0xFFFFU; ++i) {
    const auto c = static_cast<std::uint16_t>(i);
    if (IsNanCode(c)) continue;
    const float v = DecodeOffset(c);
    if (c != BoxCode::kPlusInf) {
      EXPECT_GT(DecodeOffset(CodeUp(c)), v) << std::hex << i;
    }
    if (c != BoxCode::kMinusInf) {
      EXPECT_LT(DecodeOffset(CodeDown(c)), v) << std::hex << i;
    }
  }
  EXPECT_EQ(CodeUp(BoxCode::kPlusInf), BoxCode::kPlusInf);
  EXPECT_EQ(CodeDown(BoxCode::kMinusInf), BoxCode::kMinusInf);
}

TEST(IkdBoxCode, DecodedBoxContainsTheBoxAndIsTight) {
  Rng rng(77);
  for (int i = 0; i < 200000; ++i) {
    const float ref = RandomCoord(rng);
    // Faces near the reference (Sterbenz range), at random magnitudes, and at the reference.
    const std::uint64_t kind = rng() % 3;
    const float a = kind == 0 ? ref * testing::Uniform(rng, 0.5F, 2.0F) : RandomCoord(rng);
    const float b = kind == 2 ? ref : RandomCoord(rng);
    const float lo = std::min(a, b);
    const float hi = std::max(a, b);
    const float dlo = ref + DecodeOffset(EncodeLow(lo, ref));
    const float dhi = ref + DecodeOffset(EncodeHigh(hi, ref));
    ASSERT_LE(dlo, lo) << "ref " << ref << " lo " << lo;
    ASSERT_GE(dhi, hi) << "ref " << ref << " hi " << hi;
    // Looser by at most one code step of the offset (2^-7 relative) plus the sum's rounding.
    const float slack_lo = std::abs(lo - ref) / 64.0F + 4.0F * Ulp(std::max(std::abs(lo), std::abs(ref)));
    const float slack_hi = std::abs(hi - ref) / 64.0F + 4.0F * Ulp(std::max(std::abs(hi), std::abs(ref)));
    ASSERT_LE(lo - dlo, slack_lo) << "ref " << ref << " lo " << lo << " decoded " << dlo;
    ASSERT_LE(dhi - hi, slack_hi) << "ref " << ref << " hi " << hi << " decoded " << dhi;
  }
}

TEST(IkdBoxCode, FaceThroughTheReferenceIsExact) {
  Rng rng(3);
  for (int i = 0; i < 1000; ++i) {
    MapPoint p = testing::UniformPoint(rng, 1000.0F);
    if (i == 0) p = {0.0F, -0.0F, std::numeric_limits<float>::max()};
    const BoxCode c = EncodeBox({p, p}, p);
    const BoxCode zero = PointBoxCode();  // what the tree writes for a leaf instead
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(c.min[a], zero.min[a]);
      EXPECT_EQ(c.max[a], zero.max[a]);
    }
    const Box b = DecodeBox(c, p);
    EXPECT_EQ(b.min.x, p.x);
    EXPECT_EQ(b.min.y, p.y);
    EXPECT_EQ(b.min.z, p.z);
    EXPECT_EQ(b.max.x, p.x);
    EXPECT_EQ(b.max.y, p.y);
    EXPECT_EQ(b.max.z, p.z);
  }
}

TEST(IkdBoxCode, EmptyAndInfiniteBoxesSurvive) {
  constexpr float inf = std::numeric_limits<float>::infinity();
  const MapPoint ref{12.5F, -3.0F, 100.0F};
  const Box empty = DecodeBox(EncodeBox({{inf, inf, inf}, {-inf, -inf, -inf}}, ref), ref);
  EXPECT_GT(empty.min.x, empty.max.x);
  EXPECT_GT(empty.min.y, empty.max.y);
  EXPECT_GT(empty.min.z, empty.max.z);
  const Box inverted = DecodeBox(EncodeBox({{1, 1, 1}, {0, 0, 0}}, ref), ref);
  EXPECT_GT(inverted.min.x, inverted.max.x) << "min > max encodes as empty";
  const Box all = DecodeBox(EncodeBox({{-inf, -inf, -inf}, {inf, inf, inf}}, ref), ref);
  EXPECT_EQ(all.min.x, -inf);
  EXPECT_EQ(all.max.z, inf);
  // Offsets beyond the finite range round out to infinity, never in.
  const float big = std::numeric_limits<float>::max();
  const Box huge = DecodeBox(EncodeBox({{-big, 0, 0}, {big, 0, 0}}, ref), ref);
  EXPECT_LE(huge.min.x, -big);
  EXPECT_GE(huge.max.x, big);
}

// EncodeBox (SSE2 when available) gives each face the code EncodeLow / EncodeHigh give it alone,
// for faces near the reference, at random magnitudes, through it, and infinite ones.
TEST(IkdBoxCode, EncodeBoxEqualsPerFaceForm) {
  constexpr float inf = std::numeric_limits<float>::infinity();
  Rng rng(19);
  auto coord = [&rng](float ref) {
    switch (rng() % 5) {
      case 0: return ref * testing::Uniform(rng, 0.5F, 2.0F);
      case 1: return ref;
      case 2: return (rng() & 1U) != 0 ? inf : -inf;
      case 3: return ref + testing::Uniform(rng, -1.0F, 1.0F);
      default: return RandomCoord(rng);
    }
  };
  for (int i = 0; i < 200000; ++i) {
    const MapPoint ref{RandomCoord(rng), RandomCoord(rng), RandomCoord(rng)};
    const float r[3] = {ref.x, ref.y, ref.z};
    float lo[3];
    float hi[3];
    for (int a = 0; a < 3; ++a) {
      const float u = coord(r[a]);
      const float v = coord(r[a]);
      lo[a] = std::min(u, v);
      hi[a] = std::max(u, v);
    }
    const BoxCode c = EncodeBox({{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}}, ref);
    for (int a = 0; a < 3; ++a) {
      ASSERT_EQ(c.min[a], EncodeLow(lo[a], r[a])) << "i " << i << " axis " << a;
      ASSERT_EQ(c.max[a], EncodeHigh(hi[a], r[a])) << "i " << i << " axis " << a;
    }
  }
}

// The node's (SSE2 when available) pruning distance, point distance, containment and box and point
// relations equal the scalar forms on its decoded box bit for bit, for boxes of every size, empty
// ones, queries inside and out.
TEST(IkdBoxCode, NodeBoxDistanceEqualsScalarForm) {
  Rng rng(11);
  for (int i = 0; i < 100000; ++i) {
    IkdNode node;
    node.p = testing::UniformPoint(rng, 200.0F);
    node.size = static_cast<std::uint32_t>(rng());  // neighbouring fields must not matter
    node.invalid = static_cast<std::uint32_t>(rng());
    node.left = static_cast<std::uint32_t>(rng());
    const float s = std::pow(10.0F, testing::Uniform(rng, -4.0F, 2.0F));
    const Box b = testing::RandomBox(rng, 200.0F, s);
    node.range = (rng() % 16 == 0) ? BoxCode{} : EncodeBox(b, node.p);
    const MapPoint q = (rng() % 2 == 0) ? testing::UniformPoint(rng, 200.0F)
                                        : MapPoint{b.min.x + s * 0.5F, b.min.y, b.max.z};
    const float want = BoxDist2(node.box(), q);
    const float got = node.BoxDist2To(q);
    ASSERT_EQ(got, want) << "i " << i;
    const Box nb = node.box();
    ASSERT_EQ(node.BoxContains(q), InBox(nb, q)) << "i " << i;
    const Box other = testing::RandomBox(rng, 200.0F, s * 4.0F);
    const IkdNode::Relation rel = node.RelationTo(other);
    const bool meets = nb.min.x <= other.max.x && nb.max.x >= other.min.x &&
                       nb.min.y <= other.max.y && nb.max.y >= other.min.y &&
                       nb.min.z <= other.max.z && nb.max.z >= other.min.z;
    const bool within = nb.min.x >= other.min.x && nb.max.x <= other.max.x &&
                        nb.min.y >= other.min.y && nb.max.y <= other.max.y &&
                        nb.min.z >= other.min.z && nb.max.z <= other.max.z;
    ASSERT_EQ(rel.intersects, meets) << "i " << i;
    ASSERT_EQ(rel.inside, within) << "i " << i;
    // The query's lanes built once (QueryPoint) give the same distances; a point relation equals
    // the relation to the box {q, q} (q sometimes on a face, sometimes the whole box).
    const QueryPoint lanes(q);
    ASSERT_EQ(node.BoxDist2To(lanes), want) << "i " << i;
    ASSERT_EQ(node.Dist2To(lanes), Dist2(q, node.p)) << "i " << i;
    const MapPoint on = (rng() % 4 == 0) ? node.p : q;
    if (rng() % 8 == 0) node.range = EncodeBox({on, on}, node.p);
    const IkdNode::Relation point_rel = node.RelationToPoint(QueryPoint(on));
    const IkdNode::Relation box_rel = node.RelationTo({on, on});
    ASSERT_EQ(point_rel.intersects, box_rel.intersects) << "i " << i;
    ASSERT_EQ(point_rel.inside, box_rel.inside) << "i " << i;
  }
}

}  // namespace
}  // namespace sextant::map
