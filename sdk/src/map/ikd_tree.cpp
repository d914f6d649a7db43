#include "map/ikd_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace sextant::map {
namespace {

float Coord(const MapPoint& p, std::uint8_t axis) {
  return axis == 0 ? p.x : (axis == 1 ? p.y : p.z);
}

Box EmptyBox() {
  constexpr float inf = std::numeric_limits<float>::infinity();
  return {{inf, inf, inf}, {-inf, -inf, -inf}};
}

void Expand(Box& b, const Box& o) {
  b.min = {std::min(b.min.x, o.min.x), std::min(b.min.y, o.min.y), std::min(b.min.z, o.min.z)};
  b.max = {std::max(b.max.x, o.max.x), std::max(b.max.y, o.max.y), std::max(b.max.z, o.max.z)};
}

bool Inside(const Box& inner, const Box& outer) {
  return inner.min.x >= outer.min.x && inner.max.x <= outer.max.x &&
         inner.min.y >= outer.min.y && inner.max.y <= outer.max.y &&
         inner.min.z >= outer.min.z && inner.max.z <= outer.max.z;
}

void ExpandByPoint(Box& b, const MapPoint& p) {
  b.min = {std::min(b.min.x, p.x), std::min(b.min.y, p.y), std::min(b.min.z, p.z)};
  b.max = {std::max(b.max.x, p.x), std::max(b.max.y, p.y), std::max(b.max.z, p.z)};
}

// The re-coding half of ExpandCode (out of line: the containment test is what most levels run).
// Only the faces in the masks (bit a: axis a) move; the others are not re-coded.
__attribute__((noinline)) void ExpandCodeFaces(IkdNode& node, const MapPoint& p, int below, int above) {
  const float v[3] = {p.x, p.y, p.z};
  const float ref[3] = {node.p.x, node.p.y, node.p.z};
  for (std::size_t a = 0; a < 3; ++a) {
    if ((below & (1 << a)) != 0) node.range.min[a] = EncodeLow(v[a], ref[a]);
    if ((above & (1 << a)) != 0) node.range.max[a] = EncodeHigh(v[a], ref[a]);
  }
}

// Widens the node's coded box to contain p, re-coding only the faces that move (re-coding an
// unchanged face could round it further out at every insert). Inline: most levels only test
// containment; with SSE2 the faces p lies beyond come as two masks of one decode.
inline void ExpandCode(IkdNode& node, const QueryPoint& q) {
#if defined(__SSE2__)
  const ikd_simd::Faces f = ikd_simd::DecodeFaces(reinterpret_cast<const char*>(&node));
  const int below = _mm_movemask_ps(_mm_cmplt_ps(q.v, f.lo));  // lane 3: 0 vs 0, never beyond
  const int above = _mm_movemask_ps(_mm_cmpgt_ps(q.v, f.hi));
#else
  const MapPoint& p = q.p;
  const Box b = node.box();
  const int below = (p.x < b.min.x ? 1 : 0) | (p.y < b.min.y ? 2 : 0) | (p.z < b.min.z ? 4 : 0);
  const int above = (p.x > b.max.x ? 1 : 0) | (p.y > b.max.y ? 2 : 0) | (p.z > b.max.z ? 4 : 0);
#endif
  if ((below | above) != 0) ExpandCodeFaces(node, q.p, below, above);  // contained: the common case
}

}  // namespace

std::uint64_t IkdAlphaFilter(float alpha) {
  const double a = static_cast<double>(alpha);
  if (!(a >= 0.0 && a <= 2048.0)) return 0;
  // (two roundings of at most 2^-53 each: still below alpha * (1 - 2^-31))
  return static_cast<std::uint64_t>(std::floor(a * (1.0 - 0x1p-30) * 0x1p20));
}

IkdTree::IkdTree(const IkdTreeConfig& config)
    : config_(config),
      balance_filter_(IkdAlphaFilter(config.alpha_balance)),
      delete_filter_(IkdAlphaFilter(config.alpha_delete)) {}

IkdTree::~IkdTree() = default;

// ---------------------------------------------------------------- node attributes

void IkdTree::MarkTreeDeleted(std::uint32_t n) {
  IkdNode& node = pool_[n];
  node.flags = static_cast<std::uint8_t>((node.flags & ~kLabelMask) | kNodeDeleted | kNodeTreeDeleted);
  node.invalid = node.size;
  node.range = BoxCode{};
}

// The tree-deleted label is lazy: children under it keep stale attributes until pushed down.
void IkdTree::PushDown(std::uint32_t n) {
  IkdNode& node = pool_[n];
  if ((node.flags & kNodeTreeDeleted) == 0) return;
  if (node.left != kNilNode) MarkTreeDeleted(node.left);
  if (node.right != kNilNode) MarkTreeDeleted(node.right);
  node.flags = static_cast<std::uint8_t>((node.flags & ~kLabelMask) | kNodeDeleted);
}

void IkdTree::PushDownPath(const std::vector<std::uint32_t>& path) {
  for (std::uint32_t n : path) PushDown(n);
}

