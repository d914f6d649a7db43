// The engine's scan preprocessing on its worker threads: blind and range cut, the per-ring
// point_filter_num decimation, deskew to the scan end, then the voxel filter (filter_size_surf).
// The scan is cut into fixed index ranges, as many as threads, for the selection and the deskew
// (each range's ring decimator starts where the points before the range leave it, and every
// point's deskew depends on that point alone); the voxel filter is split by voxels (VoxelPart),
// so each voxel's winner, a total order on (distance, index), is found by one table among all its
// points. The threads claim ranges, then parts, as they get free; results land by index and the
// kept points come out in scan order: the same bits for any thread count or claiming order.
#pragma once

#include <Eigen/Core>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "estimator/deskew.hpp"
#include "estimator/nav_state.hpp"
#include "estimator/worker_pool.hpp"
#include "preprocess/ring_decimator.hpp"
#include "preprocess/voxel_filter.hpp"
#include "sextant/point.hpp"

namespace sextant::estimator {

/// Settings of ScanPreprocessor; every field has its default.
struct ScanPreprocessOptions {
  double blind = 0.0;          ///< m: points nearer the sensor than this are dropped
  double max_range = 1e4;      ///< m: points farther than this are garbage, dropped with the blind ones
  std::uint32_t point_filter_num = 1;  ///< keep every N-th point of each ring (1: all)
  float voxel_leaf = 0.5F;     ///< m: voxel filter cube side (<= 0: every finite point is kept)
  /// Fewest scan points per thread: smaller scans use fewer threads (the result never depends on it).
  std::size_t min_points_per_thread = 2048;
};

/// The blind / range cut: true for a point whose squared range lies in [blind2, max2]. Blind
/// points still count in their ring's decimation stride (the caller's rule), and NaN fails.
inline bool WithinRange(const Point& p, double blind2, double max2) {
  const double x = p.x;
  const double y = p.y;
  const double z = p.z;
  const double r2 = x * x + y * y + z * z;
  return r2 >= blind2 && r2 <= max2;
}

/// What preprocessing keeps of one scan (the caller's buffers, reused scan after scan).
struct PreprocessedScan {
  std::vector<Eigen::Vector3f> points;  ///< deskewed to the scan end; the voxel winners in scan order
  std::vector<std::uint32_t> source;    ///< per point of `points`: its index in the scan
  std::uint32_t blind = 0;              ///< points dropped as nearer than blind, farther than max_range or NaN
};

/// Preprocesses scans on a WorkerPool (or one thread: no pool). Buffers settle at the largest scan.
/// Thread-safety: not thread-safe (one per engine; Run uses the pool, which runs one job at a time).
class ScanPreprocessor {
 public:
  /// `pool` (may be null: one thread) must outlive the preprocessor.
  ScanPreprocessor(const ScanPreprocessOptions& options, WorkerPool* pool);

  /// The kept points of `scan` (its times counted from `start_time`), deskewed to `end_time`
  /// through `knots` with the extrinsic of `state`, into `out` (its vectors are overwritten).
  void Run(const Scan& scan, TimeNs start_time, TimeNs end_time, const std::vector<ImuKnot>& knots,
           const NavState& state, PreprocessedScan* out);

 private:
  // One index range of the scan with its decimator and counts, and one voxel part's table (the
  // thread that claims the range, or the part, is the only one to touch them in a job).
  struct alignas(64) Part {  // cache lines of its own: threads write their parts at once
    std::size_t begin = 0;  // scan index range [begin, end)
    std::size_t end = 0;
    std::size_t kept = 0;   // points kept from the range (at kept_index_[begin..begin + kept))
    std::uint32_t blind = 0;
    preprocess::RingDecimator decimator{1};
    std::vector<std::uint32_t> ring_counts;  // points per ring before `begin`
    preprocess::VoxelFilter voxels;          // the voxels of VoxelPart == this part's number
  };
  // Claims of one Run, shared by its pool tasks.
  struct JobState {
    std::atomic<std::size_t> next_range{0};   // the next scan range to claim
    std::atomic<std::size_t> ranges_done{0};  // ranges selected, deskewed and filed into cells
    std::atomic<std::size_t> next_part{0};    // the next voxel part to claim
    std::atomic<bool> failed{false};          // a range threw: no voxel step (Run rethrows)
  };
  void RunTask(const Scan& scan, JobState* job);
  void SelectAndDeskew(const Scan& scan, Part* part);
  void CountRingsBefore(const Scan& scan, Part* part) const;
  void FilterVoxels(std::size_t part_number);
  void Gather(PreprocessedScan* out) const;

  ScanPreprocessOptions options_;
  WorkerPool* pool_;
  ScanDeskewer deskewer_;
  std::vector<Part> parts_;    // one per pool thread
  std::size_t parts_used_ = 0;  // parts of the current scan (fewer for small scans)
  // Per scan point, written at the positions of each part's range (kept points first): the scan
  // index, the deskewed point and its voxel cell of the part's kept points, and the winner flag.
  std::vector<std::uint32_t> kept_index_;
  std::vector<Eigen::Vector3f> deskewed_;
  std::vector<preprocess::VoxelCell> cells_;
  std::vector<std::uint8_t> winner_;
};

}  // namespace sextant::estimator
