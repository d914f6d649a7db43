#include "common/health_csv.hpp"

#include <unistd.h>

#include <array>
#include <cmath>
#include <utility>

namespace sextant::tools {
namespace {

// Resident set size of this process in MB (10⁶ bytes) from /proc/self/statm; 0 where that file
// does not exist. A report of memory flatness over long runs, not data.
double ResidentMegabytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (f == nullptr) return 0.0;
  unsigned long long total = 0;
  unsigned long long resident = 0;
  const int n = std::fscanf(f, "%llu %llu", &total, &resident);
  std::fclose(f);
  if (n != 2) return 0.0;
  const long page = sysconf(_SC_PAGESIZE);
  return static_cast<double>(resident) * static_cast<double>(page > 0 ? page : 4096) / 1e6;
}

}  // namespace

const char* HealthCsvWriter::Header() {
  return "sequence,t,points_in,points_blind,points_used,deskewed,matches,iterations,converged,"
         "first_scan,eig0,eig1,eig2,eig3,eig4,eig5,map_points,x,y,z,qx,qy,qz,qw,vx,vy,vz,"
         "bgx,bgy,bgz,bax,bay,baz,gx,gy,gz,ext_qx,ext_qy,ext_qz,ext_qw,ext_x,ext_y,ext_z,"
         "sigma_rot_x,sigma_rot_y,sigma_rot_z,sigma_x,sigma_y,sigma_z,engine_ms,rss_mb,diverged,rejected,"
         "voxel_leaf,points_noise,points_ground,stable_matches,degenerate_position,degenerate_rotation,"
         "pos_eig0,pos_eig1,pos_eig2,pos_axis0_x,pos_axis0_y,pos_axis0_z,pos_axis1_x,pos_axis1_y,pos_axis1_z,"
         "pos_axis2_x,pos_axis2_y,pos_axis2_z,rot_eig0,rot_eig1,rot_eig2,rot_axis0_x,rot_axis0_y,rot_axis0_z,"
         "rot_axis1_x,rot_axis1_y,rot_axis1_z,rot_axis2_x,rot_axis2_y,rot_axis2_z,map_bytes";
}

Result<HealthCsvWriter> HealthCsvWriter::Open(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return Status(StatusCode::kIoError, "cannot create " + path);
  HealthCsvWriter w(f, path);
  if (std::fprintf(f, "%s\n", Header()) < 0) w.failed_ = true;
  return w;
}

HealthCsvWriter::HealthCsvWriter(HealthCsvWriter&& other) noexcept
    : file_(std::exchange(other.file_, nullptr)), path_(std::move(other.path_)), failed_(other.failed_) {}

HealthCsvWriter::~HealthCsvWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

// The robustness columns (docs/robustness.md), appended after engine_ms, then map_bytes (the
// map's own storage: RSS minus it is what the rest of the process holds); the row's newline.
bool HealthCsvWriter::WriteRobustness(const ScanResult& r) {
  bool ok = std::fprintf(file_, ",%d,%d,%.6g,%u,%u,%u,%u,%u", r.diverged ? 1 : 0, r.rejected ? 1 : 0, r.voxel_leaf, r.points_noise, r.points_ground,
                         r.stable_matches, static_cast<unsigned>(r.degenerate_position),
                         static_cast<unsigned>(r.degenerate_rotation)) >= 0;
  const auto block = [this](const std::array<double, 3>& eigenvalues, const std::array<Vec3, 3>& axes) {
    bool written = std::fprintf(file_, ",%.6g,%.6g,%.6g", eigenvalues[0], eigenvalues[1], eigenvalues[2]) >= 0;
    for (const Vec3& a : axes) written = written && std::fprintf(file_, ",%.6f,%.6f,%.6f", a.x, a.y, a.z) >= 0;
    return written;
  };
  ok = ok && block(r.position_eigenvalues, r.position_axes) && block(r.rotation_eigenvalues, r.rotation_axes);
  ok = ok && std::fprintf(file_, ",%llu", static_cast<unsigned long long>(r.map_bytes)) >= 0;
  return ok && std::fputc('\n', file_) != EOF;
}

void HealthCsvWriter::Write(const ScanResult& r, double engine_ms) {
  const State& s = r.state;
  const auto sigma = [&s](int i) {
    return std::sqrt(std::fmax(0.0, s.covariance[static_cast<std::size_t>(i * kStateDof + i)]));
  };
  const auto& e = r.information_eigenvalues;
  const int n = std::fprintf(
      file_,
      "%u,%.9f,%u,%u,%u,%zu,%u,%d,%d,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%llu,"
      "%.9f,%.9f,%.9f,%.12f,%.12f,%.12f,%.12f,%.6f,%.6f,%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,"
      "%.9g,%.9g,%.9g,%.12f,%.12f,%.12f,%.12f,%.9f,%.9f,%.9f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.3f,%.1f",
      r.sequence, NsToSeconds(s.pose.t), r.points_in, r.points_blind, r.points_used, r.deskewed.size(),
      r.matches, r.iterations, r.converged ? 1 : 0, r.first_scan ? 1 : 0, e[0], e[1], e[2], e[3], e[4],
      e[5], static_cast<unsigned long long>(r.map_points), s.pose.position.x, s.pose.position.y,
      s.pose.position.z, s.pose.rotation.x, s.pose.rotation.y, s.pose.rotation.z, s.pose.rotation.w,
      s.velocity.x, s.velocity.y, s.velocity.z, s.gyro_bias.x, s.gyro_bias.y, s.gyro_bias.z,
      s.accel_bias.x, s.accel_bias.y, s.accel_bias.z, s.gravity.x, s.gravity.y, s.gravity.z,
      s.extrinsic_rotation.x, s.extrinsic_rotation.y, s.extrinsic_rotation.z, s.extrinsic_rotation.w,
      s.extrinsic_translation.x, s.extrinsic_translation.y, s.extrinsic_translation.z, sigma(0),
      sigma(1), sigma(2), sigma(3), sigma(4), sigma(5), engine_ms, ResidentMegabytes());
  if (n < 0 || !WriteRobustness(r)) failed_ = true;
}

Status HealthCsvWriter::Close() {
  if (file_ == nullptr) return Status::Ok();
  const bool closed = std::fclose(std::exchange(file_, nullptr)) == 0;
  if (failed_ || !closed) return Status(StatusCode::kIoError, "cannot write " + path_);
  return Status::Ok();
}

}  // namespace sextant::tools