// AttributeUpdate of the paper; `range` covers valid points only, so searches prune harder.
// With SSE2 the children's boxes are decoded, merged and re-coded three axes at a time (the
// operand order of min / max is std::min's / std::max's, so the codes are the scalar form's).
void IkdTree::Update(std::uint32_t n) {
  IkdNode& node = pool_[n];
  const bool deleted = (node.flags & kNodeDeleted) != 0;
  node.size = 1;
  node.invalid = deleted ? 1U : 0U;
#if defined(__SSE2__)
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const __m128 p = ikd_simd::PointLanes(reinterpret_cast<const char*>(&node));
  const __m128 empty_lo = _mm_set_ps(0.0F, kInf, kInf, kInf);
  const __m128 empty_hi = _mm_set_ps(0.0F, -kInf, -kInf, -kInf);
  __m128 lo = deleted ? empty_lo : p;
  __m128 hi = deleted ? empty_hi : p;
  for (std::uint32_t c : {node.left, node.right}) {
    if (c == kNilNode) continue;
    const IkdNode& child = pool_[c];
    node.size += child.size;
    node.invalid += child.invalid;
    if (child.invalid == child.size) continue;
    const ikd_simd::Faces f = ikd_simd::DecodeFaces(reinterpret_cast<const char*>(&child));
    lo = _mm_min_ps(f.lo, lo);  // std::min(lo, f.lo): f.lo < lo ? f.lo : lo
    hi = _mm_max_ps(f.hi, hi);  // std::max(hi, f.hi): hi < f.hi ? f.hi : hi
  }
  node.range = box_code_simd::EncodeFaces(lo, hi, p);
#else
  Box range = deleted ? EmptyBox() : Box{node.p, node.p};
  for (std::uint32_t c : {node.left, node.right}) {
    if (c == kNilNode) continue;
    const IkdNode& child = pool_[c];
    node.size += child.size;
    node.invalid += child.invalid;
    if (child.invalid != child.size) Expand(range, child.box());
  }
  node.range = EncodeBox(range, node.p);
#endif
}

bool IkdTree::ViolatesExact(const IkdNode& node, std::uint32_t bigger_child) const {
  const double size = static_cast<double>(node.size);
  const double balance = static_cast<double>(config_.alpha_balance) * (size - 1.0);
  const double deleted = static_cast<double>(config_.alpha_delete) * size;
  return static_cast<double>(bigger_child) >= balance ||
         static_cast<double>(node.invalid) >= deleted;
}

// Whether a violating sub-tree can be rebuilt now: never inside (or above) the sub-tree that the
// worker is rebuilding, and only one parallel rebuild at a time.
bool IkdTree::Actionable(const IkdNode& node, bool inside_job) const {
  if (config_.rebuild_mode == RebuildMode::kNone) return false;
  if (config_.rebuild_mode == RebuildMode::kInline) return true;
  if (!JobActive()) return true;
  return !inside_job && node.size < config_.rebuild_parallel_min;
}

// Called (through NoteCandidate) bottom-up while a primitive unwinds: the last actionable
// violator noted is the highest.
void IkdTree::NoteViolator(std::uint32_t n) {
  const IkdNode& node = pool_[n];
  const bool inside_job =
      JobActive() && std::find(path_.begin(), path_.end(), job_root_) != path_.end();
  if (!Actionable(node, inside_job)) return;
  candidate_.node = n;
  candidate_.path.assign(path_.begin(), path_.end() - 1);
  candidate_.inside_job = inside_job;
}

// ---------------------------------------------------------------- building and rebuilding

// Builds [a, b) (non-empty) of a balanced order into `first` .. `first` + (b - a) - 1 in
// pre-order: every sub-tree is a block (see kPackShift). A leaf (half the nodes) is written whole:
// its box is {p, p}, so it needs no Update.
std::uint32_t IkdTree::MaterializeAt(const std::vector<MapEntry>& e,
                                     const std::vector<std::uint8_t>& axes, std::size_t a,
                                     std::size_t b, std::uint32_t first) {
  const std::size_t mid = a + (b - a) / 2;
  IkdNode& node = pool_[first];
  node = IkdNode{};
  node.p = e[mid].p;
  node.set_id(e[mid].id);
  node.axis_bits = axes[mid];
  node.set_pack(static_cast<std::uint32_t>(b - a));
  if (b - a == 1) {
    node.range = PointBoxCode();
    return first;
  }
  node.left = MaterializeAt(e, axes, a, mid, first + 1);  // (b - a >= 2: mid > a)
  if (mid + 1 < b) {
    node.right = MaterializeAt(e, axes, mid + 1, b, first + 1 + static_cast<std::uint32_t>(mid - a));
  }
  Update(first);
  return first;
}

// Sub-trees of up to kPackMax nodes become blocks (one run of consecutive indices, inside one
// chunk), the levels above them single nodes. Slots come in pre-order from the replaced sub-tree's
// (recycle_, ascending: its old blocks were runs, so they form long consecutive stretches); a
// block that does not fit the rest of the stretch is split (its root a single node, the rest
// of the stretch used by its children). Giving the rest back to find a stretch for a whole small
// block freed slots that a compaction then had to gather (callgrind, demo: splitting instead
// saves the compactions' 100 M of 2 260 M instructions, 57.1 -> 54.9 B per valid point). When the
// recycled slots run out, the pool provides (free slots for single nodes, runs from its bump
// chunk).
std::uint32_t IkdTree::MaterializeRange(const std::vector<MapEntry>& e,
                                        const std::vector<std::uint8_t>& axes, std::size_t a,
                                        std::size_t b) {
  if (a >= b) return kNilNode;
  const auto count = static_cast<std::uint32_t>(b - a);
  const std::uint32_t avail = RecycledRun(count);
  if (count <= kPackMax && (avail == count || avail == 0)) {
    return MaterializeAt(e, axes, a, b, avail == count ? TakeRecycled(count) : pool_.AllocRun(count));
  }
  const std::size_t mid = a + (b - a) / 2;
  const std::uint32_t i = recycle_pos_ < recycle_.size() ? TakeRecycled(1) : pool_.Alloc();
  const std::uint32_t l = MaterializeRange(e, axes, a, mid);
  const std::uint32_t r = MaterializeRange(e, axes, mid + 1, b);
  IkdNode& node = pool_[i];
  node = IkdNode{};
  node.p = e[mid].p;
  node.set_id(e[mid].id);
  node.axis_bits = axes[mid];
  node.left = l;
  node.right = r;
  Update(i);
  return i;
}

