// Velodyne models and per-laser calibration: built-in defaults for the models whose angles are
// fixed, and loaders for VeloView/Velodyne XML databases and ROS/nebula-style YAML files.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sextant/status.hpp"

namespace sextant::drivers {

/// The Velodyne sensor families the decoder knows. Thread-safety: a plain value.
enum class VelodyneModel : std::uint8_t {
  kUnknown = 0,  ///< not yet known (auto-detection pending) or not a Velodyne packet
  kVlp16,        ///< VLP-16 / Puck LITE (product id 0x22, early firmware 0x21)
  kPuckHiRes,    ///< Puck Hi-Res (0x24)
  kVlp32ab,      ///< VLP-32A/B (0x23)
  kVlp32c,       ///< VLP-32C (0x28)
  kHdl32e,       ///< HDL-32E (0x21)
  kHdl64eS2,     ///< HDL-64E S2 (no product id; upper/lower blocks)
  kHdl64eS3,     ///< HDL-64E S3 (no product id; upper/lower blocks)
  kVls128,       ///< VLS-128 / Alpha Prime (0xA1; 4 banks)
};

/// "VLP-16", "HDL-32E", ... ("unknown" for kUnknown). Never null.
const char* VelodyneModelName(VelodyneModel model) noexcept;

/// Parses a model name as printed by VelodyneModelName, case-insensitively, also accepting
/// short forms ("vlp16", "hdl32", "vlp32c", "hdl64s2", "vls128", "alpha-prime", "hires").
/// kUnknown when the name is not recognised.
VelodyneModel ParseVelodyneModel(std::string_view name) noexcept;

/// Number of lasers of a model (16, 32, 64 or 128; 0 for kUnknown).
int VelodyneLaserCount(VelodyneModel model) noexcept;

/// The corrections of one laser. Angles in degrees, lengths in metres, as in the XML database
/// (the YAML's radians are converted on load). Thread-safety: a plain value.
struct VelodyneLaserCalibration {
  double rot_correction_deg = 0.0;     ///< azimuth offset δ (subtracted from the azimuth)
  double vert_correction_deg = 0.0;    ///< elevation ω
  double dist_correction_m = 0.0;      ///< added to the measured distance
  double dist_correction_x_m = 0.0;    ///< HDL-64E near-range correction at 2.4 m, lateral
  double dist_correction_y_m = 0.0;    ///< HDL-64E near-range correction at 1.93 m, forward
  double vert_offset_m = 0.0;          ///< vertical offset of the laser's origin
  double horiz_offset_m = 0.0;         ///< horizontal offset of the laser's origin
  double focal_distance_m = 0.0;       ///< HDL-64E intensity focal distance
  double focal_slope = 0.0;            ///< HDL-64E intensity focal slope
  std::uint8_t min_intensity = 0;      ///< HDL-64E intensity range low end
  std::uint8_t max_intensity = 255;    ///< HDL-64E intensity range high end
};

/// A sensor's calibration: one entry per laser id (firing channel). Thread-safety: a plain value.
struct VelodyneCalibration {
  std::vector<VelodyneLaserCalibration> lasers;  ///< indexed by laser id
  double distance_resolution_m = 0.0;  ///< metres per distance count; 0 = the model's default
  std::string source;                  ///< where it came from ("built-in VLP-16", a file path)
};

/// The built-in calibration of a model whose angles are fixed by design (VLP-16, Puck Hi-Res,
/// HDL-32E, VLP-32C, VLS-128). Lengths are zero: the origin is the lasers' common optical centre.
/// kNotFound for models that need a per-unit file (HDL-64E, VLP-32A/B).
Result<VelodyneCalibration> DefaultVelodyneCalibration(VelodyneModel model);

/// Parses a VeloView/Velodyne boost-serialization XML database (the `points_` items; `distLSB_`
/// is in centimetres). Errors name the element and its laser index.
Result<VelodyneCalibration> ParseVeloViewXmlCalibration(std::string_view text);

/// Parses a ROS velodyne_pointcloud / nebula YAML calibration (`lasers:` list of flow maps with
/// laser_id, rot_correction, vert_correction (radians), dist_correction, ... (metres);
/// `distance_resolution` when present). Errors give the line number.
Result<VelodyneCalibration> ParseYamlCalibration(std::string_view text);

/// Reads `path` and parses it as XML (starts with '<') or YAML; the Status names the file.
Result<VelodyneCalibration> LoadVelodyneCalibration(const std::string& path);

}  // namespace sextant::drivers
