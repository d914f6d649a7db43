// The shared cube arithmetic: CubeIndex's truncate-and-correct floor against std::floor.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "map/map_geometry.hpp"
#include "map_test_support.hpp"

namespace sextant::map {
namespace {

// The reference: the definition (floor in double, then the +-2^62 clamp).
std::int64_t ReferenceCubeIndex(float v, float res) {
  const double d = std::floor(static_cast<double>(v) / static_cast<double>(res));
  constexpr double kLimit = 4611686018427387904.0;
  if (!(d > -kLimit)) return -(std::int64_t{1} << 62);
  if (!(d < kLimit)) return std::int64_t{1} << 62;
  return static_cast<std::int64_t>(d);
}

TEST(CubeIndex, EqualsTheFloorOfTheQuotientEverywhere) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  std::vector<float> values{0.0F, -0.0F, 0.5F, -0.5F, 1.0F, -1.0F, 0.25F, -0.25F, 1e-30F, -1e-30F,
                            2.3e18F, -2.3e18F, 4.6e18F, -4.6e18F, 1e19F, -1e19F, 3e38F, -3e38F,
                            kInf, -kInf, std::nanf(""), 4503599627370496.0F, -4503599627370497.0F};
  testing::Rng rng(4);
  for (int i = 0; i < 20000; ++i) {
    const float scale = std::ldexp(1.0F, static_cast<int>(rng() % 80) - 20);
    values.push_back(testing::Uniform(rng, -1.0F, 1.0F) * scale);
    values.push_back(static_cast<float>(static_cast<int>(rng() % 2001) - 1000) * 0.05F);  // grid
  }
  for (const float res : {0.5F, 0.1F, 1.0F, 0.3F, 1e-3F, 7.0F}) {
    for (const float v : values) {
      ASSERT_EQ(CubeIndex(v, res), ReferenceCubeIndex(v, res)) << "v " << v << " res " << res;
    }
  }
}

}  // namespace
}  // namespace sextant::map
