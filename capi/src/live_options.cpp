// sextant_live_options_init and the conversion of the caller's options (one place for defaults).
#include "live_options.hpp"

#include <cstdlib>
#include <string>

#include "capture_options.hpp"
#include "checks.hpp"
#include "sextant/version.hpp"

namespace drv = sextant::drivers;

namespace sextant::capi {

constexpr std::uint32_t kDefaultBufferMb = 64;  // per UDP port, as `sextant run --live`

namespace {

std::string Where(const char* field, std::size_t i) {
  return std::string("sextant_live_options.") + field + "[" + std::to_string(i) + "]";
}

// "[ADDR:]PORT" as a UDP source (port 0: any free port).
Status ParseEndpoint(const std::string& text, const std::string& where, std::uint32_t buffer_mb,
                     drv::LiveUdpSource* out) {
  const std::size_t colon = text.rfind(':');
  const std::string port_text = colon == std::string::npos ? text : text.substr(colon + 1);
  if (colon != std::string::npos) out->bind_address = text.substr(0, colon);
  char* end = nullptr;
  const long port = std::strtol(port_text.c_str(), &end, 10);
  if (port_text.empty() || *end != '\0' || port < 0 || port > 65535 || out->bind_address.empty()) {
    return Status(StatusCode::kInvalidArgument, where + " '" + text + "': expected [ADDR:]PORT (port 0-65535)");
  }
  out->port = static_cast<std::uint16_t>(port);
  out->receive_buffer_bytes = static_cast<int>(buffer_mb) << 20;
  return Status::Ok();
}

// The strings of `udp` and `imu` into the pipeline's UDP ports and IMU devices.
Status Sources(const sextant_live_options& c, drv::LivePipelineOptions* o) {
  if ((c.udp == nullptr && c.udp_count != 0) || (c.imu == nullptr && c.imu_count != 0)) {
    return Status(StatusCode::kInvalidArgument, "sextant_live_options: udp or imu is NULL with a non-zero count");
  }
  for (std::size_t i = 0; i < c.udp_count; ++i) {
    if (Status s = NotNull(c.udp[i], "sextant_live_options", Where("udp", i).c_str()); !s.ok()) return s;
    drv::LiveUdpSource u;
    if (Status s = ParseEndpoint(c.udp[i], Where("udp", i), c.receive_buffer_mb, &u); !s.ok()) return s;
    o->udp.push_back(u);
  }
  for (std::size_t i = 0; i < c.imu_count; ++i) {
    if (Status s = NotNull(c.imu[i], "sextant_live_options", Where("imu", i).c_str()); !s.ok()) return s;
    const std::string spec = c.imu[i];
    if (spec.rfind("udp:", 0) != 0) {
      o->imu_sources.push_back(spec);
      continue;
    }
    drv::LiveUdpSource u;
    u.imu_records = true;
    if (Status s = ParseEndpoint(spec.substr(4), Where("imu", i), c.receive_buffer_mb, &u); !s.ok()) return s;
    o->udp.push_back(u);
  }
  return Status::Ok();
}

// What a recording made live needs so that an offline run on it decodes it the same way.
drv::MetadataRecord RecordingMetadata(const drv::LivePipelineOptions& o) {
  drv::MetadataRecord m;
  m.software_version = std::string("sextant ") + kVersionString;
  m.units = "SI; angles rad; time ns since Unix epoch";
  for (const drv::LiveUdpSource& u : o.udp) {
    if (!u.imu_records) m.sensors.push_back({"udp:" + u.bind_address + ":" + std::to_string(u.port), o.decode.sensor_model});
  }
  if (!o.interface.empty()) m.sensors.push_back({"interface:" + o.interface, o.decode.sensor_model});
  const bool device = o.decode.time_source == drv::CaptureTimeSource::kDevice;
  m.key_values.emplace_back("lidar.time_source", device ? "device" : "capture");
  bool has_imu = !o.imu_sources.empty();
  for (const drv::LiveUdpSource& u : o.udp) has_imu = has_imu || u.imu_records;
  if (has_imu) m.key_values.emplace_back("imu0.source", "record");
  m.key_values.emplace_back("live.recorded_by", "sextant C ABI (sextant_live)");
  return m;
}

}  // namespace

Status LiveOptionsFrom(const sextant_live_options* c, Logger logger, drv::LivePipelineOptions* o) {
  sextant_live_options defaults;
  sextant_live_options_init(&defaults);
  if (c != nullptr) {
    if (Status s = SizeAtLeast(c->size, sizeof(sextant_live_options), "sextant_live_create", "options"); !s.ok()) return s;
  }
  const sextant_live_options& v = c != nullptr ? *c : defaults;
  if (v.max_queued_scans == 0 || v.max_queued_imu == 0 || v.receive_buffer_mb == 0 || v.receive_buffer_mb > 2047 ||
      v.lidar_timeout_ns <= 0 || v.imu_timeout_ns <= 0) {
    return Status(StatusCode::kInvalidArgument,
                  "sextant_live_options: max_queued_scans, max_queued_imu, lidar_timeout_ns and imu_timeout_ns "
                  "must be > 0 and receive_buffer_mb 1-2047");
  }
  if (Status s = CaptureOptionsFrom(v.decode, &o->decode); !s.ok()) return s;
  if (o->decode.time_source == drv::CaptureTimeSource::kAuto) o->decode.time_source = drv::CaptureTimeSource::kCapture;
  if (Status s = Sources(v, o); !s.ok()) return s;
  if (v.interface != nullptr) o->interface = v.interface;
  if (v.filter != nullptr) o->filter = v.filter;
  if (v.record_path != nullptr) o->record_path = v.record_path;
  o->record_metadata = RecordingMetadata(*o);
  o->max_queued_scans = v.max_queued_scans;
  o->max_queued_imu = v.max_queued_imu;
  o->lidar_timeout_ns = v.lidar_timeout_ns;
  o->imu_timeout_ns = v.imu_timeout_ns;
  o->logger = std::move(logger);
  return Status::Ok();
}

}  // namespace sextant::capi

extern "C" SEXTANT_API void sextant_live_options_init(sextant_live_options* options) {
  if (options == nullptr) return;
  *options = sextant_live_options{};
  options->size = sizeof *options;
  const drv::LivePipelineOptions d;
  options->max_queued_scans = static_cast<std::uint32_t>(d.max_queued_scans);
  options->max_queued_imu = static_cast<std::uint32_t>(d.max_queued_imu);
  options->receive_buffer_mb = sextant::capi::kDefaultBufferMb;
  options->lidar_timeout_ns = d.lidar_timeout_ns;
  options->imu_timeout_ns = d.imu_timeout_ns;
}