// Consecutive recycled slots at the cursor inside one chunk, at most `want` (0: none left).
std::uint32_t IkdTree::RecycledRun(std::uint32_t want) const {
  if (recycle_pos_ >= recycle_.size()) return 0;
  const std::uint32_t s = recycle_[recycle_pos_];
  std::uint32_t len = 1;
  while (len < want && recycle_pos_ + len < recycle_.size() && recycle_[recycle_pos_ + len] == s + len &&
         IkdNodePool::ChunkOf(s + len) == IkdNodePool::ChunkOf(s)) {
    ++len;
  }
  return len;
}

std::uint32_t IkdTree::TakeRecycled(std::uint32_t count) {
  const std::uint32_t first = recycle_[recycle_pos_];
  recycle_pos_ += count;
  return first;
}

// Builds the sub-tree in the slots of the one it replaces where they form runs (the old one's
// blocks were runs, sorted they still are), the rest from the pool; what is left is freed.
std::uint32_t IkdTree::Materialize(const std::vector<MapEntry>& e,
                                   const std::vector<std::uint8_t>& axes) {
  const std::uint32_t root = MaterializeRange(e, axes, 0, e.size());
  for (std::size_t i = recycle_pos_; i < recycle_.size(); ++i) pool_.Free(recycle_[i]);
  recycle_pos_ = 0;
  if (recycle_.capacity() > 4U * config_.rebuild_parallel_min) {
    std::vector<std::uint32_t>().swap(recycle_);
  } else {
    recycle_.clear();
  }
  return root;
}

void IkdTree::CollectNodes(std::uint32_t n, std::vector<std::uint32_t>& out) const {
  if (n == kNilNode) return;
  out.push_back(n);
  CollectNodes(pool_[n].left, out);
  CollectNodes(pool_[n].right, out);
}

void IkdTree::FreeRec(std::uint32_t n) {
  if (n == kNilNode) return;
  const std::uint32_t l = pool_[n].left;
  const std::uint32_t r = pool_[n].right;
  FreeRec(l);
  FreeRec(r);
  pool_.Free(n);
}

// Hands the sub-tree's slots to the next Materialize, so its replacement takes them (the caller
// holds the points). The caller has pushed the ancestors down (PushDownPath) so that their
// counters are exact when AttachSubtree recomputes them. Returns the link that held old_root
// (now nil): pool addresses never move and an ancestor's chunk is never released, so it stays
// valid.
std::uint32_t* IkdTree::DetachSubtree(const std::vector<std::uint32_t>& path,
                                      std::uint32_t old_root) {
  std::uint32_t* link = &root_;
  if (!path.empty()) {
    IkdNode& parent = pool_[path.back()];
    link = parent.left == old_root ? &parent.left : &parent.right;
  }
  recycle_.clear();
  recycle_pos_ = 0;
  CollectNodes(old_root, recycle_);  // still allocated: Materialize reuses or frees them
  std::sort(recycle_.begin(), recycle_.end());
  *link = kNilNode;
  return link;
}

void IkdTree::AttachSubtree(const std::vector<std::uint32_t>& path, std::uint32_t* link,
                            std::uint32_t new_root) {
  *link = new_root;
  for (std::size_t i = path.size(); i > 0; --i) {
    Update(path[i - 1]);
    pool_[path[i - 1]].set_pack(0);
  }
}

void IkdTree::RebuildInline(std::uint32_t n, const std::vector<std::uint32_t>& path) {
  PushDownPath(path);
  scratch_.clear();
  CollectValid(n, scratch_);
  BuildBalancedOrder(scratch_, scratch_axes_);
  std::uint32_t* link = DetachSubtree(path, n);
  AttachSubtree(path, link, Materialize(scratch_, scratch_axes_));
  ++counters_.rebuilds_inline;
  if (scratch_.capacity() > 2U * config_.rebuild_parallel_min) {
    // A whole-tree rebuild (inline mode) must not leave a copy of the map behind.
    std::vector<MapEntry>().swap(scratch_);
    std::vector<std::uint8_t>().swap(scratch_axes_);
  }
}

// ParRebuild of the paper: snapshot now (O(n) here), build on the worker, replay the operation log
// and swap in PollRebuild.
void IkdTree::SpawnRebuild(std::uint32_t n, const std::vector<std::uint32_t>& path) {
  PushDownPath(path);
  job_ = std::make_shared<RebuildJob>();
  CollectValid(n, job_->entries);
  job_root_ = n;
  job_path_ = path;
  log_.clear();
  if (!worker_) worker_ = std::make_unique<RebuildWorker>();
  worker_->Submit(job_);
}

void IkdTree::PollRebuild(bool wait) {
  if (!job_) return;
  if (!job_->done.load(std::memory_order_acquire)) {
    if (!wait) return;
    RebuildWorker::Wait(*job_);
  }
  const std::shared_ptr<RebuildJob> job = std::move(job_);
  job_.reset();
  const std::uint32_t old_root = job_root_;
  job_root_ = kNilNode;
  const std::vector<std::uint32_t> path = std::move(job_path_);
  job_path_.clear();
  recording_ = false;
  PushDownPath(path);
  std::uint32_t* link = DetachSubtree(path, old_root);
  std::uint32_t fresh = Materialize(job->entries, job->axes);
  for (const LoggedOp& op : log_) {
    path_.clear();
    if (op.is_insert) {
      InsertAt(fresh, op.entry);
    } else {
      std::size_t removed = 0;
      DeleteFrom(fresh, op.region, removed);
    }
  }
  path_.clear();
  recording_ = true;
  if (log_.capacity() > 4096) {
    std::vector<LoggedOp>().swap(log_);
  } else {
    log_.clear();
  }
  AttachSubtree(path, link, fresh);
  ++counters_.rebuilds_parallel;
  // Compactions wait while a job is in flight; with big scans one nearly always is by the end of
  // an operation, so the window is here, before the operation can spawn the next.
  MaybeCompact();
}

