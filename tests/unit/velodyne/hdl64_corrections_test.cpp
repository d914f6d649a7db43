// HDL-64E S2/S3 calibration extras on spec-built packets: the two-point near-range distance
// correction and the intensity (focal) correction. Expected values are computed here, in double,
// in the manuals' Y-forward frame with absolute (not incremental) corrections, then turned into
// the ROS frame: an independent route to the same formulas.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "packet_builder.hpp"
#include "sextant/drivers/velodyne.hpp"

namespace sextant::drivers {
namespace {

using sextant::testing::VelodynePacketBuilder;

constexpr double kDeg = 0.017453292519943295;

// A plausible HDL-64E calibration: far corrections ≈ 1.4 m (as real units have), near-range
// corrections a few cm off them, offsets and focal data varying per laser.
VelodyneCalibration Calibration() {
  VelodyneCalibration c;
  c.lasers.resize(64);
  for (int i = 0; i < 64; ++i) {
    VelodyneLaserCalibration& l = c.lasers[static_cast<std::size_t>(i)];
    l.vert_correction_deg = i < 32 ? -8.0 + 0.33 * i : -24.0 + 0.5 * (i - 32);
    l.rot_correction_deg = (i % 2 == 0 ? -1 : 1) * 2.5;
    l.dist_correction_m = 1.40 + 0.004 * (i % 7);
    l.dist_correction_x_m = l.dist_correction_m + 0.030 + 0.002 * (i % 3);
    l.dist_correction_y_m = l.dist_correction_m - 0.020 + 0.003 * (i % 4);
    l.vert_offset_m = i < 32 ? 0.21 : 0.14;
    l.horiz_offset_m = i % 2 == 0 ? 0.026 : -0.026;
    l.focal_distance_m = i < 32 ? 15.0 + 0.1 * i : 8.0 + 0.05 * i;
    l.focal_slope = 0.8 + 0.02 * (i % 10);
    l.min_intensity = static_cast<std::uint8_t>(5 + i % 4);
    l.max_intensity = static_cast<std::uint8_t>(230 + i % 5);
  }
  return c;
}

std::uint16_t RawDistance(int block, int channel) {
  // 0.6 m .. ~40 m: the near range where the two-point correction matters, and beyond.
  return static_cast<std::uint16_t>(300 + 617 * ((7 * block + 5 * channel) % 32));
}

std::uint8_t RawReflectivity(int block, int channel) {
  return static_cast<std::uint8_t>((37 * block + 11 * channel) % 256);
}

// Upper/lower blocks, one column per 30°-ish so that forward and lateral axes both vary in sign.
VelodynePacketBuilder Packet() {
  VelodynePacketBuilder b;
  for (int blk = 0; blk < 12; ++blk) {
    b.Flag(blk, blk % 2 == 0 ? 0xEEFF : 0xDDFF);
    b.Azimuth(blk, static_cast<std::uint16_t>((1234 + 3100 * (blk / 2)) % 36000));
    for (int j = 0; j < 32; ++j) b.Return(blk, j, RawDistance(blk, j), RawReflectivity(blk, j));
  }
  b.Mode('H').Product(12);
  return b;
}

struct Expected {
  double x = 0.0, y = 0.0, z = 0.0;
};

// The manuals' model: distance along each axis corrected by a line through (2.4 m, dcx) resp.
// (1.93 m, dcy) and (25.04 m, dc), evaluated at that axis' |coordinate| from the far-corrected
// position; z from the forward (Y) distance. `near` = false gives the far correction alone.
Expected Model(const VelodyneLaserCalibration& l, std::uint16_t raw, double azimuth_deg, bool near) {
  const double measured = raw * 0.002;
  const double w = l.vert_correction_deg * kDeg;
  const double a = (azimuth_deg - l.rot_correction_deg) * kDeg;
  const double vo = l.vert_offset_m, h = l.horiz_offset_m;
  auto lateral = [&](double d) { return (d * std::cos(w) - vo * std::sin(w)) * std::sin(a) - h * std::cos(a); };
  auto forward = [&](double d) { return (d * std::cos(w) - vo * std::sin(w)) * std::cos(a) + h * std::sin(a); };
  const double far = measured + l.dist_correction_m;
  double dx = far, dy = far;
  if (near) {
    const double X = std::fabs(lateral(far)), Y = std::fabs(forward(far));
    const double corr_x = l.dist_correction_x_m +
                          (l.dist_correction_m - l.dist_correction_x_m) * (X - 2.4) / (25.04 - 2.4);
    const double corr_y = l.dist_correction_y_m +
                          (l.dist_correction_m - l.dist_correction_y_m) * (Y - 1.93) / (25.04 - 1.93);
    dx = measured + corr_x;
    dy = measured + corr_y;
  }
  Expected e;
  e.x = forward(dy);   // ROS x = manuals' Y
  e.y = -lateral(dx);  // ROS y = −manuals' X
  e.z = dy * std::sin(w) + vo * std::cos(w);
  return e;
}

std::vector<VelodynePoint> Decode(VelodyneDecoderOptions o, const std::vector<std::uint8_t>& pkt) {
  o.model = VelodyneModel::kHdl64eS3;
  o.time_source = VelodyneTimeSource::kCapture;
  o.interpolate_azimuth = false;  // every firing at its block azimuth: the model needs no timing
  Result<VelodyneDecoder> d = VelodyneDecoder::Create(o);
  EXPECT_TRUE(d.has_value()) << d.status().ToString();
  std::vector<VelodynePoint> out;
  d->Decode(pkt.data(), pkt.size(), 0, &out);
  return out;
}

TEST(VelodyneHdl64Corrections, NearRangeTwoPointCorrection) {
  const VelodyneCalibration cal = Calibration();
  VelodyneDecoderOptions o;
  o.calibration = cal;
  const VelodynePacketBuilder b = Packet();
  const std::vector<VelodynePoint> on = Decode(o, b.bytes());
  o.hdl64_near_range_correction = false;
  const std::vector<VelodynePoint> off = Decode(o, b.bytes());
  ASSERT_EQ(on.size(), 384U);
  ASSERT_EQ(off.size(), 384U);
  int differ_by_cm = 0;
  for (std::size_t k = 0; k < on.size(); ++k) {
    const int blk = static_cast<int>(k / 32), j = static_cast<int>(k % 32);
    const VelodyneLaserCalibration& l = cal.lasers[static_cast<std::size_t>(on[k].laser)];
    ASSERT_EQ(on[k].laser, 32 * (blk % 2) + j);
    const double az = on[k].block_azimuth / 100.0;
    const Expected want = Model(l, RawDistance(blk, j), az, true);
    EXPECT_NEAR(on[k].x, want.x, 2e-4) << k;
    EXPECT_NEAR(on[k].y, want.y, 2e-4) << k;
    EXPECT_NEAR(on[k].z, want.z, 2e-4) << k;
    const Expected plain = Model(l, RawDistance(blk, j), az, false);
    EXPECT_NEAR(off[k].x, plain.x, 2e-4) << k;
    EXPECT_NEAR(off[k].y, plain.y, 2e-4) << k;
    EXPECT_NEAR(off[k].z, plain.z, 2e-4) << k;
    // The reported distance is the far-corrected one either way (the range filter uses it).
    EXPECT_NEAR(on[k].distance_m, RawDistance(blk, j) * 0.002 + l.dist_correction_m, 1e-4);
    if (std::hypot(on[k].x - off[k].x, on[k].y - off[k].y, on[k].z - off[k].z) > 0.01) ++differ_by_cm;
  }
  EXPECT_GT(differ_by_cm, 100);  // the correction is not negligible at these ranges
}

TEST(VelodyneHdl64Corrections, LaserWithoutNearRangeValuesKeepsFarCorrection) {
  VelodyneCalibration cal = Calibration();
  for (VelodyneLaserCalibration& l : cal.lasers) l.dist_correction_x_m = l.dist_correction_y_m = 0.0;
  VelodyneDecoderOptions o;
  o.calibration = cal;
  const std::vector<VelodynePoint> pts = Decode(o, Packet().bytes());
  ASSERT_EQ(pts.size(), 384U);
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const int blk = static_cast<int>(k / 32), j = static_cast<int>(k % 32);
    const Expected want = Model(cal.lasers[pts[k].laser], RawDistance(blk, j), pts[k].block_azimuth / 100.0, false);
    EXPECT_NEAR(pts[k].x, want.x, 2e-4) << k;
    EXPECT_NEAR(pts[k].z, want.z, 2e-4) << k;
  }
}

// The manual's focal term: slope·|256(1 − F/131 m)² − 256(1 − raw/65535)²|.
double FocalTerm(const VelodyneLaserCalibration& l, std::uint16_t raw) {
  const double focal = 256.0 * std::pow(1.0 - l.focal_distance_m / 131.0, 2.0);
  return l.focal_slope * std::fabs(focal - 256.0 * std::pow(1.0 - raw / 65535.0, 2.0));
}

TEST(VelodyneHdl64Corrections, IntensityCorrectionModes) {
  const VelodyneCalibration cal = Calibration();
  const VelodynePacketBuilder b = Packet();
  VelodyneDecoderOptions o;
  o.calibration = cal;
  o.hdl64_intensity = VelodyneIntensityCorrection::kNone;
  const std::vector<VelodynePoint> none = Decode(o, b.bytes());
  o.hdl64_intensity = VelodyneIntensityCorrection::kVeloView;
  const std::vector<VelodynePoint> veloview = Decode(o, b.bytes());
  o.hdl64_intensity = VelodyneIntensityCorrection::kClamp;
  const std::vector<VelodynePoint> clamp = Decode(o, b.bytes());
  ASSERT_EQ(none.size(), 384U);
  ASSERT_EQ(veloview.size(), 384U);
  ASSERT_EQ(clamp.size(), 384U);
  int exact = 0, changed = 0;
  for (std::size_t k = 0; k < none.size(); ++k) {
    const int blk = static_cast<int>(k / 32), j = static_cast<int>(k % 32);
    const VelodyneLaserCalibration& l = cal.lasers[none[k].laser];
    const std::uint8_t raw_i = RawReflectivity(blk, j);
    EXPECT_EQ(none[k].intensity, raw_i) << k;
    const double term = FocalTerm(l, RawDistance(blk, j));
    const double scaled = std::max(0.0, (raw_i - l.min_intensity) * 255.0 / (l.max_intensity - l.min_intensity));
    const double want_vv = std::floor(std::clamp(scaled + term, 1.0, 255.0));
    const double want_cl = std::floor(std::clamp(raw_i + term, static_cast<double>(l.min_intensity), static_cast<double>(l.max_intensity)));
    // The decoder works in float: allow one count where the value sits on an integer boundary.
    EXPECT_NEAR(veloview[k].intensity, want_vv, 1.0) << k;
    EXPECT_NEAR(clamp[k].intensity, want_cl, 1.0) << k;
    exact += (veloview[k].intensity == want_vv) + (clamp[k].intensity == want_cl);
    changed += veloview[k].intensity != raw_i;
  }
  EXPECT_GE(exact, 2 * 384 - 8);
  EXPECT_GT(changed, 300);
}

TEST(VelodyneHdl64Corrections, OtherModelsIgnoreHdl64Extras) {
  // An HDL-32E calibration carrying 64E-style extras: 32E geometry and intensity stay plain.
  Result<VelodyneCalibration> def = DefaultVelodyneCalibration(VelodyneModel::kHdl32e);
  ASSERT_TRUE(def.has_value());
  VelodyneCalibration cal = *def;
  for (VelodyneLaserCalibration& l : cal.lasers) {
    l.dist_correction_x_m = 0.05;
    l.focal_slope = 2.0;
    l.min_intensity = 20;
  }
  VelodyneDecoderOptions o;
  o.model = VelodyneModel::kHdl32e;
  o.calibration = cal;
  o.interpolate_azimuth = false;
  VelodynePacketBuilder b;
  b.Product(0x21).Azimuths(0, 40).AllReturns(1500, 17);  // 3 m
  Result<VelodyneDecoder> d = VelodyneDecoder::Create(o);
  ASSERT_TRUE(d.has_value());
  std::vector<VelodynePoint> pts;
  d->Decode(b.bytes().data(), b.bytes().size(), 0, &pts);
  ASSERT_EQ(pts.size(), 384U);
  for (const VelodynePoint& p : pts) {
    EXPECT_EQ(p.intensity, 17);
    EXPECT_NEAR(std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z), 3.0, 1e-5);
  }
}

