// Decode throughput per model on the real captures, and scan assembly cost.
// Run: build/velodyne/tests/bench/velodyne/sextant_velodyne_bench
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "sextant/drivers/pcap_reader.hpp"
#include "sextant/drivers/velodyne.hpp"
#include "sextant/drivers/velodyne_calibration.hpp"
#include "sextant/drivers/velodyne_scan.hpp"
#include "sextant/point.hpp"

namespace {

using sextant::drivers::VelodyneDecoder;
using sextant::drivers::VelodyneDecoderOptions;
using sextant::drivers::VelodynePoint;

struct Capture {
  std::vector<std::vector<std::uint8_t>> payloads;
  std::vector<sextant::TimeNs> times;
};

Capture Load(const std::string& name) {
  Capture c;
  auto reader = sextant::drivers::PcapReader::Open(std::string(SEXTANT_SHARED_DIR) + "/data/velodyne/" + name);
  if (!reader) return c;
  sextant::drivers::Packet p;
  while ((*reader)->Next(&p).ok()) {
    if (p.destination.port != 2368) continue;
    c.payloads.push_back(p.payload);
    c.times.push_back(p.time);
  }
  return c;
}

VelodyneDecoderOptions Options(const char* calibration) {
  VelodyneDecoderOptions o;
  if (calibration != nullptr) {
    auto cal = sextant::drivers::LoadVelodyneCalibration(std::string(SEXTANT_SHARED_DIR) +
                                                         "/data/velodyne/reference/" + calibration);
    if (cal) o.calibration = *cal;
  }
  return o;
}

void BM_Decode(benchmark::State& state, const char* file, const char* calibration) {
  const Capture c = Load(file);
  if (c.payloads.empty()) {
    state.SkipWithError("capture not found (../shared missing?)");
    return;
  }
  auto decoder = VelodyneDecoder::Create(Options(calibration));
  std::vector<VelodynePoint> points;
  points.reserve(400);
  std::uint64_t total = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < c.payloads.size(); ++i) {
      points.clear();
      decoder->Decode(c.payloads[i].data(), c.payloads[i].size(), c.times[i], &points);
      total += points.size();
      benchmark::DoNotOptimize(points.data());
    }
  }
  state.counters["points/s"] = benchmark::Counter(static_cast<double>(total), benchmark::Counter::kIsRate);
  state.counters["packets/s"] = benchmark::Counter(
      static_cast<double>(c.payloads.size()) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}

void BM_DecodeAndAssemble(benchmark::State& state, const char* file, const char* calibration) {
  const Capture c = Load(file);
  if (c.payloads.empty()) {
    state.SkipWithError("capture not found (../shared missing?)");
    return;
  }
  auto decoder = VelodyneDecoder::Create(Options(calibration));
  std::vector<VelodynePoint> points;
  points.reserve(400);
  // One assembler for the whole run, its scans handed back: the steady state of a live stream
  // (the capture replays in a loop; the azimuth wraps as in one long recording).
  sextant::drivers::VelodyneScanAssembler assembler;
  std::vector<sextant::drivers::VelodyneScan> scans;
  sextant::Scan engine_scan;
  std::uint64_t total = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < c.payloads.size(); ++i) {
      points.clear();
      decoder->Decode(c.payloads[i].data(), c.payloads[i].size(), c.times[i], &points);
      total += points.size();
      assembler.Add(points, &scans);
      for (auto& s : scans) {
        sextant::drivers::ToScan(s, &engine_scan);
        benchmark::DoNotOptimize(engine_scan.points.data());
        assembler.Recycle(std::move(s));
      }
      scans.clear();
    }
  }
  state.counters["points/s"] = benchmark::Counter(static_cast<double>(total), benchmark::Counter::kIsRate);
}

// The same without handing scans back (a consumer that keeps or frees them; ToScan by value,
// one assembler per pass): every scan gets fresh memory. For comparison with the steady state.
void BM_DecodeAndAssembleNoRecycle(benchmark::State& state, const char* file, const char* calibration) {
  const Capture c = Load(file);
  if (c.payloads.empty()) {
    state.SkipWithError("capture not found (../shared missing?)");
    return;
  }
  auto decoder = VelodyneDecoder::Create(Options(calibration));
  std::vector<VelodynePoint> points;
  points.reserve(400);
  std::uint64_t total = 0;
  for (auto _ : state) {
    sextant::drivers::VelodyneScanAssembler assembler;
    std::vector<sextant::drivers::VelodyneScan> scans;
    for (std::size_t i = 0; i < c.payloads.size(); ++i) {
      points.clear();
      decoder->Decode(c.payloads[i].data(), c.payloads[i].size(), c.times[i], &points);
      total += points.size();
      assembler.Add(points, &scans);
      for (const auto& s : scans) benchmark::DoNotOptimize(sextant::drivers::ToScan(s).points.data());
      scans.clear();
    }
  }
  state.counters["points/s"] = benchmark::Counter(static_cast<double>(total), benchmark::Counter::kIsRate);
}

