// Map speed and memory. Run (Release build):
//   build/rel/tests/bench/map/sextant_map_bench --benchmark_filter=Demo
// All counters are process CPU time (ms_per_round, *_ms, *_us_per_scan).
// Workload 1 is ikd-Tree's own demo workload; workload 2 a LIO workload on decoded scans of the real
// HDL-32E and VLS-128 captures (synthetic ring scans when ../shared is missing). BM_Knn* time the
// ikd-Tree's 5-NN alone on fixed trees (time per query: the inverted rate "per_query", CPU time).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "map/ikd_tree.hpp"
#include "map/ivox_map.hpp"
#include "map/map_geometry.hpp"
#include "sextant/drivers/pcap_reader.hpp"
#include "sextant/drivers/velodyne.hpp"
#include "sextant/drivers/velodyne_scan.hpp"

namespace sextant::map {
namespace {

// Phase timers read the process CPU clock (this thread plus the rebuild worker): on the shared,
// loaded machine wall time mostly measures waiting for a core.
struct Clock {
  using duration = std::chrono::nanoseconds;
  static std::chrono::nanoseconds now() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return std::chrono::seconds(ts.tv_sec) + std::chrono::nanoseconds(ts.tv_nsec);
  }
};
double Ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

std::unique_ptr<PointMap> MakeMap(int kind) {
  if (kind == 0) return std::make_unique<IkdTree>();
  return std::make_unique<IVoxMap>();
}

float Uniform(std::mt19937_64& rng, float lo, float hi) {
  const double u = static_cast<double>(rng() >> 11U) * (1.0 / 9007199254740992.0);
  return static_cast<float>(static_cast<double>(lo) + u * static_cast<double>(hi - lo));
}
MapPoint UniformPoint(std::mt19937_64& rng) {
  return {Uniform(rng, -5, 5), Uniform(rng, -5, 5), Uniform(rng, -5, 5)};
}

// ---------------------------------------------------------------- workload 1

void BM_IkdDemoWorkload(benchmark::State& state) {
  const int kind = static_cast<int>(state.range(0));
  double insert_ms = 0, delete_ms = 0, box_ms = 0, search_ms = 0, total_ms = 0;
  std::size_t final_points = 0, final_stored = 0, bytes = 0, rounds_run = 0;
  for (auto _ : state) {
    std::mt19937_64 rng(42);
    std::unique_ptr<PointMap> map = MakeMap(kind);
    std::vector<MapPoint> inserted(20000);
    for (MapPoint& p : inserted) p = UniformPoint(rng);
    map->Insert(inserted.data(), inserted.size());
    std::vector<MapPoint> batch(200);
    std::vector<Neighbor> out;
    const auto start = Clock::now();
    for (int round = 1; round <= 1000; ++round) {
      for (MapPoint& p : batch) p = UniformPoint(rng);
      auto t0 = Clock::now();
      map->Insert(batch.data(), batch.size());
      auto t1 = Clock::now();
      inserted.insert(inserted.end(), batch.begin(), batch.end());
      for (int i = 0; i < 100; ++i) {
        const MapPoint& victim = inserted[rng() % inserted.size()];
        map->DeletePoints(&victim, 1);
      }
      auto t2 = Clock::now();
      if (round % 500 == 0) {
        for (int b = 0; b < 4; ++b) {
          const MapPoint c = UniformPoint(rng);
          map->DeleteBox({c, {c.x + 1.5F, c.y + 1.5F, c.z + 1.5F}});
        }
      }
      auto t3 = Clock::now();
      for (int q = 0; q < 200; ++q) {
        map->Knn(UniformPoint(rng), 5, std::numeric_limits<float>::infinity(), out);
        benchmark::DoNotOptimize(out.data());
      }
      auto t4 = Clock::now();
      insert_ms += Ms(t1 - t0);
      delete_ms += Ms(t2 - t1);
      box_ms += Ms(t3 - t2);
      search_ms += Ms(t4 - t3);
      ++rounds_run;
    }
    total_ms += Ms(Clock::now() - start);
    map->Sync();
    final_points = map->ValidSize();
    final_stored = map->StoredSize();
    bytes = map->MemoryUsage();
  }
  state.counters["stored"] = static_cast<double>(final_stored);
  state.counters["bytes_per_stored"] = static_cast<double>(bytes) / static_cast<double>(final_stored);
  const double r = static_cast<double>(rounds_run);
  state.counters["ms_per_round"] = total_ms / r;
  state.counters["insert200_ms"] = insert_ms / r;
  state.counters["delete100_ms"] = delete_ms / r;
  state.counters["boxdel_ms"] = box_ms / r;
  state.counters["knn200_ms"] = search_ms / r;
  state.counters["points"] = static_cast<double>(final_points);
  state.counters["bytes_per_point"] = static_cast<double>(bytes) / static_cast<double>(final_points);
}
BENCHMARK(BM_IkdDemoWorkload)->Arg(0)->Arg(1)->ArgNames({"ivox"})->Iterations(1)->Unit(benchmark::kMillisecond);

// ---------------------------------------------------------------- workload 2

using ScanList = std::vector<std::vector<MapPoint>>;

ScanList LoadVelodyneScans(const std::string& path, std::size_t max_scans) {
  ScanList scans;
  auto reader = drivers::PcapReader::Open(path);
  if (!reader) return scans;
  auto decoder = drivers::VelodyneDecoder::Create({});
  if (!decoder) return scans;
  drivers::VelodyneScanAssembler assembler;
  drivers::Packet packet;
  std::vector<drivers::VelodynePoint> points;
  std::vector<drivers::VelodyneScan> done;
  while ((*reader)->Next(&packet).ok() && scans.size() < max_scans) {
    points.clear();
    decoder->Decode(packet.payload.data(), packet.payload.size(), packet.time, &points);
    assembler.Add(points, &done);
    for (const auto& s : done) {
      std::vector<MapPoint> v;
      for (const auto& p : s.points) {
        if (p.distance_m > 0.5F) v.push_back({p.x, p.y, p.z});
      }
      if (v.size() > 1000) scans.push_back(std::move(v));
    }
    done.clear();
  }
  assembler.Flush(&done);
  for (const auto& s : done) {
    std::vector<MapPoint> v;
    for (const auto& p : s.points) {
      if (p.distance_m > 0.5F) v.push_back({p.x, p.y, p.z});
    }
    if (v.size() > 1000) scans.push_back(std::move(v));
  }
  return scans;
}

// Ring-pattern scan of a ground plane, walls and boxes: used only when the captures are absent.
ScanList SyntheticScans() {
  ScanList scans(1);
  for (int ring = 0; ring < 32; ++ring) {
    const double elev = (-30.0 + ring * 1.33) * M_PI / 180.0;
    for (int a = 0; a < 1800; ++a) {
      const double az = a * 0.2 * M_PI / 180.0;
      const double dx = std::cos(elev) * std::cos(az), dy = std::cos(elev) * std::sin(az);
      const double dz = std::sin(elev);
      double t = 60.0;
      if (dz < 0) t = std::min(t, -1.8 / dz);
      if (std::abs(dx) > 1e-6) t = std::min(t, 20.0 / std::abs(dx));
      if (std::abs(dy) > 1e-6) t = std::min(t, 15.0 / std::abs(dy));
      scans[0].push_back({static_cast<float>(t * dx), static_cast<float>(t * dy),
                          static_cast<float>(t * dz)});
    }
  }
  return scans;
}

// Slowly moving pose: 0.4 m and 0.5 degree of yaw per scan.
std::vector<MapPoint> Transform(const std::vector<MapPoint>& scan, int i, MapPoint* origin) {
  const double yaw = 0.5 * i * M_PI / 180.0, c = std::cos(yaw), s = std::sin(yaw);
  const double tx = 0.4 * i, ty = 0.1 * i;
  *origin = {static_cast<float>(tx), static_cast<float>(ty), 0.0F};
  std::vector<MapPoint> out(scan.size());
  for (std::size_t k = 0; k < scan.size(); ++k) {
    const MapPoint& p = scan[k];
    out[k] = {static_cast<float>(c * p.x - s * p.y + tx), static_cast<float>(s * p.x + c * p.y + ty), p.z};
  }
  return out;
}

// The engine's scan downsampling (first point per 0.5 m cube), on the benchmark side.
std::vector<MapPoint> VoxelDownsample(const std::vector<MapPoint>& in, float res) {
  std::vector<std::pair<CubeKey, std::size_t>> keyed;
  for (std::size_t i = 0; i < in.size(); ++i) keyed.push_back({CubeOf(in[i], res), i});
  std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) {
    return a.first == b.first ? a.second < b.second : a.first < b.first;
  });
  std::vector<MapPoint> out;
  for (std::size_t i = 0; i < keyed.size(); ++i) {
    if (i == 0 || !(keyed[i].first == keyed[i - 1].first)) out.push_back(in[keyed[i].second]);
  }
  return out;
}

