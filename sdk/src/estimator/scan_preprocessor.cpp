#include "estimator/scan_preprocessor.hpp"

#include <algorithm>
#include <functional>
#include <thread>

namespace sextant::estimator {
namespace {

// Points deskewed and filed into voxel cells at a time: the block stays in cache between the two.
constexpr std::size_t kBlockPoints = 1024;

}  // namespace

ScanPreprocessor::ScanPreprocessor(const ScanPreprocessOptions& options, WorkerPool* pool)
    : options_(options), pool_(pool) {
  parts_.resize(pool_ != nullptr ? pool_->size() : 1);
  for (Part& part : parts_) part.decimator = preprocess::RingDecimator(options_.point_filter_num);
}

void ScanPreprocessor::Run(const Scan& scan, TimeNs start_time, TimeNs end_time, const std::vector<ImuKnot>& knots,
                           const NavState& state, PreprocessedScan* out) {
  const std::size_t n = scan.points.size();
  deskewer_.Prepare(start_time, end_time, knots, state);
  const std::size_t per_thread = std::max<std::size_t>(1, options_.min_points_per_thread);
  const std::size_t tasks = std::max<std::size_t>(1, std::min(parts_.size(), n / per_thread));
  for (std::size_t t = 0; t < tasks; ++t) {
    parts_[t].begin = n * t / tasks;
    parts_[t].end = n * (t + 1) / tasks;
  }
  parts_used_ = tasks;
  kept_index_.resize(n);
  deskewed_.resize(n);
  cells_.resize(n);
  winner_.assign(n, 0);
  JobState job;
  const std::function<void(std::size_t)> task = [this, &scan, &job](std::size_t) { RunTask(scan, &job); };
  if (pool_ != nullptr) {
    pool_->Run(tasks, task);
  } else {
    task(0);
  }
  if (!(options_.voxel_leaf > 0.0F)) {
    for (std::size_t t = 0; t < tasks; ++t) {
      for (std::size_t i = parts_[t].begin; i < parts_[t].begin + parts_[t].kept; ++i) {
        winner_[i] = cells_[i].key != preprocess::kNoVoxel ? 1 : 0;
      }
    }
  }
  Gather(out);
}

// One pool task: ranges claimed one after another until none is left, then (once every range is
// done) voxel parts the same way. Which thread takes which range or part never changes a bit of
// the result, and a thread waits only for ranges that running threads hold: the caller takes the
// ranges of a worker that starts late (or never claims a task: WorkerPool hands unstarted tasks
// to whichever thread is free), and one pool job (one wake-up of the workers) covers both steps.
void ScanPreprocessor::RunTask(const Scan& scan, JobState* job) {
  for (std::size_t r = job->next_range.fetch_add(1); r < parts_used_; r = job->next_range.fetch_add(1)) {
    try {
      SelectAndDeskew(scan, &parts_[r]);
    } catch (...) {
      job->failed.store(true);
      job->ranges_done.fetch_add(1, std::memory_order_release);
      throw;
    }
    job->ranges_done.fetch_add(1, std::memory_order_release);
  }
  // Every range is claimed; the cells of all of them must be written before any voxel part reads them.
  while (job->ranges_done.load(std::memory_order_acquire) < parts_used_) std::this_thread::yield();
  if (!(options_.voxel_leaf > 0.0F) || job->failed.load()) return;
  for (std::size_t p = job->next_part.fetch_add(1); p < parts_used_; p = job->next_part.fetch_add(1)) FilterVoxels(p);
}

// Points per ring before the part's range, so that its decimator continues the scan's strides.
void ScanPreprocessor::CountRingsBefore(const Scan& scan, Part* part) const {
  std::vector<std::uint32_t>& counts = part->ring_counts;
  std::fill(counts.begin(), counts.end(), 0U);
  for (std::size_t i = 0; i < part->begin; ++i) {
    const std::uint16_t ring = scan.points[i].ring;
    if (ring >= counts.size()) counts.resize(static_cast<std::size_t>(ring) + 1, 0U);
    ++counts[ring];
  }
}

// The blind / range cut and the decimation of the part's range (the kept scan indices go to
// kept_index_ from the range's start), then their deskew and voxel cells, block by block.
void ScanPreprocessor::SelectAndDeskew(const Scan& scan, Part* part) {
  if (options_.point_filter_num > 1) CountRingsBefore(scan, part);
  part->decimator.StartScanAfter(part->ring_counts);
  const double blind2 = options_.blind * options_.blind;
  const double max2 = options_.max_range * options_.max_range;
  std::uint32_t* kept = kept_index_.data() + part->begin;
  std::size_t count = 0;
  std::uint32_t blind = 0;
  for (std::size_t i = part->begin; i < part->end; ++i) {
    const Point& p = scan.points[i];
    // Blind points count in their ring's stride, so the kept ones stay evenly spaced in angle.
    const bool skip = !part->decimator.Keep(p.ring);
    if (!WithinRange(p, blind2, max2)) {
      ++blind;
      continue;
    }
    if (!skip) kept[count++] = static_cast<std::uint32_t>(i);
  }
  part->kept = count;
  part->blind = blind;
  const float leaf = options_.voxel_leaf;
  for (std::size_t b = 0; b < count; b += kBlockPoints) {
    const std::size_t m = std::min(kBlockPoints, count - b);
    Eigen::Vector3f* deskewed = deskewed_.data() + part->begin + b;
    deskewer_.DeskewSelected(scan.points, kept + b, m, deskewed);
    preprocess::VoxelCell* cells = cells_.data() + part->begin + b;
    for (std::size_t k = 0; k < m; ++k) {
      cells[k] = leaf > 0.0F ? preprocess::VoxelCellOf(deskewed[k], leaf)
                             : preprocess::VoxelCell{deskewed[k].allFinite() ? 0 : preprocess::kNoVoxel, 0.0F};
    }
  }
}

// Part t's voxels among the kept points of every range, in range order; marks their winners.
void ScanPreprocessor::FilterVoxels(std::size_t part_number) {
  preprocess::VoxelFilter& filter = parts_[part_number].voxels;
  filter.Start();
  for (std::size_t t = 0; t < parts_used_; ++t) {
    const Part& range = parts_[t];
    filter.OfferCells(cells_, range.begin, range.begin + range.kept, part_number, parts_used_);
  }
  filter.MarkWinners(&winner_);
}

// The winners of every range in scan order (branch-free: each kept point is written, and the
// output position moves on only past a winner).
void ScanPreprocessor::Gather(PreprocessedScan* out) const {
  std::size_t kept = 0;
  out->blind = 0;
  for (std::size_t t = 0; t < parts_used_; ++t) {
    kept += parts_[t].kept;
    out->blind += parts_[t].blind;
  }
  out->points.resize(kept);
  out->source.resize(kept);
  std::size_t j = 0;
  for (std::size_t t = 0; t < parts_used_; ++t) {
    const Part& part = parts_[t];
    for (std::size_t i = part.begin; i < part.begin + part.kept; ++i) {
      out->points[j] = deskewed_[i];
      out->source[j] = kept_index_[i];
      j += winner_[i];
    }
  }
  out->points.resize(j);
  out->source.resize(j);
}

}  // namespace sextant::estimator