void IkdTree::MaybeRebalance() {
  if (candidate_.node == kNilNode) return;
  const std::uint32_t n = candidate_.node;
  candidate_.node = kNilNode;
  // (Used in place: neither rebuild notes candidates, and the vector keeps its capacity.)
  const std::vector<std::uint32_t>& path = candidate_.path;
  const IkdNode& node = pool_[n];
  // A sub-tree with nothing valid left is just freed: no point in handing it to the worker.
  if (config_.rebuild_mode == RebuildMode::kInline || node.size < config_.rebuild_parallel_min ||
      node.invalid == node.size) {
    RebuildInline(n, path);
  } else if (!JobActive()) {
    SpawnRebuild(n, path);
  }
  candidate_.path.clear();
}

void IkdTree::Sync() {
  PollRebuild(true);
  MaybeCompact();
}

// ---------------------------------------------------------------- modifications

std::uint32_t IkdTree::NewLeaf(const MapEntry& e, std::uint8_t axis) {
  const std::uint32_t i = pool_.Alloc();
  IkdNode& leaf = pool_[i];
  leaf = IkdNode{};
  leaf.p = e.p;
  leaf.range = PointBoxCode();  // EncodeBox({e.p, e.p}, e.p)
  leaf.set_id(e.id);
  leaf.axis_bits = axis;
  leaf.set_pack(1);  // one node is trivially a block
  return i;
}

// One descent, no recursion: a new valid point changes each ancestor's attributes by +1 size and
// a box expansion, so siblings are never touched (Update would read both children per level).
// The same pass notes the highest actionable violator (top-down: the first one met); a child's
// sibling has size - 1 - child size nodes, so only the path is read.
void IkdTree::InsertAt(std::uint32_t& root, const MapEntry& e) {
  path_.clear();
  if (root == kNilNode) {
    root = NewLeaf(e, 0);
    return;
  }
  bool check = recording_ && config_.rebuild_mode != RebuildMode::kNone;
  bool inside_job = false;
  const QueryPoint q(e.p);
  std::uint32_t n = root;
  IkdNode* np = &pool_[n];  // chunked pool: addresses survive the allocations below
  for (;;) {
    // (job_root_ is nil unless a job is in flight: one comparison per level.)
    if (n == job_root_) {
      if (recording_) log_.push_back({true, e, {}});
      inside_job = true;
    }
    IkdNode& node = *np;
    if ((node.flags & kNodeTreeDeleted) != 0) PushDown(n);
    ++node.size;
    ExpandCode(node, q);
    const bool left = Coord(q.p, node.axis()) < Coord(node.p, node.axis());
    const std::uint32_t child = left ? node.left : node.right;
    IkdNode* const next = child == kNilNode ? nullptr : &pool_[child];  // looked up once
    check = check && node.size >= config_.balance_min_size;  // sizes only shrink further down
    if (check) {
      const std::uint32_t on_path = next == nullptr ? 1U : next->size + 1U;
      const std::uint32_t other = node.size - 1U - on_path;
      if (ViolatesSizes(node, std::max(on_path, other)) && Actionable(node, inside_job)) {
        candidate_.node = n;
        DescentPath(root, n, q.p, candidate_.path);
        candidate_.inside_job = inside_job;
        check = false;
      }
    }
    if (child == kNilNode) {
      const std::uint32_t leaf = NewLeaf(e, static_cast<std::uint8_t>((node.axis() + 1) % 3));
      (left ? node.left : node.right) = leaf;
      node.axis_bits = static_cast<std::uint8_t>(node.axis_bits | (left ? kEscapeLeft : kEscapeRight));
      return;
    }
    n = child;
    np = next;
  }
}

// The ancestors of n on p's descent from root, root first: an insert only needs them for the rare
// violator it notes, so it walks the few levels again instead of recording every path.
void IkdTree::DescentPath(std::uint32_t root, std::uint32_t n, const MapPoint& p,
                          std::vector<std::uint32_t>& out) const {
  out.clear();
  for (std::uint32_t c = root; c != n;) {
    out.push_back(c);
    const IkdNode& node = pool_[c];
    c = Coord(p, node.axis()) < Coord(node.p, node.axis()) ? node.left : node.right;
  }
}

void IkdTree::InsertEntry(const MapEntry& e) {
  candidate_.node = kNilNode;
  InsertAt(root_, e);
  path_.clear();
  MaybeRebalance();
}

void IkdTree::DeleteRec(std::uint32_t n, const Region& r, std::size_t& removed) {
  if (n == kNilNode) return;
  IkdNode& node = pool_[n];
  if (node.invalid == node.size) return;
  const IkdNode::Relation rel = node.RelationTo(r.box);
  if (!rel.intersects) return;
  if (!r.use_cube && !r.use_except && !r.use_only && rel.inside) {
    removed += node.size - node.invalid;  // the paper's O(1) sub-tree label
    MarkTreeDeleted(n);
    return;
  }
  path_.push_back(n);
  const std::size_t before = removed;  // (no PushDown: a tree-deleted node returned above)
  if ((node.flags & kNodeDeleted) == 0 && InBox(r.box, node.p) &&
      (!r.use_cube || CubeOf(node.p, r.res) == r.key) && (!r.use_except || node.id() != r.except) &&
      (!r.use_only || node.id() == r.only)) {
    node.flags = static_cast<std::uint8_t>(node.flags | kNodeDeleted);
    ++removed;
  }
  DeleteRec(node.left, r, removed);
  DeleteRec(node.right, r, removed);
  // A region delete re-codes the box: a stale box would keep intersecting later deletes (the LIO
  // workload's box deletes follow the pose) and searches. (Point regions go to DeletePointAt.)
  if (removed != before) {
    Update(n);
    NoteCandidate(n);
  }
  path_.pop_back();
}

