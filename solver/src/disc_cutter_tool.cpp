#include "tbmdem/dem/disc_cutter_tool.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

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

void DiscCutterTool::set_rolling(const Eigen::Vector3d& velocity) {
  set_velocity(velocity);
  set_angular_velocity(Eigen::Vector3d(0.0, rolling_spin(velocity.x()), 0.0));
}

}  // namespace tbmdem::dem
