// sextant_odometry_*: the engine behind one handle; results copied into the caller's struct.
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "checks.hpp"
#include "odometry_result.hpp"
#include "handles.hpp"
#include "last_error.hpp"

using sextant::Status;
using sextant::StatusCode;
using sextant::capi::Guarded;
using sextant::capi::NotNull;

struct sextant_odometry {
  std::unique_ptr<sextant::Odometry> engine;
  sextant::ScanResult last;            ///< the last popped result (its points are handed out)
  mutable std::string init_reason;     ///< storage behind sextant_odometry_initialized's reason
};


static_assert(sizeof(sextant_odometry_result::covariance) == sizeof(sextant::State::covariance));

extern "C" {

SEXTANT_API sextant_status sextant_odometry_create(const sextant_config* config, sextant_odometry** odometry) {
  if (odometry != nullptr) *odometry = nullptr;
  return Guarded([&] {
    if (Status s = NotNull(odometry, "sextant_odometry_create", "odometry"); !s.ok()) return s;
    const sextant_config defaults{};
    const sextant_config& c = config != nullptr ? *config : defaults;
    sextant::Result<std::unique_ptr<sextant::Odometry>> engine =
        sextant::Odometry::Create(c.odometry, sextant::capi::MakeLogger(c.log));
    if (!engine) return engine.status();
    auto created = std::make_unique<sextant_odometry>();
    created->engine = std::move(*engine);
    *odometry = created.release();
    return Status::Ok();
  });
}

SEXTANT_API void sextant_odometry_destroy(sextant_odometry* odometry) { delete odometry; }

SEXTANT_API sextant_status sextant_odometry_push_imu(sextant_odometry* odometry, const sextant_imu_sample* sample) {
  return Guarded([&] {
    if (Status s = NotNull(odometry, "sextant_odometry_push_imu", "odometry"); !s.ok()) return s;
    if (Status s = NotNull(sample, "sextant_odometry_push_imu", "sample"); !s.ok()) return s;
    return odometry->engine->AddImu(sextant::capi::ToCxx(*sample));
  });
}

SEXTANT_API sextant_status sextant_odometry_push_scan(sextant_odometry* odometry, const sextant_scan* scan) {
  return Guarded([&] {
    if (Status s = NotNull(odometry, "sextant_odometry_push_scan", "odometry"); !s.ok()) return s;
    if (Status s = NotNull(scan, "sextant_odometry_push_scan", "scan"); !s.ok()) return s;
    return odometry->engine->AddScan(scan->scan);
  });
}

SEXTANT_API sextant_status sextant_odometry_pop_result(sextant_odometry* odometry, sextant_odometry_result* result,
                                                       int* has_result) {
  if (has_result != nullptr) *has_result = 0;
  return Guarded([&] {
    if (Status s = NotNull(odometry, "sextant_odometry_pop_result", "odometry"); !s.ok()) return s;
    if (Status s = NotNull(result, "sextant_odometry_pop_result", "result"); !s.ok()) return s;
    if (Status s = NotNull(has_result, "sextant_odometry_pop_result", "has_result"); !s.ok()) return s;
    if (Status s = sextant::capi::SizeAtLeast(result->size, SEXTANT_ODOMETRY_RESULT_V1_SIZE,
                                              "sextant_odometry_pop_result", "result");
        !s.ok()) {
      return s;
    }
    sextant::ScanResult popped;
    if (!odometry->engine->PopResult(&popped)) return Status::Ok();
    odometry->last = std::move(popped);
    sextant::capi::FillSized(sextant::capi::ResultToC(odometry->last), result);
    *has_result = 1;
    return Status::Ok();
  });
}

SEXTANT_API sextant_status sextant_odometry_deskewed_points(const sextant_odometry* odometry,
                                                            const sextant_point** points, size_t* count) {
  return Guarded([&] {
    if (Status s = NotNull(odometry, "sextant_odometry_deskewed_points", "odometry"); !s.ok()) return s;
    if (Status s = NotNull(points, "sextant_odometry_deskewed_points", "points"); !s.ok()) return s;
    if (Status s = NotNull(count, "sextant_odometry_deskewed_points", "count"); !s.ok()) return s;
    const std::vector<sextant::Point>& p = odometry->last.deskewed;
    *points = p.empty() ? nullptr : sextant::capi::AsC(p.data());
    *count = p.size();
    return Status::Ok();
  });
}

SEXTANT_API sextant_status sextant_odometry_imu_pose(const sextant_odometry* odometry, sextant_pose* pose) {
  return Guarded([&] {
    if (Status s = NotNull(odometry, "sextant_odometry_imu_pose", "odometry"); !s.ok()) return s;
    if (Status s = NotNull(pose, "sextant_odometry_imu_pose", "pose"); !s.ok()) return s;
    if (!odometry->engine->initialized()) {
      return Status(StatusCode::kNotFound, "sextant_odometry_imu_pose: not initialized yet: " +
                                               odometry->engine->initialization_status());
    }
    *pose = sextant::capi::ToC(odometry->engine->imu_rate_pose());
    return Status::Ok();
  });
}

SEXTANT_API sextant_status sextant_odometry_initialized(const sextant_odometry* odometry, int* initialized,
                                                        const char** reason) {
  return Guarded([&] {
    if (Status s = NotNull(odometry, "sextant_odometry_initialized", "odometry"); !s.ok()) return s;
    if (Status s = NotNull(initialized, "sextant_odometry_initialized", "initialized"); !s.ok()) return s;
    *initialized = odometry->engine->initialized() ? 1 : 0;
    if (reason != nullptr) {
      odometry->init_reason = odometry->engine->initialization_status();
      *reason = odometry->init_reason.c_str();
    }
    return Status::Ok();
  });
}

SEXTANT_API sextant_status sextant_odometry_get_counters(const sextant_odometry* odometry,
                                                         sextant_odometry_counters* counters) {
  return Guarded([&] {
    if (Status s = NotNull(odometry, "sextant_odometry_get_counters", "odometry"); !s.ok()) return s;
    if (Status s = NotNull(counters, "sextant_odometry_get_counters", "counters"); !s.ok()) return s;
    if (Status s = sextant::capi::SizeAtLeast(counters->size, SEXTANT_ODOMETRY_COUNTERS_V1_SIZE,
                                              "sextant_odometry_get_counters", "counters");
        !s.ok()) {
      return s;
    }
    const sextant_odometry_counters value = sextant::capi::CountersToC(odometry->engine->counters());
    sextant::capi::FillSized(value, counters);
    return Status::Ok();
  });
}

SEXTANT_API sextant_status sextant_odometry_map_points(const sextant_odometry* odometry, float* xyz,
                                                       size_t capacity, size_t* count) {
  return Guarded([&] {
    if (Status s = NotNull(odometry, "sextant_odometry_map_points", "odometry"); !s.ok()) return s;
    if (Status s = NotNull(count, "sextant_odometry_map_points", "count"); !s.ok()) return s;
    std::vector<float> points;
    odometry->engine->MapPoints(&points);
    const std::size_t n = points.size() / 3;
    *count = n;
    if (capacity == 0 && xyz == nullptr) return Status::Ok();
    if (Status s = NotNull(xyz, "sextant_odometry_map_points", "xyz"); !s.ok()) return s;
    if (capacity < n) {
      return Status(StatusCode::kInvalidArgument, "sextant_odometry_map_points: capacity " + std::to_string(capacity) +
                                                      " is below the map's " + std::to_string(n) + " points");
    }
    std::copy(points.begin(), points.end(), xyz);
    return Status::Ok();
  });
}

}  // extern "C"
