// No C++ exception crosses the C boundary, whatever throws inside: this program replaces the
// global operator new (libsextant.so's allocations resolve to it) with one that throws at the
// N-th allocation of a chosen kind, and runs each entry point once per allocation it makes.
// Every run must return a status (OUT_OF_MEMORY or INTERNAL, or OK where the failed allocation
// was optional), never terminate, and leave nothing leaked (ASan checks that at exit).
#include <gtest/gtest.h>

// GCC sees the replacement delete's free() of memory from the replacement new's malloc() and
// warns of a mismatch it cannot tell is deliberate.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

#include <cstdlib>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "capi_handles.hpp"

namespace {

enum class Throw { kBadAlloc, kRuntimeError, kInt };

// Injection state for this thread only (gtest's own allocations run with it disarmed).
thread_local long t_countdown = -1;  // allocations left before the failing one; -1 = disarmed
thread_local Throw t_kind = Throw::kBadAlloc;
thread_local bool t_inside = false;  // only allocations made inside a C call count

void MaybeFail() {
  if (t_countdown < 0 || !t_inside) return;
  if (t_countdown-- > 0) return;
  t_countdown = -1;  // fail once
  switch (t_kind) {
    case Throw::kBadAlloc: throw std::bad_alloc();
    case Throw::kRuntimeError: throw std::runtime_error("injected failure");
    case Throw::kInt: throw 42;
  }
}

}  // namespace

void* operator new(std::size_t size) {
  MaybeFail();
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace sextant::testing {
namespace {

// Runs one C call with the injection live (the test's own allocations around it never fail).
template <typename F>
sextant_status Inside(F f) {
  t_inside = true;
  const sextant_status s = f();
  t_inside = false;
  return s;
}

// Runs `call` with the n-th allocation failing, for n = 0, 1, ... until a run completes without
// reaching the failure. Returns the statuses seen for failing runs.
template <typename Call>
std::vector<sextant_status> FailEachAllocation(Throw kind, Call call) {
  std::vector<sextant_status> statuses;
  for (long n = 0; n < 10000; ++n) {
    t_kind = kind;
    t_countdown = n;
    const sextant_status s = call();
    const bool reached = t_countdown < 0;
    t_countdown = -1;
    if (!reached) return statuses;  // the call made fewer than n + 1 allocations: done
    statuses.push_back(s);
  }
  ADD_FAILURE() << "more than 10000 allocations";
  return statuses;
}

sextant_status CreateConfigAndOdometry() {
  sextant_config* config = nullptr;
  sextant_status s = Inside([&] { return sextant_config_create(&config); });
  ConfigPtr owned(config);
  if (s != SEXTANT_OK) return s;
  s = Inside([&] { return sextant_config_set(config, "extrinsic_T", "0.1,0.2,0.3"); });
  if (s != SEXTANT_OK) return s;
  sextant_odometry* odometry = nullptr;
  s = Inside([&] { return sextant_odometry_create(config, &odometry); });
  sextant_odometry_destroy(odometry);
  return s;
}

sextant_status CreateAndFeedLivox() {
  const std::vector<uint8_t> junk(40, 0);
  sextant_livox_decoder* decoder = nullptr;
  sextant_status s = Inside([&] { return sextant_livox_decoder_create("mid360", &decoder); });
  LivoxPtr owned(decoder);
  if (s != SEXTANT_OK) return s;
  return Inside([&] { return sextant_livox_decoder_feed(decoder, junk.data(), junk.size(), 1); });
}

// The map export (size query, then a refused NULL buffer) of a fresh engine.
sextant_status ExportMap() {
  sextant_odometry* odometry = nullptr;
  sextant_status s = Inside([&] { return sextant_odometry_create(nullptr, &odometry); });
  OdometryPtr owned(odometry);
  if (s != SEXTANT_OK) return s;
  size_t count = 0;
  s = Inside([&] { return sextant_odometry_map_points(odometry, nullptr, 0, &count); });
  if (s != SEXTANT_OK) return s;
  return Inside([&] { return sextant_odometry_map_points(odometry, nullptr, 5, &count); });  // INVALID_ARGUMENT
}

// Opening a live IMU that is not there (parsing the source string, the error naming the device).
sextant_status OpenMissingImu() {
  sextant_imu_source* source = nullptr;
  const sextant_status s =
      Inside([&] { return sextant_imu_source_open("serial:/nonexistent/ttyIMU?protocol=xsens", nullptr, &source); });
  sextant_imu_source_destroy(source);
  return s;
}

TEST(CApiNoExceptionEscapes, AllocationFailuresBecomeOutOfMemory) {
  for (auto call : {&CreateConfigAndOdometry, &CreateAndFeedLivox, &ExportMap, &OpenMissingImu}) {
    const std::vector<sextant_status> statuses = FailEachAllocation(Throw::kBadAlloc, call);
    ASSERT_GT(statuses.size(), 3u);  // the calls do allocate: the test reached inside
    for (size_t n = 0; n < statuses.size(); ++n) {
      EXPECT_TRUE(statuses[n] == SEXTANT_OUT_OF_MEMORY || statuses[n] == SEXTANT_OK ||
                  statuses[n] == SEXTANT_CORRUPT_DATA ||     // the junk packet's own verdict
                  statuses[n] == SEXTANT_INVALID_ARGUMENT || // the refused map buffer's
                  statuses[n] == SEXTANT_NOT_FOUND)          // the missing device's
          << "allocation " << n << ": " << sextant_status_string(statuses[n]);
    }
  }
  t_kind = Throw::kBadAlloc;
  t_countdown = 0;
  sextant_config* config = nullptr;
  EXPECT_EQ(Inside([&] { return sextant_config_create(&config); }), SEXTANT_OUT_OF_MEMORY);
  t_countdown = -1;
  EXPECT_EQ(config, nullptr);
  EXPECT_EQ(LastError(), "out of memory: an allocation failed");
}

TEST(CApiNoExceptionEscapes, OtherExceptionsBecomeInternalWithTheirMessage) {
  t_kind = Throw::kRuntimeError;
  t_countdown = 0;
  sextant_config* config = nullptr;
  EXPECT_EQ(Inside([&] { return sextant_config_create(&config); }), SEXTANT_INTERNAL);
  t_countdown = -1;
  EXPECT_EQ(LastError(), "internal: unexpected exception: injected failure");
  t_kind = Throw::kInt;
  t_countdown = 0;
  EXPECT_EQ(Inside([&] { return sextant_config_create(&config); }), SEXTANT_INTERNAL);
  t_countdown = -1;
  EXPECT_EQ(LastError(), "internal: unexpected non-standard exception");
  EXPECT_EQ(config, nullptr);
  for (Throw kind : {Throw::kRuntimeError, Throw::kInt}) {
    for (sextant_status s : FailEachAllocation(kind, &CreateConfigAndOdometry)) {
      EXPECT_TRUE(s == SEXTANT_INTERNAL || s == SEXTANT_OK) << sextant_status_string(s);
    }
  }
}

}  // namespace
}  // namespace sextant::testing
