// sextant_live_*: option errors name the field, the start rules (no source, port in use, once),
// and stop/poll/stats before and after start. The trajectory through a live run is checked from
// C in tests/e2e/capi_live.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "capi_handles.hpp"

namespace sextant::testing {
namespace {

using LivePtr = std::unique_ptr<sextant_live, CDeleter<sextant_live, sextant_live_destroy>>;

LivePtr Create(const sextant_live_options& options, sextant_status expected) {
  sextant_live* raw = reinterpret_cast<sextant_live*>(1);
  EXPECT_EQ(sextant_live_create(&options, nullptr, &raw), expected) << LastError();
  if (expected != SEXTANT_OK) {
    EXPECT_EQ(raw, nullptr);
  }
  return LivePtr(expected == SEXTANT_OK ? raw : nullptr);
}

TEST(CApiLive, BadOptionsAreNamed) {
  const char* bad_udp[] = {"127.0.0.1:70000"};
  sextant_live_options o;
  sextant_live_options_init(&o);
  o.udp = bad_udp;
  o.udp_count = 1;
  Create(o, SEXTANT_INVALID_ARGUMENT);
  EXPECT_NE(LastError().find("udp[0]"), std::string::npos) << LastError();

  const char* bad_imu[] = {"udp:"};
  sextant_live_options_init(&o);
  o.imu = bad_imu;
  o.imu_count = 1;
  Create(o, SEXTANT_INVALID_ARGUMENT);
  EXPECT_NE(LastError().find("imu[0]"), std::string::npos) << LastError();

  sextant_live_options_init(&o);
  o.udp_count = 2;  // udp NULL
  Create(o, SEXTANT_INVALID_ARGUMENT);
  sextant_live_options_init(&o);
  o.max_queued_scans = 0;
  Create(o, SEXTANT_INVALID_ARGUMENT);
  EXPECT_NE(LastError().find("max_queued_scans"), std::string::npos) << LastError();
  sextant_live_options_init(&o);
  o.size = 8;
  Create(o, SEXTANT_INVALID_ARGUMENT);
  EXPECT_NE(LastError().find("size"), std::string::npos) << LastError();
  EXPECT_EQ(sextant_live_create(nullptr, nullptr, nullptr), SEXTANT_INVALID_ARGUMENT);
}

TEST(CApiLive, StartRulesAndTheLifeCycle) {
  sextant_live_options o;
  sextant_live_options_init(&o);
  LivePtr none = Create(o, SEXTANT_OK);  // NULL options would be the same defaults
  EXPECT_EQ(sextant_live_start(none.get()), SEXTANT_INVALID_ARGUMENT);
  EXPECT_NE(LastError().find("no source"), std::string::npos) << LastError();

  const char* udp[] = {"127.0.0.1:0"};
  o.udp = udp;
  o.udp_count = 1;
  LivePtr first = Create(o, SEXTANT_OK);
  uint16_t port = 0;
  EXPECT_EQ(sextant_live_port(first.get(), 0, &port), SEXTANT_BUSY);  // not started
  size_t count = 7;
  ASSERT_EQ(sextant_live_counters(first.get(), 0, nullptr, 0, &count), SEXTANT_OK);
  EXPECT_EQ(count, 0u);
  ASSERT_EQ(sextant_live_start(first.get()), SEXTANT_OK) << LastError();
  ASSERT_EQ(sextant_live_port(first.get(), 0, &port), SEXTANT_OK);
  ASSERT_NE(port, 0);
  ASSERT_EQ(sextant_live_counters(first.get(), 0, nullptr, 0, &count), SEXTANT_OK);
  EXPECT_GT(count, 0u);

  // The same port again: refused as busy.
  const std::string taken = "127.0.0.1:" + std::to_string(port);
  const char* same[] = {taken.c_str()};
  o.udp = same;
  LivePtr second = Create(o, SEXTANT_OK);
  EXPECT_EQ(sextant_live_start(second.get()), SEXTANT_BUSY) << LastError();

  size_t delivered = 9;
  EXPECT_EQ(sextant_live_poll(first.get(), 0, nullptr, nullptr, &delivered), SEXTANT_TIMEOUT);
  EXPECT_EQ(delivered, 0u);
  ASSERT_EQ(sextant_live_stop(first.get()), SEXTANT_OK);
  ASSERT_EQ(sextant_live_stop(first.get()), SEXTANT_OK);  // idempotent
  sextant_status st = SEXTANT_TIMEOUT;
  for (int i = 0; i < 100 && st != SEXTANT_END_OF_STREAM; ++i) st = sextant_live_poll(first.get(), 100, nullptr, nullptr, nullptr);
  EXPECT_EQ(st, SEXTANT_END_OF_STREAM);
  EXPECT_EQ(sextant_live_start(first.get()), SEXTANT_BUSY);  // starts once

  sextant_live_stats stats{};
  EXPECT_EQ(sextant_live_stats_get(first.get(), &stats), SEXTANT_INVALID_ARGUMENT);  // size unset
  stats.size = sizeof stats;
  ASSERT_EQ(sextant_live_stats_get(first.get(), &stats), SEXTANT_OK);
  EXPECT_EQ(stats.scans + stats.scan_poses + stats.imu_samples, 0u);
  EXPECT_EQ(stats.scan_latency_p99_ms, 0.0);
  sextant_odometry_counters counters{};
  counters.size = sizeof counters;
  ASSERT_EQ(sextant_live_odometry_counters(first.get(), &counters), SEXTANT_OK);
  EXPECT_EQ(counters.scans, 0u);

  EXPECT_EQ(sextant_live_poll(nullptr, 0, nullptr, nullptr, nullptr), SEXTANT_INVALID_ARGUMENT);
  EXPECT_EQ(sextant_live_stop(nullptr), SEXTANT_INVALID_ARGUMENT);
  sextant_live_destroy(nullptr);
}

}  // namespace
}  // namespace sextant::testing