void DeleteOutsideCube(PointMap& map, const MapPoint& c, float half) {
  constexpr float far = 1e6F;
  const MapPoint lo{c.x - half, c.y - half, c.z - half}, hi{c.x + half, c.y + half, c.z + half};
  map.DeleteBox({{-far, -far, -far}, {std::nextafter(lo.x, -far), far, far}});
  map.DeleteBox({{std::nextafter(hi.x, far), -far, -far}, {far, far, far}});
  map.DeleteBox({{-far, -far, -far}, {far, std::nextafter(lo.y, -far), far}});
  map.DeleteBox({{-far, std::nextafter(hi.y, far), -far}, {far, far, far}});
}

// The ikd-Tree's node slots held per live node at the end (free-listed slots waiting for a
// compaction): what separates bytes_per_stored from the node size.
void CountPool(const PointMap& map, benchmark::State& state) {
  const auto* ikd = dynamic_cast<const IkdTree*>(&map);
  if (ikd == nullptr) return;
  const IkdTree::PoolStats pool = ikd->Pool();
  state.counters["held_per_live"] = static_cast<double>(pool.held_nodes) / static_cast<double>(pool.live_nodes);
  state.counters["other_bytes"] = static_cast<double>(map.MemoryUsage() - pool.held_nodes * sizeof(IkdNode));
}

