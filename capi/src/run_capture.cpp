// sextant_run_capture: a capture end to end through the engine, one callback per result.
#include <memory>
#include <string>

#include "capture_options.hpp"
#include "checks.hpp"
#include "handles.hpp"
#include "last_error.hpp"
#include "odometry_result.hpp"

namespace drv = sextant::drivers;
using sextant::Status;
using sextant::capi::Guarded;
using sextant::capi::NotNull;

namespace {

// The caller's settings, with the capture metadata's filling every key the caller did not set.
Status EngineConfig(const sextant_config& config, const drv::CaptureInfo& info, sextant::OdometryConfig* out) {
  *out = config.odometry;
  for (const auto& [key, value] : info.odometry_settings) {
    if (config.set_keys.count(key) != 0) continue;
    if (Status s = sextant::SetOdometryOption(out, key, value); !s.ok()) return s.WithContext(info.path + " metadata");
  }
  return Status::Ok();
}

// Pops every ready result into the callback; false once the callback asked to stop.
bool Deliver(sextant::Odometry* engine, sextant_state_callback callback, void* user_data) {
  sextant::ScanResult r;
  while (engine->PopResult(&r)) {
    sextant_odometry_result c = sextant::capi::ResultToC(r);
    c.size = sizeof c;
    const sextant_point* points = r.deskewed.empty() ? nullptr : sextant::capi::AsC(r.deskewed.data());
    if (callback != nullptr && callback(user_data, &c, points, r.deskewed.size()) != 0) return false;
  }
  return true;
}

// Feeds every event; the engine's own rejections (out-of-order input) are counted by it.
Status Feed(drv::CaptureSource* source, sextant::Odometry* engine, sextant_state_callback callback, void* user_data) {
  drv::CaptureEvent event;
  for (;;) {
    Status s = source->Next(&event);
    if (s.code() == sextant::StatusCode::kEndOfStream) return Status::Ok();
    if (!s.ok()) return s;
    if (event.kind == drv::CaptureEvent::Kind::kImu) {
      (void)engine->AddImu(event.imu);
    } else {
      (void)engine->AddScan(event.scan);
    }
    if (!Deliver(engine, callback, user_data)) return Status::Ok();
  }
}

}  // namespace

extern "C" SEXTANT_API sextant_status sextant_run_capture(const char* path, const sextant_capture_options* capture_options,
                                                          const sextant_config* config, sextant_state_callback callback,
                                                          void* user_data, sextant_odometry_counters* counters) {
  return Guarded([&] {
    if (Status s = NotNull(path, "sextant_run_capture", "path"); !s.ok()) return s;
    if (counters != nullptr) {
      if (Status s = sextant::capi::SizeAtLeast(counters->size, SEXTANT_ODOMETRY_COUNTERS_V1_SIZE, "sextant_run_capture",
                                                "counters");
          !s.ok()) {
        return s;
      }
    }
    drv::CaptureSourceOptions options;
    if (Status s = sextant::capi::CaptureOptionsFrom(capture_options, &options); !s.ok()) return s;
    sextant::Result<std::unique_ptr<drv::CaptureSource>> source = drv::CaptureSource::Open(path, std::move(options));
    if (!source) return source.status();
    const sextant_config defaults{};
    const sextant_config& c = config != nullptr ? *config : defaults;
    sextant::OdometryConfig engine_config;
    if (Status s = EngineConfig(c, (*source)->info(), &engine_config); !s.ok()) return s;
    sextant::Result<std::unique_ptr<sextant::Odometry>> engine =
        sextant::Odometry::Create(engine_config, sextant::capi::MakeLogger(c.log));
    if (!engine) return engine.status();
    const Status fed = Feed(source->get(), engine->get(), callback, user_data);
    if (counters != nullptr) sextant::capi::FillSized(sextant::capi::CountersToC((*engine)->counters()), counters);
    return fed;
  });
}
