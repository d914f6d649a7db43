// The YAML subset and its mapping onto OdometryConfig: FAST-LIO's config layout loads, unknown
// keys fail with file:line, unsupported YAML is refused with its line.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/odometry_config_file.hpp"
#include "common/yaml_subset.hpp"

namespace sextant::tools {
namespace {

// The layout of FAST-LIO's config/velodyne.yaml (sections, comments, a list over three lines).
constexpr const char* kFastLioLayout = R"(common:
    lid_topic:  "/velodyne_points"
    imu_topic:  "/imu/data"
    time_sync_en: false         # ONLY turn on when external time synchronization is really not possible
    time_offset_lidar_to_imu: 0.004 # Time offset between lidar and IMU

preprocess:
    lidar_type: 2                # 1 for Livox serials LiDAR, 2 for Velodyne LiDAR
    scan_line: 16
    scan_rate: 10                # only need to be set for velodyne, unit: hz,
    timestamp_unit: 2
    blind: 2

mapping:
    acc_cov: 0.2
    gyr_cov: 0.3
    b_acc_cov: 0.0002
    b_gyr_cov: 0.0003
    fov_degree:    180
    det_range:     80.0
    extrinsic_est_en:  false      # true: enable the online estimation of IMU-LiDAR extrinsic
    extrinsic_T: [ 0, 0, 0.28]
    extrinsic_R: [ 0, -1, 0,
                   1, 0, 0,
                   0, 0, 1]

publish:
    path_en:  false
    scan_publish_en:  true       # false: close all the point cloud output

pcd_save:
    pcd_save_en: true
    interval: -1                 # how many LiDAR frames saved in each pcd file;
)";

TEST(OdometryConfigFile, FastLioLayoutLoadsAndRosKeysAreNoted) {
  OdometryConfig c;
  std::vector<std::string> notes;
  const Status st = ApplyOdometryConfigText(kFastLioLayout, "velodyne.yaml", &c, &notes);
  ASSERT_TRUE(st.ok()) << st.ToString();
  EXPECT_EQ(c.time_offset_lidar_to_imu, 0.004);
  EXPECT_EQ(c.blind, 2.0);
  EXPECT_EQ(c.acc_cov, 0.2);
  EXPECT_EQ(c.gyr_cov, 0.3);
  EXPECT_EQ(c.b_acc_cov, 0.0002);
  EXPECT_EQ(c.b_gyr_cov, 0.0003);
  EXPECT_EQ(c.det_range, 80.0);
  EXPECT_FALSE(c.extrinsic_est_en);
  EXPECT_EQ(c.extrinsic_T, (std::array<double, 3>{0, 0, 0.28}));
  EXPECT_EQ(c.extrinsic_R, (std::array<double, 9>{0, -1, 0, 1, 0, 0, 0, 0, 1}));
  // lid_topic, imu_topic, time_sync_en, lidar_type, scan_line, scan_rate, timestamp_unit,
  // fov_degree, path_en, scan_publish_en, pcd_save_en, interval.
  ASSERT_EQ(notes.size(), 12U);
  EXPECT_EQ(notes[0].rfind("velodyne.yaml:2: FAST-LIO key 'lid_topic' skipped", 0), 0U) << notes[0];
}

TEST(OdometryConfigFile, EveryEngineKeyIsAcceptedFlatOrInASection) {
  std::string flat;
  std::string nested = "sextant:\n";
  for (const std::string& key : OdometryOptionKeys()) {
    const std::string value = key == "extrinsic_T" ? "[0.1, 0.2, 0.3]"
                              : key == "extrinsic_R" ? "[1, 0, 0, 0, 1, 0, 0, 0, 1]"
                              : key == "map_type"    ? "ivox"
                              : key == "extrinsic_est_en" || key == "lidar_only" || key == "adaptive_voxel" ||
                                        key == "range_image_filter" || key == "stability_weighting" ||
                                        key == "degeneracy_remap"
                                    ? "true"
                              : key == "overlap_map_insert" ? "false"
                                                          : "7";
    flat += key + ": " + value + "\n";
    nested += "  " + key + ": " + value + "\n";
  }
  for (const std::string& text : {flat, nested}) {
    OdometryConfig c;
    std::vector<std::string> notes;
    const Status st = ApplyOdometryConfigText(text, "all.yaml", &c, &notes);
    ASSERT_TRUE(st.ok()) << st.ToString();
    EXPECT_TRUE(notes.empty());
    EXPECT_EQ(c.max_iteration, 7);
    EXPECT_EQ(c.filter_size_surf, 7.0);
    EXPECT_EQ(c.map_type, "ivox");
    EXPECT_FALSE(c.overlap_map_insert);
    EXPECT_EQ(c.extrinsic_T[2], 0.3);
    EXPECT_TRUE(c.extrinsic_est_en);
  }
}

TEST(OdometryConfigFile, UnknownKeysAreReportedWithTheirLines) {
  OdometryConfig c;
  std::vector<std::string> notes;
  const Status st = ApplyOdometryConfigText("mapping:\n  filter_size_surf: 0.3\n  filter_size_sruf: 0.2\n"
                                            "max_iter: 3\n",
                                            "mine.yaml", &c, &notes);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(st.message().find("mine.yaml:3: unknown key 'filter_size_sruf'"), std::string::npos) << st.message();
  EXPECT_NE(st.message().find("mine.yaml:4: unknown key 'max_iter'"), std::string::npos) << st.message();
}

TEST(OdometryConfigFile, BadValuesNameFileLineAndKey) {
  OdometryConfig c;
  std::vector<std::string> notes;
  const Status st = ApplyOdometryConfigText("# header\nmax_iteration: 2.5\n", "v.yaml", &c, &notes);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("v.yaml:2"), std::string::npos) << st.message();
  EXPECT_NE(st.message().find("max_iteration"), std::string::npos) << st.message();
  const Status list = ApplyOdometryConfigText("extrinsic_T: [1, 2]\n", "v.yaml", &c, &notes);
  EXPECT_NE(list.message().find("v.yaml:1"), std::string::npos) << list.message();
}

