// VeloView / Velodyne db.xml (boost serialization) calibration reader. Only the elements we use
// are read; lengths in the file are centimetres.
#include <cmath>
#include <cstdlib>
#include <string>

#include "sextant/drivers/velodyne_calibration.hpp"

namespace sextant::drivers {
namespace {

// The text of <tag>...</tag> inside [begin, end), or npos-marked failure.
bool FindElement(std::string_view text, std::string_view tag, std::string_view* value) {
  const std::string open = "<" + std::string(tag) + ">";
  const std::string close = "</" + std::string(tag) + ">";
  const std::size_t a = text.find(open);
  if (a == std::string_view::npos) return false;
  const std::size_t b = text.find(close, a + open.size());
  if (b == std::string_view::npos) return false;
  *value = text.substr(a + open.size(), b - a - open.size());
  return true;
}

bool ParseNumber(std::string_view s, double* out) {
  const std::string str(s);
  char* end = nullptr;
  *out = std::strtod(str.c_str(), &end);
  return end != str.c_str() && *end == '\0';
}

Status ReadLaser(std::string_view px, std::size_t index, VelodyneLaserCalibration* laser, int* id) {
  struct Field {
    const char* tag;
    double* dst;
    double scale;
    bool required;
  };
  double id_value = -1.0;
  const Field fields[] = {
      {"id_", &id_value, 1.0, true},
      {"rotCorrection_", &laser->rot_correction_deg, 1.0, true},
      {"vertCorrection_", &laser->vert_correction_deg, 1.0, true},
      {"distCorrection_", &laser->dist_correction_m, 0.01, false},
      {"distCorrectionX_", &laser->dist_correction_x_m, 0.01, false},
      {"distCorrectionY_", &laser->dist_correction_y_m, 0.01, false},
      {"vertOffsetCorrection_", &laser->vert_offset_m, 0.01, false},
      {"horizOffsetCorrection_", &laser->horiz_offset_m, 0.01, false},
      {"focalDistance_", &laser->focal_distance_m, 0.01, false},
      {"focalSlope_", &laser->focal_slope, 1.0, false}};
  for (const Field& f : fields) {
    std::string_view v;
    if (!FindElement(px, f.tag, &v)) {
      if (!f.required) continue;
      return Status(StatusCode::kCorruptData, "laser entry " + std::to_string(index) +
                                                  ": missing <" + f.tag + ">");
    }
    double d = 0.0;
    if (!ParseNumber(v, &d)) {
      return Status(StatusCode::kCorruptData, "laser entry " + std::to_string(index) + ": <" +
                                                  f.tag + "> is not a number: '" +
                                                  std::string(v) + "'");
    }
    *f.dst = d * f.scale;
  }
  *id = static_cast<int>(id_value);
  return Status::Ok();
}

// The top-level <minIntensity_> / <maxIntensity_> lists (one <item> per laser id, HDL-64E
// intensity range) into `cal`, clamped to 0-255; absent lists leave the defaults.
void ReadIntensityList(std::string_view text, std::string_view tag, bool is_max,
                       VelodyneCalibration* cal) {
  std::string_view list;
  if (!FindElement(text, tag, &list)) return;
  std::size_t laser = 0;
  for (std::string_view rest = list; laser < cal->lasers.size(); ++laser) {
    std::string_view item;
    if (!FindElement(rest, "item", &item)) break;
    double v = 0.0;
    if (ParseNumber(item, &v)) {
      const auto u = static_cast<std::uint8_t>(std::fmin(std::fmax(v, 0.0), 255.0));
      (is_max ? cal->lasers[laser].max_intensity : cal->lasers[laser].min_intensity) = u;
    }
    rest = rest.substr(rest.find("</item>") + 7);
  }
}

}  // namespace

Result<VelodyneCalibration> ParseVeloViewXmlCalibration(std::string_view text) {
  VelodyneCalibration cal;
  std::string_view lsb;
  if (FindElement(text, "distLSB_", &lsb)) {
    double cm = 0.0;
    if (ParseNumber(lsb, &cm) && cm > 0.0) cal.distance_resolution_m = cm * 0.01;
  }
  std::size_t pos = 0;
  for (std::size_t index = 0;; ++index) {
    const std::size_t a = text.find("<px", pos);
    if (a == std::string_view::npos) break;
    const std::size_t b = text.find("</px>", a);
    if (b == std::string_view::npos) {
      return Status(StatusCode::kCorruptData, "laser entry " + std::to_string(index) +
                                                  ": <px> without </px>");
    }
    VelodyneLaserCalibration laser;
    int id = -1;
    Status s = ReadLaser(text.substr(a, b - a), index, &laser, &id);
    if (!s.ok()) return s;
    if (id < 0 || id > 255) {
      return Status(StatusCode::kCorruptData, "laser entry " + std::to_string(index) +
                                                  ": id_ " + std::to_string(id) + " out of range");
    }
    const auto uid = static_cast<std::size_t>(id);
    if (cal.lasers.size() <= uid) cal.lasers.resize(uid + 1);
    cal.lasers[uid] = laser;
    pos = b + 5;
  }
  if (cal.lasers.empty()) {
    return Status(StatusCode::kCorruptData, "no <px> laser entries in the XML calibration");
  }
  const std::size_t points = text.find("<points_");
  const std::string_view head = text.substr(0, points);  // the lists precede the laser entries
  ReadIntensityList(head, "minIntensity_", false, &cal);
  ReadIntensityList(head, "maxIntensity_", true, &cal);
  return cal;
}

}  // namespace sextant::drivers
