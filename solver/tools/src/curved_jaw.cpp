#include "curved_jaw.hpp"

#include <cmath>

#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

CurvedJaw::CurvedJaw(std::string name, ContactLawPtr law, const Eigen::Vector3d& axis_point,
                     const Eigen::Vector3d& axis, const Eigen::Vector3d& facing, double radius, double half_angle)
    : Boundary(std::move(name), std::move(law), axis_point), radius_(radius) {
  require_positive("jaw radius (m)", radius);
  require_in_range("jaw half angle (rad)", half_angle, 0.0, 1.5, false, true);
  if (!(axis.norm() > 0.0)) throw InputError("jaw " + this->name() + " axis has zero length: it must be a direction.");
  axis_ = axis.normalized();
  facing_ = (facing - facing.dot(axis_) * axis_);
  if (!(facing_.norm() > 0.0))
    throw InputError("jaw " + this->name() + " facing direction is parallel to its axis: it must be across it.");
  facing_.normalize();
  cos_half_angle_ = std::cos(half_angle);
}

SurfacePoint CurvedJaw::closest_point(const Eigen::Vector3d& c) const {
  const Eigen::Vector3d rel = c - pivot();
  const Eigen::Vector3d radial = rel - rel.dot(axis_) * axis_;
  const double rho = radial.norm();
  // Outside the jaw's arc (or on the axis) nothing is near: report the surface far away.
  if (!(rho > 0.0) || radial.dot(facing_) < cos_half_angle_ * rho)
    return {c + facing_ * (2.0 * radius_), facing_, 2.0 * radius_};
  const Eigen::Vector3d out = radial / rho;
  return {c + (radius_ - rho) * out, out, radius_ - rho};
}

bool CurvedJaw::may_touch(const Eigen::Vector3d& c, double r, double range) const {
  return closest_point(c).distance < r + range;
}

}  // namespace tbmdem::dem