// Scan assembly alone (points decoded beforehand), including ToScan, in the steady state.
void BM_Assemble(benchmark::State& state, const char* file, const char* calibration) {
  const Capture c = Load(file);
  if (c.payloads.empty()) {
    state.SkipWithError("capture not found (../shared missing?)");
    return;
  }
  auto decoder = VelodyneDecoder::Create(Options(calibration));
  std::vector<std::vector<VelodynePoint>> decoded(c.payloads.size());
  for (std::size_t i = 0; i < c.payloads.size(); ++i) {
    decoder->Decode(c.payloads[i].data(), c.payloads[i].size(), c.times[i], &decoded[i]);
  }
  sextant::drivers::VelodyneScanAssembler assembler;
  std::vector<sextant::drivers::VelodyneScan> scans;
  sextant::Scan engine_scan;
  std::uint64_t total = 0;
  for (auto _ : state) {
    for (const auto& points : decoded) {
      total += points.size();
      assembler.Add(points, &scans);
      for (auto& s : scans) {
        sextant::drivers::ToScan(s, &engine_scan);
        benchmark::DoNotOptimize(engine_scan.points.data());
        assembler.Recycle(std::move(s));
      }
      scans.clear();
    }
  }
  state.counters["points/s"] = benchmark::Counter(static_cast<double>(total), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_Decode, HDL32E_monterey, "hdl32e_strongest_veloview_monterey-first-100-packets.pcap", nullptr);
BENCHMARK_CAPTURE(BM_Decode, VLP16_single, "vlp16_strongest_fw0x21_veloview_vlp-16-test-90deg-1-50-frames.pcap", nullptr);
BENCHMARK_CAPTURE(BM_Decode, VLP16_dual, "vlp16_dual_nebula_from_rosbag.pcap", nullptr);
BENCHMARK_CAPTURE(BM_Decode, VLP32C, "vlp32c_strongest_nebula_from_rosbag.pcap", "nebula_calib_VLP32.yaml");
BENCHMARK_CAPTURE(BM_Decode, VLS128, "vls128_strongest_nebula_from_rosbag.pcap", "nebula_calib_VLS128.yaml");
BENCHMARK_CAPTURE(BM_DecodeAndAssemble, HDL32E_monterey, "hdl32e_strongest_veloview_monterey-first-100-packets.pcap", nullptr);
BENCHMARK_CAPTURE(BM_DecodeAndAssemble, VLP16_single, "vlp16_strongest_fw0x21_veloview_vlp-16-test-90deg-1-50-frames.pcap", nullptr);
BENCHMARK_CAPTURE(BM_DecodeAndAssemble, VLP16_dual, "vlp16_dual_nebula_from_rosbag.pcap", nullptr);
BENCHMARK_CAPTURE(BM_DecodeAndAssemble, VLP32C, "vlp32c_strongest_nebula_from_rosbag.pcap", "nebula_calib_VLP32.yaml");
BENCHMARK_CAPTURE(BM_DecodeAndAssemble, VLS128, "vls128_strongest_nebula_from_rosbag.pcap", "nebula_calib_VLS128.yaml");
BENCHMARK_CAPTURE(BM_DecodeAndAssembleNoRecycle, HDL32E_monterey, "hdl32e_strongest_veloview_monterey-first-100-packets.pcap", nullptr);
BENCHMARK_CAPTURE(BM_DecodeAndAssembleNoRecycle, VLS128, "vls128_strongest_nebula_from_rosbag.pcap", "nebula_calib_VLS128.yaml");
BENCHMARK_CAPTURE(BM_Assemble, HDL32E_monterey, "hdl32e_strongest_veloview_monterey-first-100-packets.pcap", nullptr);
BENCHMARK_CAPTURE(BM_Assemble, VLS128, "vls128_strongest_nebula_from_rosbag.pcap", "nebula_calib_VLS128.yaml");

}  // namespace
BENCHMARK_MAIN();