void RunLio(benchmark::State& state, const ScanList& raw, int kind) {
  if (raw.empty()) {
    state.SkipWithError("no scans");
    return;
  }
  const int kScans = 60;
  double ins = 0, srch = 0, del = 0;
  std::size_t queries = 0, points = 0, stored = 0, bytes = 0, found = 0;
  for (auto _ : state) {
    std::unique_ptr<PointMap> map = MakeMap(kind);
    std::vector<Neighbor> out;
    MapPoint origin;
    for (int i = 0; i < kScans; ++i) {
      const auto world = Transform(raw[static_cast<std::size_t>(i) % raw.size()], i, &origin);
      auto t0 = Clock::now();
      map->InsertDownsampled(world.data(), world.size(), 0.5F);
      auto t1 = Clock::now();
      MapPoint next_origin;
      const auto next = VoxelDownsample(
          Transform(raw[static_cast<std::size_t>(i + 1) % raw.size()], i + 1, &next_origin), 0.5F);
      auto t2 = Clock::now();
      for (const MapPoint& q : next) {
        map->Knn(q, 5, 5.0F, out);
        found += out.size();
      }
      auto t3 = Clock::now();
      DeleteOutsideCube(*map, origin, 50.0F);  // the 100 m local cube follows the pose
      auto t4 = Clock::now();
      ins += Ms(t1 - t0);
      srch += Ms(t3 - t2);
      del += Ms(t4 - t3);
      queries += next.size();
    }
    map->Sync();
    points = map->ValidSize();
    stored = map->StoredSize();
    bytes = map->MemoryUsage();
    CountPool(*map, state);
  }
  state.counters["stored"] = static_cast<double>(stored);
  state.counters["bytes_per_stored"] = static_cast<double>(bytes) / static_cast<double>(stored);
  const double n = static_cast<double>(state.iterations()) * kScans;
  state.counters["insert_us_per_scan"] = 1000.0 * ins / n;
  state.counters["knn_us_per_scan"] = 1000.0 * srch / n;
  state.counters["delete_us_per_scan"] = 1000.0 * del / n;
  state.counters["queries_per_scan"] = static_cast<double>(queries) / n;
  state.counters["nbrs_per_query"] = static_cast<double>(found) / static_cast<double>(queries);
  state.counters["points"] = static_cast<double>(points);
  state.counters["bytes_per_point"] = static_cast<double>(bytes) / static_cast<double>(points);
}

