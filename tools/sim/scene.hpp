// A simulated world: analytic solids (primitives.hpp, height_field.hpp) behind one ray caster,
// with a uniform grid over the ground plane so scenes of thousands of solids (a forest) cast fast,
// and the route that says where a sensor may move through it.
#pragma once

#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/height_field.hpp"
#include "sim/primitives.hpp"
#include "sim/sim_types.hpp"

namespace sextant::sim {

/// Where motion may go in a scene: a closed path through free space (a loop that can be followed
/// forever), how far it is from every obstacle, and the ground below it. Thread-safety: a plain
/// value.
struct SceneRoute {
  /// Corners of the loop in the ground plane (x, y), m; followed in order, last back to first.
  std::vector<Eigen::Vector2d> waypoints;
  /// m: radius of the arcs that round the path's corners.
  double corner_radius = 1.0;
  /// m: no solid comes closer than this to the path (horizontally, below ceiling_height).
  double clearance = 0.5;
  /// m/s: the fastest a sensor may move along the path here.
  double max_speed = 1.5;
  /// m above the ground: free height over the path (a drone flies below it).
  double ceiling_height = 2.8;
  /// The ground under the path; flat z = 0 unless the scene has a terrain.
  Terrain ground;
  /// Where on the lap a motion may start, as fractions of its length: [start_from, start_to]
  /// (the start is drawn uniformly in it; 0 and 1: anywhere).
  double start_from = 0.0;
  double start_to = 1.0;  ///< see start_from
};

/// A scene: solids, their acceleration grid and the route. Build it with Add(), then Finalize();
/// Cast/Contains are then const. Thread-safety: after Finalize(), every const method is safe to
/// call concurrently (the grid and solids are immutable).
class Scene {
 public:
  /// `cell_size` (m) of the ground-plane grid; a few times the typical solid's footprint.
  explicit Scene(std::string name, double cell_size = 2.0);
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  /// Adds a solid (before Finalize).
  void Add(std::unique_ptr<Primitive> primitive);
  template <typename T, typename... Args>
  void Emplace(Args&&... args) {
    Add(std::make_unique<T>(std::forward<Args>(args)...));
  }
  /// Builds the grid: solids larger than kMaxCellsPerPrimitive cells (and unbounded ones) are
  /// tested by every ray instead.
  void Finalize();

  /// The first hit along a unit ray within max_range; the normal faces the ray (the side seen).
  bool Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range,
            RayHit* hit) const;
  /// Cast by testing every solid, without the grid: the reference the grid must agree with.
  bool CastWithoutGrid(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                       double max_range, RayHit* hit) const;
  /// True when `point` is inside any solid.
  bool Contains(const Eigen::Vector3d& point) const;
  /// Cast as a CastFunction (refers to this scene: keep it alive).
  CastFunction AsCastFunction() const;

  const std::string& name() const { return name_; }
  std::size_t primitive_count() const { return primitives_.size(); }
  SceneRoute& route() { return route_; }
  const SceneRoute& route() const { return route_; }

  /// Solids covering more grid cells than this go to the every-ray list.
  static constexpr std::size_t kMaxCellsPerPrimitive = 256;

 private:
  struct Best;
  void TestList(const std::vector<std::uint32_t>& list, const Eigen::Vector3d& origin,
                const Eigen::Vector3d& direction, Best* best) const;
  bool Report(const Best& best, const Eigen::Vector3d& direction, RayHit* hit) const;
  void TraverseGrid(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, Best* best) const;

  std::string name_;
  double cell_size_;
  std::vector<std::unique_ptr<Primitive>> primitives_;
  std::vector<std::uint32_t> global_;             // tested by every ray
  std::vector<std::vector<std::uint32_t>> cells_;  // row-major nx × ny
  Eigen::Vector2d grid_min_ = Eigen::Vector2d::Zero();
  int nx_ = 0;
  int ny_ = 0;
  bool finalized_ = false;
  SceneRoute route_;
};

}  // namespace sextant::sim
