// ikd-Tree specifics: rebuild timing never changes results, balance, memory, instances, threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <thread>
#include <vector>

#include "map/brute_force_map.hpp"
#include "map/ikd_tree.hpp"
#include "map_test_support.hpp"

namespace sextant::map {
namespace {

using testing::Rng;

std::size_t rng_index(Rng& rng, std::size_t n) { return static_cast<std::size_t>(rng() % n); }

IkdTreeConfig Mode(RebuildMode mode, std::uint32_t parallel_min = 1500) {
  IkdTreeConfig c;
  c.rebuild_mode = mode;
  c.rebuild_parallel_min = parallel_min;
  return c;
}

// One operation sequence applied to four trees whose rebuilds happen at different times (worker
// results swapped in whenever they are ready / immediately / inline / never): every query answer
// must be identical bit for bit. (Equality with brute force is the shared suite's job.)
TEST(IkdTree, RebuildTimingNeverChangesQueryResults) {
  IkdTree parallel(Mode(RebuildMode::kParallel, 300));
  IkdTree parallel_synced(Mode(RebuildMode::kParallel, 300));
  IkdTree inline_tree(Mode(RebuildMode::kInline));
  IkdTree no_rebuild(Mode(RebuildMode::kNone));
  std::vector<PointMap*> maps{&parallel, &parallel_synced, &inline_tree, &no_rebuild};
  Rng rng(2024);
  std::vector<Neighbor> want;
  std::vector<Neighbor> got;
  std::size_t queries = 0;
  for (int step = 0; step < 1200; ++step) {
    const std::uint64_t op = rng() % 10;
    if (op < 4) {
      const auto pts = testing::UniformCloud(rng, 60, 5.0F);
      for (PointMap* m : maps) m->Insert(pts.data(), pts.size());
    } else if (op < 7) {
      const auto pts = testing::StructuredCloud(rng, 80, 5.0F);
      for (PointMap* m : maps) m->InsertDownsampled(pts.data(), pts.size(), 0.25F);
    } else if (op < 8) {
      const Box box = testing::RandomBox(rng, 5.0F, 1.5F);
      for (PointMap* m : maps) m->DeleteBox(box);
    } else {
      const auto pts = testing::UniformCloud(rng, 8, 5.0F);
      std::vector<MapEntry> near;
      parallel.BoxSearch({{-5, -5, -5}, {5, 5, 5}}, near);
      std::vector<MapPoint> del;
      for (int i = 0; i < 8 && !near.empty(); ++i) del.push_back(near[rng() % near.size()].p);
      for (PointMap* m : maps) m->DeletePoints(del.data(), del.size());
    }
    parallel_synced.Sync();
    for (int i = 0; i < 6; ++i) {
      const MapPoint q = testing::UniformPoint(rng, 5.5F);
      const float max_dist = (i % 2 == 0) ? 1.0F : std::numeric_limits<float>::infinity();
      parallel.Knn(q, 5, max_dist, want);
      ++queries;
      for (std::size_t m = 1; m < maps.size(); ++m) {
        maps[m]->Knn(q, 5, max_dist, got);
        ASSERT_TRUE(testing::SameNeighbors(got, want)) << "map " << m << " step " << step;
      }
    }
  }
  EXPECT_GT(parallel.Counters().rebuilds_parallel, 0U);
  EXPECT_GT(parallel_synced.Counters().rebuilds_parallel, 0U);
  EXPECT_GT(inline_tree.Counters().rebuilds_inline, 0U);
  EXPECT_EQ(no_rebuild.Counters().rebuilds_inline + no_rebuild.Counters().rebuilds_parallel, 0U);
  for (IkdTree* t : {&parallel, &parallel_synced, &inline_tree, &no_rebuild}) {
    t->Sync();
    EXPECT_TRUE(t->CheckInvariants());
    EXPECT_EQ(t->ValidSize(), parallel.ValidSize());
  }
  std::printf("[ info ] %zu queries identical across rebuild modes; parallel rebuilds %llu\n",
              queries, static_cast<unsigned long long>(parallel.Counters().rebuilds_parallel));
}

// The integer pre-test of the balance criteria only ever answers "below" when the double test
// does: x, y near the boundary x = alpha * y, for the default alphas and random ones.
TEST(IkdTree, AlphaFilterNeverContradictsTheDoubleTest) {
  Rng rng(23);
  const float alphas[] = {0.6F, 0.5F, 0.0F, 1.0F, 0.7F, 0.99F, 1e-6F, 3.0F};
  for (int i = 0; i < 400000; ++i) {
    const float alpha = i < 8 * 1000 ? alphas[i % 8] : testing::Uniform(rng, 0.0F, 2.0F);
    const std::uint64_t filter = IkdAlphaFilter(alpha);
    const auto y = static_cast<std::uint32_t>(rng() >> (32 + rng() % 32));
    const double bound = static_cast<double>(alpha) * static_cast<double>(y);
    const double near = std::floor(bound) + static_cast<double>(static_cast<int>(rng() % 5) - 2);
    if (!(near >= 0.0 && near < 4294967296.0)) continue;
    const auto x = static_cast<std::uint32_t>(near);
    if ((std::uint64_t{x} << kIkdAlphaFilterBits) < filter * y) {
      ASSERT_LT(static_cast<double>(x), bound) << "alpha " << alpha << " x " << x << " y " << y;
    }
  }
  EXPECT_EQ(IkdAlphaFilter(-0.1F), 0U);
  EXPECT_EQ(IkdAlphaFilter(std::nanf("")), 0U);
  EXPECT_GT(IkdAlphaFilter(0.6F), 0U);  // the default alphas are filtered
}

TEST(IkdTree, BalanceCriteriaBoundTheHeight) {
  IkdTree tree(Mode(RebuildMode::kInline));
  std::vector<MapPoint> sorted;
  for (int i = 0; i < 20000; ++i) sorted.push_back({static_cast<float>(i) * 0.01F, 0.0F, 0.0F});
  for (const MapPoint& p : sorted) tree.Insert(&p, 1);  // the worst order for a plain BST
  // alpha = 0.6 bounds the height by log_{1/0.6}(n) ~ 19.4 above the unchecked small sub-trees.
  EXPECT_LE(tree.Height(), 40U);
  EXPECT_TRUE(tree.CheckInvariants());
  std::vector<Neighbor> out;
  tree.Knn({100.004F, 0.0F, 0.0F}, 2, 1.0F, out);
  ASSERT_EQ(out.size(), 2U);
  EXPECT_EQ(out[0].id, 10000U);
}

TEST(IkdTree, MemoryIsSmallAndReturnedAfterDeletesAndRebuild) {
  IkdTree empty;
  EXPECT_LT(empty.MemoryUsage(), 1024U) << "a default-constructed tree holds no buffers";
  for (RebuildMode mode : {RebuildMode::kParallel, RebuildMode::kInline}) {
    IkdTree tree(Mode(mode));
    Rng rng(5);
    const auto pts = testing::UniformCloud(rng, 60000, 5.0F);
    tree.Insert(pts.data(), pts.size());
    const std::size_t full = tree.MemoryUsage();
    const double per_point = static_cast<double>(full) / static_cast<double>(tree.ValidSize());
    EXPECT_LE(per_point, 64.0);
    const std::size_t removed = tree.DeleteBox({{-6, -6, -6}, {4, 6, 6}});  // ~90 %
    tree.Sync();
    const std::size_t after = tree.MemoryUsage();
    std::printf("[ info ] mode %d: %.1f B/point at %zu points; %zu deleted; %zu -> %zu bytes\n",
                static_cast<int>(mode), per_point, pts.size(), removed, full, after);
    EXPECT_EQ(tree.StoredSize(), tree.ValidSize()) << "deleted nodes reclaimed by the rebuild";
    EXPECT_LT(after, full / 4);
    EXPECT_TRUE(tree.CheckInvariants());
  }
}

// The demo workload's pattern in small (inserts, point-wise deletes of random stored points, box
// deletes) for long enough that rebuilds cycle many times, then a shrinking tail of deletes only
// (compactions): the memory per *valid* point (what a user stores) stays under the 64 B gate
// whenever it is sampled (48 B nodes + free and lazily deleted ones).
TEST(IkdTree, BytesPerValidPointStayBoundedUnderInsertsAndDeletes) {
  for (RebuildMode mode : {RebuildMode::kParallel, RebuildMode::kInline}) {
    IkdTree tree(Mode(mode));
    Rng rng(31);
    std::vector<MapPoint> inserted = testing::UniformCloud(rng, 20000, 5.0F);
    tree.Insert(inserted.data(), inserted.size());
    double worst = 0.0;
    for (int round = 1; round <= 300; ++round) {
      const auto batch = testing::UniformCloud(rng, 200, 5.0F);
      tree.Insert(batch.data(), batch.size());
      inserted.insert(inserted.end(), batch.begin(), batch.end());
      for (int i = 0; i < 100; ++i) tree.DeletePoints(&inserted[rng() % inserted.size()], 1);
      if (round % 100 == 0) tree.DeleteBox(testing::RandomBox(rng, 5.0F, 0.75F));
      if (round % 10 == 0) {
        tree.Sync();
        const double per_valid =
            static_cast<double>(tree.MemoryUsage()) / static_cast<double>(tree.ValidSize());
        worst = std::max(worst, per_valid);
      }
    }
    // Then the map shrinks (point deletes only): rebuilds free more slots than inserts take, and
    // compactions have to give them back. Lazily deleted nodes may now be up to alpha_delete of a
    // sub-tree, so this phase is held to the issue's own gate, per *stored* point.
    double worst_stored = 0.0;
    for (int round = 1; round <= 60; ++round) {
      for (int i = 0; i < 400; ++i) tree.DeletePoints(&inserted[rng() % inserted.size()], 1);
      tree.Sync();
      const double per_stored =
          static_cast<double>(tree.MemoryUsage()) / static_cast<double>(tree.StoredSize());
      worst_stored = std::max(worst_stored, per_stored);
    }
    std::printf("[ info ] mode %d: worst %.1f B per valid point, then shrinking %.1f B per stored "
                "point; %zu valid, %zu stored, %llu compactions\n",
                static_cast<int>(mode), worst, worst_stored, tree.ValidSize(), tree.StoredSize(),
                static_cast<unsigned long long>(tree.Counters().compactions));
    EXPECT_LE(worst, 64.0) << "issue #7: <= 64 B per stored point (here per valid point)";
    EXPECT_LE(worst_stored, 64.0) << "issue #7: <= 64 B per stored point";
    EXPECT_GT(tree.Counters().compactions, 0U) << "the run must exercise compaction";
    EXPECT_TRUE(tree.CheckInvariants());
  }
}

TEST(IkdTree, ManyInstancesWithWorkersCanBeCreatedAndDestroyed) {
  std::vector<std::unique_ptr<IkdTree>> trees;
  Rng rng(9);
  for (int i = 0; i < 24; ++i) {
    trees.push_back(std::make_unique<IkdTree>(Mode(RebuildMode::kParallel, 200)));
    const auto pts = testing::UniformCloud(rng, 2000, 5.0F);
    trees.back()->Insert(pts.data(), pts.size());
    trees.back()->DeleteBox({{-6, -6, -6}, {0, 6, 6}});  // spawns a parallel rebuild
    if (i % 3 == 0) trees.erase(trees.begin());          // destroyed while its worker may run
  }
  for (auto& t : trees) {
    t->Sync();
    EXPECT_TRUE(t->CheckInvariants());
  }
}

TEST(IkdTree, ConstQueriesRunConcurrentlyWhileTheWorkerRebuilds) {
  IkdTree tree(Mode(RebuildMode::kParallel, 500));
  Rng rng(13);
  const auto pts = testing::UniformCloud(rng, 30000, 5.0F);
  tree.Insert(pts.data(), pts.size());
  const auto queries = testing::UniformCloud(rng, 300, 5.0F);
  std::vector<std::vector<Neighbor>> want(queries.size());
  tree.DeleteBox({{-6, -6, -6}, {-1, 6, 6}});  // the worker starts on the root
  for (std::size_t i = 0; i < queries.size(); ++i) tree.Knn(queries[i], 5, 2.0F, want[i]);
  auto run = [&](bool* ok) {
    std::vector<Neighbor> out;
    for (int round = 0; round < 3; ++round) {
      for (std::size_t i = 0; i < queries.size(); ++i) {
        tree.Knn(queries[i], 5, 2.0F, out);
        if (!testing::SameNeighbors(out, want[i])) *ok = false;
      }
    }
  };
  bool ok1 = true;
  bool ok2 = true;
  std::thread t1(run, &ok1);
  std::thread t2(run, &ok2);
  t1.join();
  t2.join();
  EXPECT_TRUE(ok1 && ok2);
  tree.Sync();
  std::vector<Neighbor> out;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    tree.Knn(queries[i], 5, 2.0F, out);
    ASSERT_TRUE(testing::SameNeighbors(out, want[i]));
  }
}

TEST(IkdTree, PointDeleteRemovesEveryExactDuplicate) {
  IkdTree tree;
  const MapPoint p{1.5F, -2.0F, 0.25F};
  const MapPoint q{1.5F, -2.0F, 0.2500001F};
  const MapPoint pts[] = {p, q, p, {0, 0, 0}, p};
  tree.Insert(pts, 5);
  EXPECT_EQ(tree.DeletePoints(&p, 1), 3U);
  EXPECT_EQ(tree.ValidSize(), 2U);
  EXPECT_EQ(tree.DeletePoints(&p, 1), 0U);
  std::vector<Neighbor> out;
  tree.Knn(p, 5, 1.0F, out);
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(out[0].id, 1U);
}


// A point delete labels a whole sub-tree when all its valid points sit on the point (a built
// block of copies), and walks only the nodes whose boxes hold it: with every rebuild mode the
// counts, the answers and the attributes stay those of brute force.
TEST(IkdTree, PointDeleteOfABlockOfCopiesMatchesBruteForce) {
  for (RebuildMode mode : {RebuildMode::kNone, RebuildMode::kInline, RebuildMode::kParallel}) {
    IkdTree tree(Mode(mode));
    BruteForceMap brute;
    Rng rng(5);
    const MapPoint p{0.5F, 0.5F, 0.5F};
    std::vector<MapPoint> pts = testing::UniformCloud(rng, 500, 2.0F);
    pts.insert(pts.end(), 100, p);
    for (PointMap* m : {static_cast<PointMap*>(&tree), static_cast<PointMap*>(&brute)}) {
      m->Insert(pts.data(), pts.size());
      const auto more = std::vector<MapPoint>(7, p);
      m->Insert(more.data(), more.size());  // one at a time: copies hung off the blocks
    }
    ASSERT_EQ(tree.DeletePoints(&p, 1), 107U);
    ASSERT_EQ(brute.DeletePoints(&p, 1), 107U);
    for (int i = 0; i < 20; ++i) {
      const MapPoint victim = pts[rng() % 500];
      ASSERT_EQ(tree.DeletePoints(&victim, 1), brute.DeletePoints(&victim, 1));
    }
    tree.Sync();
    EXPECT_EQ(tree.ValidSize(), brute.ValidSize());
    EXPECT_TRUE(tree.CheckInvariants());
    EXPECT_TRUE(testing::SameKnnAtRandomPoints(tree, brute, rng, 50, 2.0F, 10.0F)) << "mode " << static_cast<int>(mode);
  }
}


// Blocks (sub-trees built in pre-order on consecutive slots) get nodes inserted since hanging off
// them ("escapes"). With rebuilds off the blocks of the first batch survive every later insert,
// box delete (labels inside blocks) and point delete: answers must stay equal to brute force.
TEST(IkdTree, BlocksWithEscapesAndLabelsMatchBruteForce) {
  for (RebuildMode mode : {RebuildMode::kNone, RebuildMode::kInline}) {
    IkdTree tree(Mode(mode));
    BruteForceMap brute;
    Rng rng(31);
    const auto base = testing::StructuredCloud(rng, 3000, 4.0F);
    tree.Insert(base.data(), base.size());
    brute.Insert(base.data(), base.size());
    std::vector<Neighbor> got;
    std::vector<Neighbor> want;
    for (int step = 0; step < 300; ++step) {
      const auto more = testing::UniformCloud(rng, 1, 4.0F);  // one at a time: escapes
      tree.Insert(more.data(), more.size());
      brute.Insert(more.data(), more.size());
      if (step % 25 == 0) {
        const Box box = testing::RandomBox(rng, 4.0F, 0.6F);
        ASSERT_EQ(tree.DeleteBox(box), brute.DeleteBox(box));
      }
      if (step % 7 == 0) {
        const MapPoint victim = base[rng() % base.size()];
        ASSERT_EQ(tree.DeletePoints(&victim, 1), brute.DeletePoints(&victim, 1));
      }
      for (int i = 0; i < 4; ++i) {
        const MapPoint q = testing::UniformPoint(rng, 4.0F);
        const std::size_t k = 1 + rng() % 8;
        tree.Knn(q, k, 1.5F, got);
        brute.Knn(q, k, 1.5F, want);
        ASSERT_TRUE(testing::SameNeighbors(got, want))
            << "mode " << static_cast<int>(mode) << " step " << step;
      }
      if (step % 50 == 0) {
        ASSERT_TRUE(tree.CheckInvariants()) << "step " << step;
      }
    }
    EXPECT_TRUE(tree.CheckInvariants());
  }
}

// A LIO map in small: a sensor drives along a street (ground and two walls), every step inserts
// a scan with 0.25 m on-tree downsampling and box-deletes what falls out of a 60 m cube behind it,
// so rebuilds, lazily deleted sub-trees, prunes and evacuations all cycle.
struct StreetDrive {
  Rng rng{77};
  float x = 0.0F;
  std::vector<MapPoint> Scan(std::size_t n) {
    std::vector<MapPoint> pts(n);
    for (MapPoint& p : pts) {
      const float px = x + testing::Uniform(rng, -20.0F, 20.0F);
      const std::uint64_t surface = rng() % 3;
      if (surface == 0) {
        p = {px, testing::Uniform(rng, -10.0F, 10.0F), 0.0F};
      } else {
        p = {px, surface == 1 ? -10.0F : 10.0F, testing::Uniform(rng, 0.0F, 6.0F)};
      }
    }
    return pts;
  }
  Box Behind() const { return {{x - 1000.0F, -100.0F, -100.0F}, {x - 30.0F, 100.0F, 100.0F}}; }
};

// Issue #9: the pool's footprint follows the live nodes. After every synced operation the chunks
// held stay within 1.3 x live plus two chunks inline, 2 x with parallel rebuilds (compaction
// trigger live / 8, its hysteresis live / 64, run tails; measured up to ~1.27), and *during* an
// operation (rebuilds swapped in, compactions) the pool never grows by more than live / 4 plus
// four chunks over what it held before (a compaction moves at most live / 8; live / 2 with
// parallel rebuilds): no second copy of the tree, as the old copying compaction made.
TEST(IkdTree, PoolFootprintFollowsLiveNodesOverALongDrive) {
  constexpr int kDriveSteps = 500;  // then the sensor stops scanning and the window moves on:
  constexpr int kShrinkSteps = 60;  // the map shrinks, and compactions give its slots back
  for (RebuildMode mode : {RebuildMode::kParallel, RebuildMode::kInline}) {
    IkdTree tree(Mode(mode));
    StreetDrive drive;
    constexpr std::size_t kChunk = IkdNodePool::kChunkSize;
    double worst_held = 0.0;
    double worst_peak = 0.0;
    std::size_t valid_after_drive = 0;
    for (int step = 0; step < kDriveSteps + kShrinkSteps; ++step, drive.x += 0.5F) {
      const auto scan = drive.Scan(3000);
      for (int op = 0; op < 2; ++op) {
        const IkdTree::PoolStats before = tree.Pool();
        tree.ResetPoolPeak();
        if (op == 0) {
          if (step < kDriveSteps) tree.InsertDownsampled(scan.data(), scan.size(), 0.25F);
          if (step == kDriveSteps) valid_after_drive = tree.ValidSize();
        } else {
          tree.DeleteBox(drive.Behind());
        }
        if (step % 5 == 4) tree.Sync();
        const IkdTree::PoolStats after = tree.Pool();
        const double live = static_cast<double>(std::max(before.live_nodes, after.live_nodes));
        // A compaction waits for a parallel rebuild to be swapped in, so how far free slots run
        // ahead there, and what an operation holds meanwhile, depend on the worker's timing
        // (sanitizers, a loaded CI): that mode gets bounds that only rule out runaway growth and
        // a second copy of the tree; the inline mode, deterministic, the tight ones.
        const bool inline_mode = mode == RebuildMode::kInline;
        const double held_bound = static_cast<double>(after.live_nodes) * (inline_mode ? 1.3 : 2.0) + 2.0 * kChunk;
        const double peak_bound = static_cast<double>(before.held_nodes) + live / (inline_mode ? 4 : 2) + 4.0 * kChunk;
        if (step < 20) continue;  // the map is still a few chunks: chunk granularity dominates
        if (step % 5 == 4) {  // synced: nothing held back by a parallel rebuild in flight
          worst_held = std::max(worst_held, static_cast<double>(after.held_nodes) / held_bound);
          EXPECT_LE(static_cast<double>(after.held_nodes), held_bound) << "step " << step;
        }
        worst_peak = std::max(worst_peak, static_cast<double>(after.peak_held_nodes) / peak_bound);
        EXPECT_LE(static_cast<double>(after.peak_held_nodes), peak_bound) << "step " << step;
      }
    }
    std::printf("[ info ] mode %d: %zu valid, %zu live nodes, %zu held; worst held/bound %.2f, "
                "peak/bound %.2f; %llu compactions\n",
                static_cast<int>(mode), tree.ValidSize(), tree.Pool().live_nodes,
                tree.Pool().held_nodes, worst_held, worst_peak,
                static_cast<unsigned long long>(tree.Counters().compactions));
    EXPECT_GT(tree.Counters().compactions, 5U) << "the drive must exercise compaction";
    EXPECT_GT(valid_after_drive, 20000U);
    EXPECT_TRUE(tree.CheckInvariants());
  }
}

// The same drive against brute force: prunes and evacuations move nodes and break blocks, never
// results; the invariants (blocks, escapes, boxes, counts) hold after every compaction.
TEST(IkdTree, CompactionKeepsResultsAndInvariants) {
  IkdTree tree(Mode(RebuildMode::kInline));
  BruteForceMap brute;
  StreetDrive drive;
  std::vector<Neighbor> got;
  std::vector<Neighbor> want;
  std::uint64_t compactions = 0;
  for (int step = 0; step < 210; ++step, drive.x += 0.5F) {
    const auto scan = drive.Scan(400);
    if (step < 150) {  // then the map shrinks: deletes only
      tree.InsertDownsampled(scan.data(), scan.size(), 0.5F);
      brute.InsertDownsampled(scan.data(), scan.size(), 0.5F);
    }
    ASSERT_EQ(tree.DeleteBox(drive.Behind()), brute.DeleteBox(drive.Behind()));
    for (int i = 0; i < 3; ++i) {
      const MapPoint q = scan[rng_index(drive.rng, scan.size())];
      tree.Knn(q, 5, 1.0F, got);
      brute.Knn(q, 5, 1.0F, want);
      ASSERT_TRUE(testing::SameNeighbors(got, want)) << "step " << step;
    }
    if (tree.Counters().compactions != compactions) {
      compactions = tree.Counters().compactions;
      ASSERT_TRUE(tree.CheckInvariants()) << "after compaction " << compactions;
    }
  }
  EXPECT_GT(compactions, 2U);
  EXPECT_EQ(tree.ValidSize(), brute.ValidSize());
}

// Everything deleted: every chunk goes back (nothing kept "for later").
TEST(IkdTree, AnEmptiedTreeHoldsNoChunk) {
  for (RebuildMode mode : {RebuildMode::kParallel, RebuildMode::kInline}) {
    IkdTree tree(Mode(mode));
    Rng rng(12);
    const auto pts = testing::UniformCloud(rng, 30000, 5.0F);
    tree.Insert(pts.data(), pts.size());
    for (int i = 0; i < 50; ++i) {
      const auto more = testing::UniformCloud(rng, 200, 5.0F);
      tree.Insert(more.data(), more.size());
    }
    tree.DeleteBox({{-6, -6, -6}, {6, 6, 6}});
    tree.Sync();
    EXPECT_EQ(tree.ValidSize(), 0U);
    EXPECT_EQ(tree.Pool().live_nodes, 0U) << "mode " << static_cast<int>(mode);
    EXPECT_EQ(tree.Pool().held_nodes, 0U) << "mode " << static_cast<int>(mode);
  }
}

}  // namespace
}  // namespace sextant::map