const ScanList& Hdl32() {
  static const ScanList s = LoadVelodyneScans(
      std::string(SEXTANT_SHARED_DIR) + "/data/velodyne/hdl32e_strongest_veloview_monterey-first-100-packets.pcap", 20);
  return s;
}
const ScanList& Vls128() {
  static const ScanList s = LoadVelodyneScans(
      std::string(SEXTANT_SHARED_DIR) + "/data/velodyne/vls128_strongest_nebula_from_rosbag.pcap", 20);
  return s;
}
const ScanList& Synthetic() {
  static const ScanList s = SyntheticScans();
  return s;
}

void BM_LioHdl32e(benchmark::State& state) {
  state.counters["scans_decoded"] = static_cast<double>(Hdl32().size());
  RunLio(state, Hdl32(), static_cast<int>(state.range(0)));
}
void BM_LioVls128(benchmark::State& state) {
  state.counters["scans_decoded"] = static_cast<double>(Vls128().size());
  RunLio(state, Vls128(), static_cast<int>(state.range(0)));
}
void BM_LioSynthetic(benchmark::State& state) { RunLio(state, Synthetic(), static_cast<int>(state.range(0))); }
BENCHMARK(BM_LioHdl32e)->Arg(0)->Arg(1)->ArgNames({"ivox"})->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LioVls128)->Arg(0)->Arg(1)->ArgNames({"ivox"})->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LioSynthetic)->Arg(0)->Arg(1)->ArgNames({"ivox"})->Iterations(1)->Unit(benchmark::kMillisecond);

// ---------------------------------------------------------------- kNN alone

// The query benchmarks' trees rebuild inline: their shape, and so the instruction count of a
// query, is then the same in every run (parallel rebuilds make it depend on the worker's timing).
IkdTreeConfig InlineRebuilds() {
  IkdTreeConfig config;
  config.rebuild_mode = RebuildMode::kInline;
  return config;
}

// The demo workload's final tree (the same operations and random draws as BM_IkdDemoWorkload).
const IkdTree& DemoTree() {
  static const std::unique_ptr<IkdTree> tree = [] {
    std::mt19937_64 rng(42);
    auto map = std::make_unique<IkdTree>(InlineRebuilds());
    std::vector<MapPoint> inserted(20000);
    for (MapPoint& p : inserted) p = UniformPoint(rng);
    map->Insert(inserted.data(), inserted.size());
    std::vector<MapPoint> batch(200);
    for (int round = 1; round <= 1000; ++round) {
      for (MapPoint& p : batch) p = UniformPoint(rng);
      map->Insert(batch.data(), batch.size());
      inserted.insert(inserted.end(), batch.begin(), batch.end());
      for (int i = 0; i < 100; ++i) map->DeletePoints(&inserted[rng() % inserted.size()], 1);
      if (round % 500 == 0) {
        for (int b = 0; b < 4; ++b) {
          const MapPoint c = UniformPoint(rng);
          map->DeleteBox({c, {c.x + 1.5F, c.y + 1.5F, c.z + 1.5F}});
        }
      }
      for (int q = 0; q < 200; ++q) UniformPoint(rng);  // the demo's query draws
    }
    map->Sync();
    return map;
  }();
  return *tree;
}

