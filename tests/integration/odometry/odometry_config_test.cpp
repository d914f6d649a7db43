#include <gtest/gtest.h>

#include "sextant/odometry.hpp"

namespace sextant {
namespace {

TEST(OdometryConfig, EveryKeyCanBeSetAndUnknownKeysAreRefused) {
  OdometryConfig c;
  EXPECT_TRUE(SetOdometryOption(&c, "filter_size_surf", "0.25").ok());
  EXPECT_EQ(c.filter_size_surf, 0.25);
  EXPECT_TRUE(SetOdometryOption(&c, "extrinsic_T", "0.1, -0.2,0.3").ok());
  EXPECT_EQ(c.extrinsic_T[1], -0.2);
  EXPECT_TRUE(SetOdometryOption(&c, "extrinsic_est_en", "true").ok());
  EXPECT_TRUE(c.extrinsic_est_en);
  EXPECT_TRUE(SetOdometryOption(&c, "map_type", "ivox").ok());
  EXPECT_EQ(SetOdometryOption(&c, "filter_size_sruf", "1").code(), StatusCode::kNotFound);
  const Status bad = SetOdometryOption(&c, "max_iteration", "2.5");
  EXPECT_EQ(bad.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(bad.message().find("max_iteration"), std::string::npos);
  EXPECT_FALSE(SetOdometryOption(&c, "extrinsic_R", "1,0,0,0,1,0,0,0").ok());
  EXPECT_FALSE(SetOdometryOption(&c, "map_type", "octree").ok());
  EXPECT_TRUE(c.overlap_map_insert);
  EXPECT_TRUE(SetOdometryOption(&c, "overlap_map_insert", "false").ok());
  EXPECT_FALSE(c.overlap_map_insert);
  // Every listed key is accepted by the setter (with a value valid for most keys).
  for (const std::string& key : OdometryOptionKeys()) {
    OdometryConfig fresh;
    const char* value = key == "extrinsic_T" ? "0,0,0"
                        : key == "extrinsic_R" ? "1,0,0,0,1,0,0,0,1"
                        : key == "map_type"    ? "ikd_tree"
                        : key == "extrinsic_est_en" || key == "lidar_only" || key == "adaptive_voxel" ||
                                  key == "range_image_filter" || key == "stability_weighting" ||
                                  key == "degeneracy_remap" || key == "overlap_map_insert"
                              ? "false"
                        : key == "degeneracy_ratio" ? "0.05"
                                                    : "5";
    EXPECT_TRUE(SetOdometryOption(&fresh, key, value).ok()) << key;
  }
}

TEST(OdometryConfig, CreateValidatesTheConfig) {
  OdometryConfig c;
  c.max_iteration = 0;
  auto odometry = Odometry::Create(c, Logger::Silent());
  ASSERT_FALSE(odometry);
  EXPECT_NE(odometry.status().message().find("max_iteration"), std::string::npos);
  OdometryConfig skewed;
  skewed.extrinsic_R = {1, 0, 0, 0, 1, 0, 0, 0, 2};
  EXPECT_FALSE(Odometry::Create(skewed, Logger::Silent()));
  EXPECT_TRUE(Odometry::Create(OdometryConfig{}, Logger::Silent()));
}

}  // namespace
}  // namespace sextant
