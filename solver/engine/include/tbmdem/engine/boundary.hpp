#pragma once
// Rigid boundaries the spheres touch: walls, platens, and later the disc cutter.
// A boundary is a surface with a rigid motion (translation of its pivot, spin
// about it) and its own contact law. It answers one question: the closest point
// of its surface to a sphere centre.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "tbmdem/engine/contact_law.hpp"

namespace tbmdem::dem {

/// Closest point of a boundary surface to a sphere centre.
struct SurfacePoint {
  Eigen::Vector3d point;   ///< on the surface, m
  Eigen::Vector3d normal;  ///< unit, from the sphere centre towards the surface
  double distance;         ///< centre to surface along `normal`, m (< 0: centre inside the solid)
};

/// Loads the spheres put on a boundary during the last step.
struct BoundaryLoads {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< on the boundary, N
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  ///< on the boundary about its pivot, N·m
  std::size_t contacts = 0;                          ///< spheres touching it
  double work = 0.0;                                 ///< cumulative work the boundary did on the spheres, J
};

/// Everything of a boundary that evolves during a run: what a checkpoint saves
/// (checkpoint.hpp). The shape and the law are the constructor's and are not part of it.
struct BoundaryState {
  Eigen::Vector3d pivot, pivot_at_build, velocity, angular_velocity;
  BoundaryLoads loads;
  bool wakes_sleepers = true;
};

class Boundary {
 public:
  static constexpr double kMovedFar = 1e6;  ///< m: forces a contact-list rebuild after move_to
  Boundary(std::string name, ContactLawPtr law, const Eigen::Vector3d& pivot);
  virtual ~Boundary() = default;

  virtual SurfacePoint closest_point(const Eigen::Vector3d& centre) const = 0;
  /// Whether a sphere of radius r at `centre` may touch the surface within `range` (m).
  /// Default: the exact distance; shapes may answer faster with a bounding volume.
  virtual bool may_touch(const Eigen::Vector3d& centre, double radius, double range) const;

  const std::string& name() const { return name_; }
  const ContactLaw& law() const { return *law_; }
  const Eigen::Vector3d& pivot() const { return pivot_; }
  const Eigen::Vector3d& velocity() const { return velocity_; }
  const Eigen::Vector3d& angular_velocity() const { return angular_velocity_; }
  void set_velocity(const Eigen::Vector3d& v) { velocity_ = v; }
  void set_angular_velocity(const Eigen::Vector3d& w) { angular_velocity_ = w; }
  /// Velocity of the surface point `p`, m/s.
  Eigen::Vector3d surface_velocity(const Eigen::Vector3d& p) const {
    return velocity_ + angular_velocity_.cross(p - pivot_);
  }
  /// Moves the pivot by v·dt; the shape follows. Rotation is about the pivot and,
  /// for the shapes here (planes, discs about their axle), leaves the surface in place.
  virtual void advance(double dt) { pivot_ += velocity_ * dt; }
  /// Puts the pivot at `p` at once (e.g. the cutter lifted and set down for the next
  /// pass); the next step rebuilds this boundary's contact list.
  void move_to(const Eigen::Vector3d& p) {
    pivot_ = p;
    pivot_at_build_ = p + Eigen::Vector3d::Constant(kMovedFar);
  }
  /// Distance the pivot moved since the last neighbour build, m.
  double moved_since_build() const { return (pivot_ - pivot_at_build_).norm(); }
  void mark_neighbour_build() { pivot_at_build_ = pivot_; }

  /// Whether sleeping spheres near this boundary wake (SleepOptions::wake_distance).
  bool wakes_sleepers() const { return wakes_sleepers_; }
  void set_wakes_sleepers(bool w) { wakes_sleepers_ = w; }

  const BoundaryLoads& loads() const { return loads_; }
  BoundaryLoads& mutable_loads() { return loads_; }
  /// The evolving state, and putting it back bit for bit (checkpoints). A shape that
  /// adds evolving state of its own must add it to BoundaryState.
  BoundaryState state() const {
    return {pivot_, pivot_at_build_, velocity_, angular_velocity_, loads_, wakes_sleepers_};
  }
  void set_state(const BoundaryState& s) {
    pivot_ = s.pivot;
    pivot_at_build_ = s.pivot_at_build;
    velocity_ = s.velocity;
    angular_velocity_ = s.angular_velocity;
    loads_ = s.loads;
    wakes_sleepers_ = s.wakes_sleepers;
  }

 private:
  std::string name_;
  ContactLawPtr law_;
  Eigen::Vector3d pivot_;
  Eigen::Vector3d pivot_at_build_;
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_ = Eigen::Vector3d::Zero();
  BoundaryLoads loads_;
  bool wakes_sleepers_ = true;
};

/// Infinite plane through `point` (the pivot); spheres live on the side `normal` points to.
class PlanarWall final : public Boundary {
 public:
  PlanarWall(std::string name, ContactLawPtr law, const Eigen::Vector3d& point, const Eigen::Vector3d& normal);
  SurfacePoint closest_point(const Eigen::Vector3d& centre) const override;
  const Eigen::Vector3d& normal() const { return normal_; }

 private:
  Eigen::Vector3d normal_;
};

}  // namespace tbmdem::dem