void RunQueries(benchmark::State& state, const IkdTree& tree, const std::vector<MapPoint>& queries,
                float max_dist) {
  std::vector<Neighbor> out;
  std::size_t found = 0;
  for (auto _ : state) {
    for (const MapPoint& q : queries) {
      tree.Knn(q, 5, max_dist, out);
      found += out.size();
    }
    benchmark::DoNotOptimize(found);
  }
  state.counters["per_query"] = benchmark::Counter(static_cast<double>(queries.size()),
                                                   benchmark::Counter::kIsIterationInvariantRate |
                                                       benchmark::Counter::kInvert);
  state.counters["nbrs_per_query"] =
      static_cast<double>(found) / static_cast<double>(queries.size() * state.iterations());
}

// 5-NN without a distance limit at uniform random points of the demo's ~146k-point tree.
void BM_KnnDemoTree(benchmark::State& state) {
  std::mt19937_64 rng(7);
  std::vector<MapPoint> queries(4096);
  for (MapPoint& q : queries) q = UniformPoint(rng);
  RunQueries(state, DemoTree(), queries, std::numeric_limits<float>::infinity());
}
BENCHMARK(BM_KnnDemoTree)->Unit(benchmark::kMicrosecond);

// The LIO workload's tree after 60 HDL-32E scans, queried (5-NN, max 5 m) with the next scan the
// way the engine does: its points thinned to one per 0.5 m cube, kept in firing order. (Visiting
// them in a Morton order of 1 m cells instead was tried for the matcher: fewer L1 misses, more L2
// misses, slower.)
struct LioQuerySet {
  std::unique_ptr<IkdTree> tree;
  std::vector<MapPoint> queries;  // world points, firing order
};
const LioQuerySet& LioQueries() {
  static const LioQuerySet set = [] {
    LioQuerySet s;
    s.tree = std::make_unique<IkdTree>(InlineRebuilds());
    const ScanList& raw = Hdl32().empty() ? Synthetic() : Hdl32();
    constexpr int kScans = 60;
    MapPoint origin;
    for (int i = 0; i < kScans; ++i) {
      const auto world = Transform(raw[static_cast<std::size_t>(i) % raw.size()], i, &origin);
      s.tree->InsertDownsampled(world.data(), world.size(), 0.5F);
      DeleteOutsideCube(*s.tree, origin, 50.0F);
    }
    s.tree->Sync();
    const std::vector<MapPoint>& scan = raw[static_cast<std::size_t>(kScans) % raw.size()];
    std::vector<CubeKey> seen;  // first point per cube, in firing order
    std::vector<MapPoint> thinned;
    for (const MapPoint& p : scan) {
      const CubeKey key = CubeOf(p, 0.5F);
      const auto at = std::lower_bound(seen.begin(), seen.end(), key);
      if (at != seen.end() && *at == key) continue;
      seen.insert(at, key);
      thinned.push_back(p);
    }
    s.queries = Transform(thinned, kScans, &origin);
    return s;
  }();
  return set;
}

void BM_KnnLioScan(benchmark::State& state) {
  const LioQuerySet& set = LioQueries();
  RunQueries(state, *set.tree, set.queries, 5.0F);
  state.counters["queries"] = static_cast<double>(set.queries.size());
}
BENCHMARK(BM_KnnLioScan)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sextant::map

BENCHMARK_MAIN();