// A point region ({p, p}, no cube or exception test) deletes what DeleteRec would, with the same
// labels, counts and candidates, but tests each child before descending: of the ~45 nodes a
// delete in the demo tree looks at, two thirds are children whose box misses the point. Its head
// repeats DeleteRec's on purpose: one shared head cost the demo's point deletes +22 % instructions
// (docs/benchmarks.md, session 8 review).
void IkdTree::DeletePointAt(std::uint32_t n, const Region& r, const QueryPoint& p,
                            std::size_t& removed) {
  if (n == kNilNode) return;
  IkdNode& node = pool_[n];
  if (node.invalid == node.size) return;
  const IkdNode::Relation rel = node.RelationToPoint(p);
  if (!rel.intersects) return;
  if (!r.use_only && rel.inside) {
    removed += node.size - node.invalid;
    MarkTreeDeleted(n);
    return;
  }
  DeletePointRec(n, r, p, removed);
}

// The body of DeletePointAt for a node the point may be under. A point delete only counts: the
// box may stay (a box of more points than are left is still a correct, conservative bound; a
// rebuild tightens it) and one point barely shrinks it, so Update's re-coding is saved.
void IkdTree::DeletePointRec(std::uint32_t n, const Region& r, const QueryPoint& p,
                             std::size_t& removed) {
  IkdNode& node = pool_[n];
  path_.push_back(n);
  const std::size_t before = removed;
  if ((node.flags & kNodeDeleted) == 0 && InBox(r.box, node.p) && (!r.use_only || node.id() == r.only)) {
    node.flags = static_cast<std::uint8_t>(node.flags | kNodeDeleted);
    ++removed;
  }
  DeletePointAt(node.left, r, p, removed);
  DeletePointAt(node.right, r, p, removed);
  if (removed != before) {
    node.invalid += static_cast<std::uint32_t>(removed - before);
    NoteCandidate(n);
  }
  path_.pop_back();
}

void IkdTree::DeleteFrom(std::uint32_t n, const Region& r, std::size_t& removed) {
  if (r.point_only) {
    DeletePointAt(n, r, QueryPoint(r.box.min), removed);  // (box.max == box.min)
  } else {
    DeleteRec(n, r, removed);
  }
}

std::size_t IkdTree::DeleteRegion(const Region& r) {
  if (JobActive()) log_.push_back({false, {}, r});
  path_.clear();
  candidate_.node = kNilNode;
  std::size_t removed = 0;
  DeleteFrom(root_, r, removed);
  if (candidate_.node == kNilNode && root_ != kNilNode && removed > 0) {
    path_.assign(1, root_);  // the root itself may have been labelled whole
    NoteCandidate(root_);
    path_.clear();
  }
  MaybeRebalance();
  return removed;
}

// The cube's stored points come from the hint when it covers the cube, else from a box search.
// The losers go point by point (by id): the first one's node takes the new point in place when
// the new point wins (ReplaceEntry), the others are deleted without re-coding boxes.
void IkdTree::DownsampleCube(const CubeKey& key, float res, const MapEntry& best, const NearbyHint* hint) {
  cube_hits_.clear();
  if (hint != nullptr) {
    for (std::size_t k = 0; k < hint->count; ++k) cube_hits_.push_back({hint->points[k], hint->ids[k]});
  } else if (root_ != kNilNode) {
    BoxRec(root_, CubeSearchBox(key, res), cube_hits_);
  }
  MapEntry winner = best;
  bool new_wins = true;
  double wd = CubeCentreDist2(best.p, key, res);
  std::size_t in_cube = 0;
  for (std::size_t k = 0; k < cube_hits_.size(); ++k) {
    const MapEntry h = cube_hits_[k];
    if (!(CubeOf(h.p, res) == key)) continue;
    cube_hits_[in_cube++] = h;
    const double d = CubeCentreDist2(h.p, key, res);
    if (d < wd || (d == wd && h.id < winner.id)) {
      wd = d;
      winner = h;
      new_wins = false;
    }
  }
  cube_hits_.resize(in_cube);
  bool placed = !new_wins;  // the new point has a node (or needs none)
  for (const MapEntry& h : cube_hits_) {
    if (h.id == winner.id) continue;
    if (!placed && ReplaceEntry(h, best)) {
      placed = true;
    } else {
      RemoveEntry(h);
    }
    ++counters_.downsample_replaced;
  }
  if (new_wins) {
    if (!placed) InsertEntry(best);
    ++counters_.inserted;
  } else {
    ++counters_.downsample_dropped;
  }
}

// The region of exactly one stored point: e's id at e's position, boxes not re-coded.
IkdTree::Region IkdTree::PointRegion(const MapEntry& e) {
  Region r;
  r.box = {e.p, e.p};
  r.only = e.id;
  r.use_only = true;
  r.point_only = true;
  return r;
}

void IkdTree::RemoveEntry(const MapEntry& e) { DeleteRegion(PointRegion(e)); }

