// Scan assembly: cut on the block azimuth crossing an angle, or on absolute time boundaries.
// Points are appended in runs between cuts (one range copy per run, not per point), into buffers
// reserved from the previous scan's size or recycled by the caller.
#include <algorithm>
#include <cmath>

#include "sextant/drivers/velodyne_scan.hpp"

namespace sextant::drivers {
namespace {

// Recycled buffers kept at most: a consumer holds one or two scans at a time.
constexpr std::size_t kMaxSpareBuffers = 4;

TimeNs FloorTo(TimeNs t, TimeNs period) {
  TimeNs q = t / period;
  if (t < 0 && q * period != t) --q;
  return q * period;
}

}  // namespace

VelodyneScanAssembler::VelodyneScanAssembler(VelodyneScanOptions options) : options_(options) {
  double deg = std::fmod(options_.cut_azimuth_deg, 360.0);
  if (!std::isfinite(deg)) deg = 0.0;
  if (deg < 0.0) deg += 360.0;
  cut_raw_ = static_cast<std::uint32_t>(std::lround(deg * 100.0)) % 36000U;
  if (options_.scan_period_ns <= 0) options_.scan_period_ns = 100'000'000;
}

bool VelodyneScanAssembler::StartsNewScan(const VelodynePoint& p, std::uint32_t last_rel) const {
  if (options_.cut == VelodyneScanCut::kTime) {
    return p.time >= current_boundary_ + options_.scan_period_ns || p.time < current_boundary_;
  }
  return RelativeAzimuth(p) < last_rel;
}

std::size_t VelodyneScanAssembler::NextCut(const std::vector<VelodynePoint>& points,
                                           std::size_t from) const {
  for (std::size_t j = from; j < points.size(); ++j) {
    if (StartsNewScan(points[j], RelativeAzimuth(points[j - 1]))) return j;
  }
  return points.size();
}

void VelodyneScanAssembler::Add(const std::vector<VelodynePoint>& points,
                                std::vector<VelodyneScan>* done) {
  std::size_t i = 0;
  while (i < points.size()) {
    const VelodynePoint& first = points[i];
    if (!current_.points.empty() && has_last_ && StartsNewScan(first, last_rel_azimuth_)) {
      Emit(done);
    }
    if (current_.points.empty()) {
      if (options_.cut == VelodyneScanCut::kTime) {
        current_boundary_ = FloorTo(first.time, options_.scan_period_ns);
      }
      earliest_ = latest_ = first.time;
    }
    const std::size_t end = NextCut(points, i + 1);
    for (std::size_t j = i; j < end; ++j) {
      earliest_ = std::min(earliest_, points[j].time);
      latest_ = std::max(latest_, points[j].time);
    }
    const auto begin_it = points.begin() + static_cast<std::ptrdiff_t>(i);
    current_.points.insert(current_.points.end(), begin_it,
                           points.begin() + static_cast<std::ptrdiff_t>(end));
    last_rel_azimuth_ = RelativeAzimuth(points[end - 1]);
    has_last_ = true;
    i = end;
  }
}

void VelodyneScanAssembler::Flush(std::vector<VelodyneScan>* done) {
  if (!current_.points.empty()) Emit(done);
}

void VelodyneScanAssembler::Recycle(VelodyneScan&& scan) {
  if (spare_.size() >= kMaxSpareBuffers || scan.points.capacity() == 0) return;
  scan.points.clear();
  spare_.push_back(std::move(scan.points));
}

void VelodyneScanAssembler::Emit(std::vector<VelodyneScan>* done) {
  current_.start_time = earliest_;
  current_.end_time = latest_;
  current_.sequence = next_sequence_++;
  const std::size_t size = current_.points.size();
  done->push_back(std::move(current_));
  current_ = VelodyneScan{};
  if (!spare_.empty()) {
    current_.points = std::move(spare_.back());
    spare_.pop_back();
  }
  // The next scan is about as large: one reservation instead of a doubling series (each fresh
  // page costs a fault; copies of 10 MB scans add up). A recycled buffer usually has room.
  const std::size_t want = size + size / 8;
  if (current_.points.capacity() < want) current_.points.reserve(want);
}

void ToScan(const VelodyneScan& scan, Scan* out) {
  out->start_time = scan.start_time;
  out->end_time = scan.end_time;
  out->sequence = scan.sequence;
  out->points.resize(scan.points.size());
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    const VelodynePoint& v = scan.points[i];
    Point& p = out->points[i];
    p.x = v.x;
    p.y = v.y;
    p.z = v.z;
    p.intensity = static_cast<float>(v.intensity);
    const TimeNs dt = v.time - scan.start_time;
    p.time_offset_ns = static_cast<std::uint32_t>(std::clamp<TimeNs>(dt, 0, 0xFFFFFFFFLL));
    p.ring = v.ring;
    p.return_index = v.return_index;
    p.flags = v.flags;
  }
}

Scan ToScan(const VelodyneScan& scan) {
  Scan out;
  ToScan(scan, &out);
  return out;
}

}  // namespace sextant::drivers