TEST(YamlSubset, RefusesWhatItDoesNotSupportWithTheLine) {
  const std::pair<const char*, const char*> cases[] = {
      {"a:\n  - 1\n  - 2\n", "x.yaml:2: block lists"},
      {"a:\n  b:\n    c: 1\n", "x.yaml:2: nesting deeper"},
      {"a: {b: 1}\n", "x.yaml:1: flow maps"},
      {"a: [1, 2\nb: 3\n", "x.yaml:1: list not closed"},
      {"a:\n\tb: 1\n", "x.yaml:2: tab"},
      {"  b: 1\n", "x.yaml:1: indented key"},
      {"a:\n  b: 1\n   c: 2\n", "x.yaml:3: inconsistent indentation"},
      {"just words\n", "x.yaml:1: expected 'key: value'"},
      {"a: \"open\n", "x.yaml:1: unterminated"},
  };
  for (const auto& [text, expected] : cases) {
    const Result<std::vector<YamlEntry>> r = ParseYamlSubset(text, "x.yaml");
    ASSERT_FALSE(r) << text;
    EXPECT_NE(r.status().message().find(expected), std::string::npos) << r.status().message();
  }
}

TEST(YamlSubset, ReadsScalarsQuotesCommentsAndSections) {
  const Result<std::vector<YamlEntry>> r = ParseYamlSubset(
      "---\ntop: 1\nsec:\n  q: \"a # not a comment\"  # a comment\n  s: 'x'\n  l: [a, 'b c', 3]\nafter: yes\n",
      "y.yaml");
  ASSERT_TRUE(r) << r.status().ToString();
  ASSERT_EQ(r->size(), 5U);
  EXPECT_EQ((*r)[0].key, "top");
  EXPECT_EQ((*r)[0].section, "");
  EXPECT_EQ((*r)[1].section, "sec");
  EXPECT_EQ((*r)[1].value, "a # not a comment");
  EXPECT_EQ((*r)[2].value, "x");
  EXPECT_TRUE((*r)[3].is_list);
  EXPECT_EQ((*r)[3].value, "a,b c,3");
  EXPECT_EQ((*r)[3].line, 6);
  EXPECT_EQ((*r)[4].section, "");
}

TEST(OdometrySetting, KeyEqualsValueWithListsEitherWay) {
  OdometryConfig c;
  ASSERT_TRUE(ApplyOdometrySetting("filter_size_map=0.25", &c).ok());
  EXPECT_EQ(c.filter_size_map, 0.25);
  ASSERT_TRUE(ApplyOdometrySetting("extrinsic_T=[0.5, 0, 0]", &c).ok());
  EXPECT_EQ(c.extrinsic_T[0], 0.5);
  ASSERT_TRUE(ApplyOdometrySetting("extrinsic_T=1,2,3", &c).ok());
  EXPECT_EQ(c.extrinsic_T[2], 3.0);
  const Status missing = ApplyOdometrySetting("filter_size_map", &c);
  EXPECT_NE(missing.message().find("KEY=VALUE"), std::string::npos);
  const Status unknown = ApplyOdometrySetting("nope=1", &c);
  EXPECT_EQ(unknown.code(), StatusCode::kNotFound);
  EXPECT_NE(unknown.message().find("nope"), std::string::npos);
}

}  // namespace
}  // namespace sextant::tools