// The valid node holding e (its id at its position), with path_ = its ancestors and itself.
std::uint32_t IkdTree::FindRec(std::uint32_t n, const MapEntry& e) {
  if (n == kNilNode) return kNilNode;
  const IkdNode& node = pool_[n];
  if (node.invalid == node.size || !node.BoxContains(e.p)) return kNilNode;  // (labelled ones too)
  path_.push_back(n);
  if ((node.flags & kNodeDeleted) == 0 && node.id() == e.id) return n;
  // The side an insert of e would take first: right unless a replaced point moved the split.
  const bool left_first = Coord(e.p, node.axis()) < Coord(node.p, node.axis());
  const std::uint32_t first = left_first ? node.left : node.right;
  const std::uint32_t second = left_first ? node.right : node.left;
  for (const std::uint32_t c : {first, second}) {
    const std::uint32_t found = FindRec(c, e);
    if (found != kNilNode) return found;
  }
  path_.pop_back();
  return kNilNode;
}

// Gives `old`'s node `fresh`'s point and id: one descent instead of a delete and an insert, and no
// deleted node left for the alpha-deleted criterion to count. The node no longer splits its
// children by its own coordinate; nothing relies on that (searches prune by boxes, inserts only
// need some descent), and the boxes on the path grow to hold the new point. Sizes do not change,
// so no balance criterion can newly fail. Inside a parallel rebuild's sub-tree it is logged as
// what it is, a delete of `old` and an insert of `fresh`. False when `old` is not stored.
bool IkdTree::ReplaceEntry(const MapEntry& old, const MapEntry& fresh) {
  path_.clear();
  const std::uint32_t n = FindRec(root_, old);
  if (n == kNilNode) {
    path_.clear();
    return false;
  }
  if (JobActive() && recording_ && std::find(path_.begin(), path_.end(), job_root_) != path_.end()) {
    log_.push_back({false, {}, PointRegion(old)});
    log_.push_back({true, fresh, {}});
  }
  const QueryPoint q(fresh.p);
  for (std::size_t i = 0; i + 1 < path_.size(); ++i) ExpandCode(pool_[path_[i]], q);
  IkdNode& node = pool_[n];
  Box b = node.box();
  ExpandByPoint(b, fresh.p);
  node.p = fresh.p;
  node.set_id(fresh.id);
  node.range = EncodeBox(b, fresh.p);
  path_.clear();
  return true;
}

void IkdTree::Insert(const MapPoint* points, std::size_t count) {
  PollRebuild(false);
  if (root_ == kNilNode && !JobActive() && count > 1) {
    scratch_.clear();  // an empty tree is built balanced in one go
    for (std::size_t i = 0; i < count; ++i) {
      const PointId id = next_id_++;
      if (IsFinite(points[i])) {
        scratch_.push_back({points[i], id});
      } else {
        ++counters_.rejected_nonfinite;
      }
    }
    BuildBalancedOrder(scratch_, scratch_axes_);
    root_ = Materialize(scratch_, scratch_axes_);
    counters_.inserted += scratch_.size();
    std::vector<MapEntry>().swap(scratch_);
    std::vector<std::uint8_t>().swap(scratch_axes_);
    return;
  }
  for (std::size_t i = 0; i < count; ++i) {
    const PointId id = next_id_++;
    if (!IsFinite(points[i])) {
      ++counters_.rejected_nonfinite;
      continue;
    }
    InsertEntry({points[i], id});
    ++counters_.inserted;
  }
  MaybeCompact();
}

// Batch form of the paper's per-point algorithm: grouping the batch by cube first gives the same
// final map (the kept point is the minimum of one total order) with one tree visit per cube.
void IkdTree::InsertDownsampled(const MapPoint* points, std::size_t count, float resolution) {
  InsertDownsampledBatch(points, count, resolution, nullptr);
}

void IkdTree::InsertDownsampledHinted(const MapPoint* points, std::size_t count, float resolution,
                                      const NearbyHint* hints) {
  InsertDownsampledBatch(points, count, resolution, hints);
}

// A cube's hint is the first of its points' (in id order) that covers it: each describes the cube
// as it was before the batch, and only this cube's own visit changes it.
void IkdTree::InsertDownsampledBatch(const MapPoint* points, std::size_t count, float resolution,
                                     const NearbyHint* hints) {
  if (!(resolution > 0.0F) || !std::isfinite(resolution)) {
    Insert(points, count);
    return;
  }
  PollRebuild(false);
  batch_.clear();
  const PointId first_id = next_id_;
  for (std::size_t i = 0; i < count; ++i) {
    const PointId id = next_id_++;
    if (IsFinite(points[i])) {
      batch_.push_back({CubeOf(points[i], resolution), {points[i], id}});
    } else {
      ++counters_.rejected_nonfinite;
    }
  }
  std::sort(batch_.begin(), batch_.end(), [](const KeyedEntry& a, const KeyedEntry& b) {
    return a.key == b.key ? a.e.id < b.e.id : a.key < b.key;
  });
  for (std::size_t i = 0; i < batch_.size();) {
    std::size_t j = i;
    MapEntry best = batch_[i].e;
    double bd = CubeCentreDist2(best.p, batch_[i].key, resolution);
    const NearbyHint* hint = nullptr;
    for (; j < batch_.size() && batch_[j].key == batch_[i].key; ++j) {
      const double d = CubeCentreDist2(batch_[j].e.p, batch_[i].key, resolution);
      if (d < bd) {  // equal distance: the earlier (smaller id) point stays
        bd = d;
        best = batch_[j].e;
      }
      const NearbyHint* h = hints == nullptr ? nullptr : &hints[batch_[j].e.id - first_id];
      if (hint == nullptr && h != nullptr && HintCoversCube(*h, batch_[i].key, resolution)) hint = h;
    }
    counters_.downsample_dropped += j - i - 1;
    DownsampleCube(batch_[i].key, resolution, best, hint);
    i = j;
  }
  // A scan-sized batch (48 B per point) must not stay resident between scans: one allocation per
  // call is cheap next to the tree work.
  if (batch_.capacity() > 4096) std::vector<KeyedEntry>().swap(batch_);
  MaybeCompact();
}

