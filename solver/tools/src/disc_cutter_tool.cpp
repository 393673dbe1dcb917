#include "tbmdem/tools/disc_cutter_tool.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

namespace {
/// Relative slack on the exact test in may_touch, so that the rounding of the
/// distance (~1e-16 R) can never drop a sphere whose true distance is just inside.
constexpr double kMayTouchSlack = 1e-9;
}  // namespace

DiscCutterTool::DiscCutterTool(std::string name, ContactLawPtr law, const Eigen::Vector3d& axle_centre,
                               const DiscCutterProfile& profile)
    : Boundary(std::move(name), std::move(law), axle_centre), profile_(profile) {}

DiscCutterProfile DiscCutterTool::profile_from(const models::DiscCutter& cutter, double hub_depth) {
  return DiscCutterProfile(cutter.radius(), cutter.tip_width, cutter.tip_fillet_radius, cutter.flank_half_angle,
                           hub_depth);
}

DiscCutterProfile DiscCutterTool::profile_from(const models::DiscCutter& cutter) {
  return profile_from(cutter, std::min(kDefaultHubDepth, 0.5 * cutter.radius()));
}

SurfacePoint DiscCutterTool::closest_point(const Eigen::Vector3d& c) const {
  const Eigen::Vector3d r = c - pivot();
  const double rho = std::sqrt(r.x() * r.x() + r.z() * r.z());
  // On the axle every meridian is the same; −z (towards the rock) is as good as any.
  const Eigen::Vector3d e = rho > 0.0 ? Eigen::Vector3d(r.x() / rho, 0.0, r.z() / rho) : Eigen::Vector3d(0, 0, -1);
  const ProfilePoint q = profile_.closest(rho, r.y());
  const Eigen::Vector3d point = pivot() + q.rho * e + q.zeta * Eigen::Vector3d::UnitY();
  const Eigen::Vector3d outward = q.normal_rho * e + q.normal_zeta * Eigen::Vector3d::UnitY();
  // The engine's normal points from the sphere centre into the solid, whatever the side.
  return {point, -outward, q.distance};
}

bool DiscCutterTool::may_touch(const Eigen::Vector3d& c, double radius, double range) const {
  const double reach = radius + range;
  const Eigen::Vector3d r = c - pivot();
  const double rho = std::sqrt(r.x() * r.x() + r.z() * r.z());
  // The solid lies in each half-space of the bound, so the distance to any of them
  // is a lower bound on the distance to the solid: far spheres stop here.
  if (profile_.distance_lower_bound(rho, r.y()) >= reach) return false;
  return profile_.closest(rho, r.y()).distance < reach + kMayTouchSlack * profile_.max_radius();
}

void DiscCutterTool::set_free_spin(double inertia, double bearing_coefficient) {
  require_positive("disc spin inertia (kg m^2)", inertia);
  require_in_range("bearing rolling-resistance coefficient", bearing_coefficient, 0.0, 1.0);
  spin_inertia_ = inertia;
  bearing_coefficient_ = bearing_coefficient;
}

void DiscCutterTool::advance(double dt) {
  Boundary::advance(dt);
  if (!free_spin()) return;
  // Semi-implicit like the spheres: the moment of this step's forces, then the
  // bearing's Coulomb-like drag, which brings the spin to rest but never reverses it.
  double w = angular_velocity().y() + dt * loads().torque.y() / spin_inertia_;
  const double drag = dt * bearing_torque() / spin_inertia_;
  w = std::abs(w) <= drag ? 0.0 : w - std::copysign(drag, w);
  set_angular_velocity(Eigen::Vector3d(0.0, w, 0.0));
}

double DiscCutterTool::ring_inertia(const DiscCutterProfile& profile) {
  constexpr double kSteelDensity = 7850.0;  // kg/m³
  constexpr int kSlices = 400;
  const double R = profile.max_radius(), hub = profile.hub_depth();
  double inertia = 0.0;
  for (int k = 0; k < kSlices; ++k) {  // midpoint rule over rings of radius ρ
    const double depth = (k + 0.5) * hub / kSlices, rho = R - depth;
    const double width = 2.0 * profile.half_width_at(depth);
    inertia += 2.0 * kPi * rho * rho * rho * width * (hub / kSlices);
  }
  return kSteelDensity * inertia;
}

void DiscCutterTool::set_rolling(const Eigen::Vector3d& velocity) {
  set_velocity(velocity);
  set_angular_velocity(Eigen::Vector3d(0.0, rolling_spin(velocity.x()), 0.0));
}

}  // namespace tbmdem::dem
