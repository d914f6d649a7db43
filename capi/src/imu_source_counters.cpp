#include "imu_source_counters.hpp"

namespace sextant::capi {

std::vector<sextant_counter> ImuSourceCounters(const drivers::ImuSourceStats& stats, std::uint64_t delivered,
                                               bool running) {
  const drivers::ImuParseStats& p = stats.parse;
  const drivers::ImuClockStats& c = stats.clock;
  return {
      {"samples", stats.samples},
      {"delivered", delivered},
      {"incomplete", stats.incomplete},
      {"disconnects", stats.disconnects},
      {"reconnects", stats.reconnects},
      {"hotplug_arrivals", stats.hotplug_arrivals},
      {"connected", stats.connected ? 1U : 0U},
      {"running", running ? 1U : 0U},
      {"bytes_in", p.bytes_in},
      {"bytes_skipped", p.bytes_skipped},
      {"bytes_truncated", p.bytes_truncated},
      {"frames_ok", p.frames_ok},
      {"frames_bad_checksum", p.frames_bad_checksum},
      {"frames_bad_length", p.frames_bad_length},
      {"frames_truncated", p.frames_truncated},
      {"frames_malformed", p.frames_malformed},
      {"frames_other", p.frames_other},
      {"frames_device_error", p.frames_device_error},
      {"frames_without_imu", p.frames_without_imu},
      {"fields_unknown", p.fields_unknown},
      {"fields_bad_size", p.fields_bad_size},
      {"measurements", p.measurements},
      {"measurements_discarded", p.measurements_discarded},
      {"clock_stamped_device", c.stamped_device},
      {"clock_stamped_arrival", c.stamped_arrival},
      {"clock_lost_samples", c.lost_samples},
      {"clock_counter_gaps", c.counter_gaps},
      {"clock_duplicates", c.duplicates},
      {"clock_counter_restarts", c.counter_restarts},
      {"clock_time_wraps", c.time_wraps},
      {"clock_restarts", c.clock_restarts},
      {"clock_clamped", c.clamped},
  };
}

}  // namespace sextant::capi
