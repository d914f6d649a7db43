#include "map/ikd_rebuild_worker.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sextant::map {
namespace {

// The widest extent's axis (ties: x, then y). With SSE2 the bounds of the three axes are kept in
// one register (min / max operand order as std::min / std::max: the same floats).
std::uint8_t WidestAxis(const MapEntry* first, const MapEntry* last) {
#if defined(__SSE2__)
  auto load = [](const MapPoint& p) {  // x, y, z, 0 (no read past the point)
    return _mm_movelh_ps(_mm_loadl_pi(_mm_setzero_ps(), reinterpret_cast<const __m64*>(&p.x)),
                         _mm_load_ss(&p.z));
  };
  __m128 lo = load(first->p);
  __m128 hi = lo;
  for (const MapEntry* e = first; e != last; ++e) {
    const __m128 v = load(e->p);
    lo = _mm_min_ps(v, lo);  // std::min(lo, v): v < lo ? v : lo
    hi = _mm_max_ps(v, hi);  // std::max(hi, v): hi < v ? v : hi
  }
  alignas(16) float ext[4];
  _mm_store_ps(ext, _mm_sub_ps(hi, lo));
  const float ex = ext[0];
  const float ey = ext[1];
  const float ez = ext[2];
#else
  MapPoint lo = first->p;
  MapPoint hi = first->p;
  for (const MapEntry* e = first; e != last; ++e) {
    lo = {std::min(lo.x, e->p.x), std::min(lo.y, e->p.y), std::min(lo.z, e->p.z)};
    hi = {std::max(hi.x, e->p.x), std::max(hi.y, e->p.y), std::max(hi.z, e->p.z)};
  }
  const float ex = hi.x - lo.x;
  const float ey = hi.y - lo.y;
  const float ez = hi.z - lo.z;
#endif
  if (ex >= ey && ex >= ez) return 0;
  return ey >= ez ? 1 : 2;
}

// (coordinate on Axis, id) is a total order, so which points land on each side of a split is
// fully determined, and so is the whole balanced order, whatever selection algorithm is used.
template <int Axis>
struct AxisLess {
  bool operator()(const MapEntry& l, const MapEntry& r) const {
    const float cl = Axis == 0 ? l.p.x : (Axis == 1 ? l.p.y : l.p.z);
    const float cr = Axis == 0 ? r.p.x : (Axis == 1 ? r.p.y : r.p.z);
    return cl != cr ? cl < cr : l.id < r.id;
  }
};

// Puts the (n / 2)-th of [first, first + n) in the total order at first + n / 2, the smaller ones
// before it. Two or three entries (half the calls of a small rebuild) are ordered directly.
template <int Axis>
void SelectMedian(MapEntry* first, std::size_t n) {
  const AxisLess<Axis> less;
  if (n <= 3) {
    if (less(first[1], first[0])) std::swap(first[0], first[1]);
    if (n == 3 && less(first[2], first[1])) {
      std::swap(first[1], first[2]);
      if (less(first[1], first[0])) std::swap(first[0], first[1]);
    }
    return;
  }
  std::nth_element(first, first + n / 2, first + n, less);
}

// Ranges of fewer than two entries are leaves: their axis stays 0 (BuildBalancedOrder's fill).
void BuildRange(MapEntry* base, std::uint8_t* axes, std::size_t a, std::size_t b) {
  const std::size_t mid = a + (b - a) / 2;
  const std::uint8_t axis = WidestAxis(base + a, base + b);
  if (axis == 0) {
    SelectMedian<0>(base + a, b - a);
  } else if (axis == 1) {
    SelectMedian<1>(base + a, b - a);
  } else {
    SelectMedian<2>(base + a, b - a);
  }
  axes[mid] = axis;
  if (mid - a >= 2) BuildRange(base, axes, a, mid);
  if (b - mid - 1 >= 2) BuildRange(base, axes, mid + 1, b);
}

}  // namespace

void BuildBalancedOrder(std::vector<MapEntry>& entries, std::vector<std::uint8_t>& axes) {
  axes.assign(entries.size(), 0);
  if (entries.size() >= 2) BuildRange(entries.data(), axes.data(), 0, entries.size());
}

RebuildWorker::~RebuildWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void RebuildWorker::Submit(std::shared_ptr<RebuildJob> job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = std::move(job);
  }
  if (!thread_.joinable()) thread_ = std::thread([this] { Run(); });
  cv_.notify_all();
}

void RebuildWorker::Wait(RebuildJob& job) {
  std::unique_lock<std::mutex> lock(job.mutex);
  job.finished.wait(lock, [&job] { return job.done.load(std::memory_order_acquire); });
}

void RebuildWorker::Run() {
  for (;;) {
    std::shared_ptr<RebuildJob> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [this] { return stop_ || pending_ != nullptr; });
      if (stop_) return;
      job = std::move(pending_);
      pending_.reset();
    }
    BuildBalancedOrder(job->entries, job->axes);
    {
      std::lock_guard<std::mutex> lock(job->mutex);
      job->done.store(true, std::memory_order_release);
    }
    job->finished.notify_all();
  }
}

}  // namespace sextant::map