std::size_t IkdTree::DeleteBox(const Box& box) {
  PollRebuild(false);
  Region r;
  r.box = box;
  const std::size_t n = DeleteRegion(r);
  counters_.deleted += n;
  MaybeCompact();
  return n;
}

std::size_t IkdTree::DeletePoints(const MapPoint* points, std::size_t count) {
  PollRebuild(false);
  std::size_t n = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (!IsFinite(points[i])) continue;
    Region r;
    r.box = {points[i], points[i]};
    r.point_only = true;
    n += DeleteRegion(r);
  }
  counters_.deleted += n;
  MaybeCompact();
  return n;
}

// ---------------------------------------------------------------- queries

// A step of the first descent, while fewer than k points are held: the bound is still the maximum
// distance, so box tests would prune next to nothing. The side of the split plane picks the
// nearer child (no boxes decoded) and the farther one's box is tested only after the nearer side,
// when the bound is tight (callgrind, demo: -1.2 % instructions). False: the sub-tree is done.
inline __attribute__((always_inline)) bool IkdTree::KnnFirstStep(const IkdNode*& node,
                                                                 const QueryPoint& q,
                                                                 KBest& best) const {
  const bool left_first = Coord(q.p, node->axis()) < Coord(node->p, node->axis());
  const std::uint32_t a = left_first ? node->left : node->right;
  const std::uint32_t b = left_first ? node->right : node->left;
  const IkdNode* near = a == kNilNode ? nullptr : &pool_[a];
  const IkdNode* far = b == kNilNode ? nullptr : &pool_[b];
  if (far != nullptr && far->invalid == far->size) far = nullptr;
  if (near == nullptr || near->invalid == near->size) {
    near = far;
    far = nullptr;
  }
  if (far != nullptr) {
    KnnRec(near, q, best);
    OfferNode(*node, q, best);
    if (far->BoxDist2To(q) > best.Bound()) return false;
    node = far;
    return true;
  }
  OfferNode(*node, q, best);
  node = near;
  return near != nullptr;
}

// Children are visited nearest box first and pruned with the bound as it shrinks; tight boxes of
// valid points prune better than the split plane alone. Only a node with two children worth
// visiting recurses (for the nearer one); every other step continues the loop. Such a node offers
// its own point after the nearer side, in order: on the way down from the root the bound is still
// loose, and nearly every ancestor's point would enter the k best only to be pushed out again
// (callgrind, demo 5-NN: 37 of 88 offers per query entered before, 26 after). Blocks are
// descended like any sub-tree: scanning small ones as arrays cost more instructions once the
// offers were in order (callgrind, demo: 2 363 M with scans of up to 16 nodes, 2 259 M without).
void IkdTree::KnnRec(const IkdNode* node, const QueryPoint& q, KBest& best) const {
  for (;;) {
    if ((node->left & node->right) == kNilNode) {  // a leaf (both nil)
      OfferNode(*node, q, best);
      return;
    }
    if (!best.Full()) {
      if (!KnnFirstStep(node, q, best)) return;
      continue;
    }
    const IkdNode* near = nullptr;
    const IkdNode* far = nullptr;
    float d_near = 0.0F;
    float d_far = 0.0F;
    for (const std::uint32_t c : {node->left, node->right}) {
      if (c == kNilNode) continue;
      const IkdNode& child = pool_[c];
      if (child.invalid == child.size) continue;
      const float d = child.BoxDist2To(q);
      if (d > best.Bound()) continue;
      if (near == nullptr) {
        near = &child;
        d_near = d;
      } else if (d < d_near) {
        far = near;
        d_far = d_near;
        near = &child;
        d_near = d;
      } else {
        far = &child;
        d_far = d;
      }
    }
    if (far != nullptr) {
      KnnRec(near, q, best);
      OfferNode(*node, q, best);
      if (d_far > best.Bound()) return;
      node = far;
      continue;
    }
    OfferNode(*node, q, best);
    if (near == nullptr) return;
    node = near;
  }
}

void IkdTree::Knn(const MapPoint& query, std::size_t k, float max_dist,
                  std::vector<Neighbor>& out) const {
  KBest best(out, k, MaxDist2(max_dist));
  if (root_ == kNilNode || k == 0 || !IsFinite(query)) return;
  const IkdNode& root = pool_[root_];
  const QueryPoint q(query);
  if (root.invalid == root.size || root.BoxDist2To(q) > best.Bound()) return;
  KnnRec(&root, q, best);
}

void IkdTree::RadiusRec(std::uint32_t n, const MapPoint& q, float r2,
                        std::vector<Neighbor>& out) const {
  const IkdNode& node = pool_[n];
  if (node.invalid == node.size || node.BoxDist2To(q) > r2) return;
  if ((node.flags & kNodeDeleted) == 0) {
    const float d2 = Dist2(q, node.p);
    if (d2 <= r2) out.push_back({node.p, d2, node.id()});
  }
  if (node.left != kNilNode) RadiusRec(node.left, q, r2, out);
  if (node.right != kNilNode) RadiusRec(node.right, q, r2, out);
}

void IkdTree::Radius(const MapPoint& query, float radius, std::vector<Neighbor>& out) const {
  out.clear();
  if (root_ == kNilNode || !IsFinite(query)) return;
  RadiusRec(root_, query, MaxDist2(radius), out);
  std::sort(out.begin(), out.end(), NeighborLess);
}

void IkdTree::CollectValid(std::uint32_t n, std::vector<MapEntry>& out) const {
  if (n == kNilNode) return;
  const IkdNode& node = pool_[n];
  if (node.invalid == node.size) return;
  if ((node.flags & kNodeDeleted) == 0) out.push_back({node.p, node.id()});
  CollectValid(node.left, out);
  CollectValid(node.right, out);
}