TEST(VelodyneHdl64Corrections, XmlIntensityListsAreRead) {
  const std::string xml =
      "<boost_serialization><DB><minIntensity_><count>2</count><item_version>0</item_version>"
      "<item>12</item><item>7</item></minIntensity_>"
      "<maxIntensity_><count>2</count><item_version>0</item_version><item>240</item>"
      "<item>300</item></maxIntensity_><points_>"
      "<item><px><id_>0</id_><rotCorrection_>-1.5</rotCorrection_><vertCorrection_>-7</vertCorrection_>"
      "<distCorrection_>141</distCorrection_><distCorrectionX_>144</distCorrectionX_>"
      "<distCorrectionY_>139.5</distCorrectionY_><focalDistance_>1500</focalDistance_>"
      "<focalSlope_>1.2</focalSlope_></px></item>"
      "<item><px><id_>1</id_><rotCorrection_>0</rotCorrection_><vertCorrection_>-6</vertCorrection_>"
      "</px></item></points_></DB></boost_serialization>";
  Result<VelodyneCalibration> c = ParseVeloViewXmlCalibration(xml);
  ASSERT_TRUE(c.has_value()) << c.status().ToString();
  ASSERT_EQ(c->lasers.size(), 2U);
  EXPECT_EQ(c->lasers[0].min_intensity, 12);
  EXPECT_EQ(c->lasers[0].max_intensity, 240);
  EXPECT_EQ(c->lasers[1].min_intensity, 7);
  EXPECT_EQ(c->lasers[1].max_intensity, 255);  // 300 clamped
  EXPECT_NEAR(c->lasers[0].dist_correction_x_m, 1.44, 1e-12);
  EXPECT_NEAR(c->lasers[0].dist_correction_y_m, 1.395, 1e-12);
  EXPECT_NEAR(c->lasers[0].focal_distance_m, 15.0, 1e-12);
  EXPECT_NEAR(c->lasers[0].focal_slope, 1.2, 1e-12);
}

}  // namespace
}  // namespace sextant::drivers
