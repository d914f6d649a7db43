// sextant_capture_*: CaptureSource behind one handle; events as caller-owned scans or samples.
#include <memory>
#include <string>
#include <vector>

#include "capture_options.hpp"
#include "capture_counters.hpp"
#include "checks.hpp"
#include "handles.hpp"
#include "last_error.hpp"

namespace drv = sextant::drivers;
using sextant::Status;
using sextant::StatusCode;
using sextant::capi::Guarded;
using sextant::capi::NotNull;

struct sextant_capture {
  std::unique_ptr<drv::CaptureSource> source;
  drv::CaptureEvent event;  ///< reused between calls
};

namespace sextant::capi {

Status CaptureOptionsFrom(const sextant_capture_options* c, drv::CaptureSourceOptions* options) {
  if (c == nullptr) return Status::Ok();
  if (Status s = SizeAtLeast(c->size, sizeof(sextant_capture_options), "sextant_capture_options", "options"); !s.ok()) {
    return s;
  }
  if (c->sensor_model != nullptr) options->sensor_model = c->sensor_model;
  if (c->calibration_path != nullptr) options->calibration_path = c->calibration_path;
  if (c->lidar_stream != nullptr) options->lidar_stream = c->lidar_stream;
  if (c->time_source < 0 || c->time_source > 2) {
    return Status(StatusCode::kInvalidArgument, "sextant_capture_options: time_source " + std::to_string(c->time_source) +
                                                    " is not 0 (auto), 1 (capture) or 2 (device)");
  }
  options->time_source = static_cast<drv::CaptureTimeSource>(c->time_source);
  options->lidar_only = c->lidar_only != 0;
  options->imu_stream_id = c->imu_stream_id;
  return Status::Ok();
}

}  // namespace sextant::capi

namespace {

const char* LidarName(drv::CaptureLidarKind kind) {
  switch (kind) {
    case drv::CaptureLidarKind::kVelodyne: return "velodyne";
    case drv::CaptureLidarKind::kLivox: return "livox";
    case drv::CaptureLidarKind::kNone: break;
  }
  return "none";
}


}  // namespace

extern "C" {

SEXTANT_API void sextant_capture_options_init(sextant_capture_options* options) {
  if (options == nullptr) return;
  *options = sextant_capture_options{};
  options->size = sizeof(sextant_capture_options);
}

SEXTANT_API sextant_status sextant_capture_open(const char* path, const sextant_capture_options* options,
                                                sextant_capture** capture) {
  if (capture != nullptr) *capture = nullptr;
  return Guarded([&] {
    if (Status s = NotNull(path, "sextant_capture_open", "path"); !s.ok()) return s;
    if (Status s = NotNull(capture, "sextant_capture_open", "capture"); !s.ok()) return s;
    drv::CaptureSourceOptions cxx;
    if (Status s = sextant::capi::CaptureOptionsFrom(options, &cxx); !s.ok()) return s;
    sextant::Result<std::unique_ptr<drv::CaptureSource>> opened = drv::CaptureSource::Open(path, std::move(cxx));
    if (!opened) return opened.status();
    auto created = std::make_unique<sextant_capture>();
    created->source = std::move(*opened);
    *capture = created.release();
    return Status::Ok();
  });
}

SEXTANT_API void sextant_capture_destroy(sextant_capture* capture) { delete capture; }

SEXTANT_API sextant_status sextant_capture_next(sextant_capture* capture, sextant_capture_event* event) {
  return Guarded([&] {
    if (Status s = NotNull(capture, "sextant_capture_next", "capture"); !s.ok()) return s;
    if (Status s = NotNull(event, "sextant_capture_next", "event"); !s.ok()) return s;
    if (Status s = sextant::capi::SizeAtLeast(event->size, sizeof(sextant_capture_event), "sextant_capture_next", "event");
        !s.ok()) {
      return s;
    }
    if (Status s = capture->source->Next(&capture->event); !s.ok()) return s;
    sextant_capture_event value{};
    value.packet_index = capture->event.packet_index;
    if (capture->event.kind == drv::CaptureEvent::Kind::kScan) {
      value.kind = SEXTANT_EVENT_SCAN;
      value.scan = sextant::capi::NewScan(std::move(capture->event.scan));
    } else {
      value.kind = SEXTANT_EVENT_IMU;
      value.imu = sextant::capi::ToC(capture->event.imu);
    }
    sextant::capi::FillSized(value, event);
    return Status::Ok();
  });
}

SEXTANT_API sextant_status sextant_capture_get_info(sextant_capture* capture, sextant_capture_info* info) {
  return Guarded([&] {
    if (Status s = NotNull(capture, "sextant_capture_get_info", "capture"); !s.ok()) return s;
    if (Status s = NotNull(info, "sextant_capture_get_info", "info"); !s.ok()) return s;
    if (Status s = sextant::capi::SizeAtLeast(info->size, sizeof(sextant_capture_info), "sextant_capture_get_info", "info");
        !s.ok()) {
      return s;
    }
    const drv::CaptureInfo& i = capture->source->info();
    sextant_capture_info value{};
    value.path = i.path.c_str();
    value.lidar = LidarName(i.lidar);
    value.lidar_model = i.lidar_model.c_str();
    value.lidar_stream = i.lidar_stream.c_str();
    value.imu = drv::CaptureImuSourceName(i.imu);
    value.time_source = drv::CaptureTimeSourceName(i.time_source);
    value.has_metadata = i.has_metadata ? 1 : 0;
    value.setting_count = i.odometry_settings.size();
    sextant::capi::FillSized(value, info);
    return Status::Ok();
  });
}

SEXTANT_API sextant_status sextant_capture_setting(const sextant_capture* capture, size_t index, const char** key,
                                                   const char** value) {
  return Guarded([&] {
    if (Status s = NotNull(capture, "sextant_capture_setting", "capture"); !s.ok()) return s;
    if (Status s = NotNull(key, "sextant_capture_setting", "key"); !s.ok()) return s;
    if (Status s = NotNull(value, "sextant_capture_setting", "value"); !s.ok()) return s;
    const auto& settings = capture->source->info().odometry_settings;
    if (index >= settings.size()) {
      return Status(StatusCode::kInvalidArgument, "sextant_capture_setting: index " + std::to_string(index) +
                                                      " is not below the setting count " + std::to_string(settings.size()));
    }
    *key = settings[index].first.c_str();
    *value = settings[index].second.c_str();
    return Status::Ok();
  });
}

SEXTANT_API sextant_status sextant_capture_counters(const sextant_capture* capture, int discards_only,
                                                    sextant_counter* counters, size_t capacity, size_t* count) {
  return Guarded([&] {
    if (Status s = NotNull(capture, "sextant_capture_counters", "capture"); !s.ok()) return s;
    if (Status s = NotNull(count, "sextant_capture_counters", "count"); !s.ok()) return s;
    const std::vector<drv::CaptureCounter> all =
        discards_only != 0 ? capture->source->Discards() : capture->source->Counters();
    return sextant::capi::CopyCounters(all, "sextant_capture_counters", counters, capacity, count);
  });
}

}  // extern "C"