void IkdTree::BoxRec(std::uint32_t n, const Box& b, std::vector<MapEntry>& out) const {
  const IkdNode& node = pool_[n];
  if (node.invalid == node.size) return;
  const IkdNode::Relation rel = node.RelationTo(b);
  if (!rel.intersects) return;
  if (rel.inside) {
    CollectValid(n, out);
    return;
  }
  if ((node.flags & kNodeDeleted) == 0 && InBox(b, node.p)) out.push_back({node.p, node.id()});
  if (node.left != kNilNode) BoxRec(node.left, b, out);
  if (node.right != kNilNode) BoxRec(node.right, b, out);
}

void IkdTree::BoxSearch(const Box& box, std::vector<MapEntry>& out) const {
  out.clear();
  if (root_ != kNilNode) BoxRec(root_, box, out);
  SortById(out);
}

void IkdTree::Flatten(std::vector<MapEntry>& out) const {
  out.clear();
  CollectValid(root_, out);
  SortById(out);
}

std::size_t IkdTree::ValidSize() const {
  return root_ == kNilNode ? 0U : pool_[root_].size - pool_[root_].invalid;
}

std::size_t IkdTree::StoredSize() const { return root_ == kNilNode ? 0U : pool_[root_].size; }

// The stored boxes are conservative, so the exact bounds are searched for: a sub-tree whose box
// lies inside the bounds found so far cannot extend them (only the map's surface is visited).
void IkdTree::BoundsRec(std::uint32_t n, Box& acc) const {
  if (n == kNilNode) return;
  const IkdNode& node = pool_[n];
  if (node.invalid == node.size || Inside(node.box(), acc)) return;
  if ((node.flags & kNodeDeleted) == 0) ExpandByPoint(acc, node.p);
  BoundsRec(node.left, acc);
  BoundsRec(node.right, acc);
}

bool IkdTree::Bounds(Box& out) const {
  if (ValidSize() == 0) return false;
  out = EmptyBox();
  BoundsRec(root_, out);
  return true;
}

std::size_t IkdTree::MemoryUsage() const {
  std::size_t bytes = sizeof(*this) + pool_.Bytes();
  bytes += (path_.capacity() + candidate_.path.capacity() + job_path_.capacity()) *
           sizeof(std::uint32_t);
  bytes += log_.capacity() * sizeof(LoggedOp) + recycle_.capacity() * sizeof(std::uint32_t);
  bytes += (scratch_.capacity() + cube_hits_.capacity()) * sizeof(MapEntry);
  bytes += scratch_axes_.capacity() + batch_.capacity() * sizeof(KeyedEntry);
  if (job_) bytes += sizeof(RebuildJob) + job_->entries.capacity() * sizeof(MapEntry);
  if (worker_) bytes += sizeof(RebuildWorker);
  return bytes;
}

// ---------------------------------------------------------------- diagnostics

std::size_t IkdTree::HeightRec(std::uint32_t n) const {
  if (n == kNilNode) return 0;
  return 1 + std::max(HeightRec(pool_[n].left), HeightRec(pool_[n].right));
}

std::size_t IkdTree::Height() const { return HeightRec(root_); }

// `exact` receives the tight box of the sub-tree's valid points; the stored (coded) box must
// contain it.
bool IkdTree::CheckRec(std::uint32_t n, Box& exact) const {
  exact = EmptyBox();
  if (n == kNilNode) return true;
  const IkdNode& node = pool_[n];
  if (node.pack() != 0 && !CheckPacked(n)) return false;
  if ((node.flags & kNodeTreeDeleted) != 0) {
    return node.invalid == node.size && (node.flags & kNodeDeleted) != 0;
  }
  Box left;
  Box right;
  if (!CheckRec(node.left, left) || !CheckRec(node.right, right)) return false;
  const bool deleted = (node.flags & kNodeDeleted) != 0;
  std::uint32_t size = 1;
  std::uint32_t invalid = deleted ? 1U : 0U;
  if (!deleted) exact = Box{node.p, node.p};
  Expand(exact, left);
  Expand(exact, right);
  for (std::uint32_t c : {node.left, node.right}) {
    if (c == kNilNode) continue;
    size += pool_[c].size;
    invalid += pool_[c].invalid;
  }
  const bool empty = invalid == size;
  return size == node.size && invalid == node.invalid && (empty || Inside(exact, node.box()));
}

// A block's pre-order over its in-range children must be exactly n, n + 1, ..., n + pack - 1,
// every node in it heading its own block.
bool IkdTree::CheckPacked(std::uint32_t n) const {
  std::vector<std::uint32_t> stack{n};
  std::uint32_t expect = n;
  const std::uint32_t end = n + pool_[n].pack();
  while (!stack.empty()) {
    const std::uint32_t i = stack.back();
    stack.pop_back();
    const std::uint32_t pack = pool_[i].pack();
    if (i != expect++ || pack == 0 || i + pack > end) return false;
    const IkdNode& node = pool_[i];
    // A child outside the range must carry its escape bit and one inside must not (it would be
    // visited twice).
    auto escape_ok = [&](std::uint32_t c, std::uint8_t bit) {
      return c == kNilNode || ((c > i && c < i + pack) == ((node.axis_bits & bit) == 0));
    };
    if (!escape_ok(node.left, kEscapeLeft) || !escape_ok(node.right, kEscapeRight)) return false;
    for (const std::uint32_t c : {pool_[i].right, pool_[i].left}) {
      if (c != kNilNode && c > i && c < i + pack) stack.push_back(c);
    }
  }
  return expect == end;
}

bool IkdTree::CheckInvariants() const {
  Box exact;
  return CheckRec(root_, exact);
}

}  // namespace sextant::map
