#include "tbmdem/scenes/container.hpp"

#include <algorithm>
#include <cmath>

#include "random.hpp"
#include "tbmdem/engine/pair_kinematics.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

BoxContainer::BoxContainer(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper) : lo_(lower), hi_(upper) {
  const char* names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    require_finite(std::string("box lower ") + names[k] + " (m)", lower[k]);
    require_positive(std::string("box size along ") + names[k] + " (m)", upper[k] - lower[k]);
  }
}

double BoxContainer::volume() const { return (hi_ - lo_).prod(); }

Eigen::Vector3d BoxContainer::sample(Random& random) const {
  Eigen::Vector3d p;
  for (int k = 0; k < 3; ++k) p[k] = random.uniform(lo_[k], hi_[k]);
  return p;
}

Eigen::Vector3d BoxContainer::confine(const Eigen::Vector3d& c, double r) const {
  Eigen::Vector3d p;
  for (int k = 0; k < 3; ++k) {
    const double a = lo_[k] + r, b = hi_[k] - r;
    p[k] = a <= b ? std::clamp(c[k], a, b) : 0.5 * (lo_[k] + hi_[k]);
  }
  return p;
}

double BoxContainer::protrusion(const Eigen::Vector3d& c, double r) const {
  double out = -INFINITY;
  for (int k = 0; k < 3; ++k) out = std::max({out, lo_[k] - (c[k] - r), (c[k] + r) - hi_[k]});
  return out;
}

std::string BoxContainer::describe() const {
  const Eigen::Vector3d s = hi_ - lo_;
  return "box " + format_number(s.x()) + " x " + format_number(s.y()) + " x " + format_number(s.z()) + " m";
}

CylinderContainer::CylinderContainer(const Eigen::Vector3d& base_centre, double radius, double height, int axis)
    : base_(base_centre), radius_(radius), height_(height), axis_(axis) {
  for (int k = 0; k < 3; ++k) require_finite("cylinder base centre (m)", base_centre[k]);
  require_positive("cylinder radius (m)", radius);
  require_positive("cylinder height (m)", height);
  require_in_range("cylinder axis (0 = x, 1 = y, 2 = z)", axis, 0, 2);
}

double CylinderContainer::volume() const { return kPi * radius_ * radius_ * height_; }

Eigen::Vector3d CylinderContainer::lower() const {
  Eigen::Vector3d p = base_ - Eigen::Vector3d::Constant(radius_);
  p[axis_] = base_[axis_];
  return p;
}

Eigen::Vector3d CylinderContainer::upper() const {
  Eigen::Vector3d p = base_ + Eigen::Vector3d::Constant(radius_);
  p[axis_] = base_[axis_] + height_;
  return p;
}

Eigen::Vector3d CylinderContainer::sample(Random& random) const {
  const int a = (axis_ + 1) % 3, b = (axis_ + 2) % 3;
  while (true) {
    const double u = random.uniform(-1.0, 1.0), v = random.uniform(-1.0, 1.0), w = random.uniform();
    if (u * u + v * v >= 1.0) continue;
    Eigen::Vector3d p = base_;
    p[a] += u * radius_;
    p[b] += v * radius_;
    p[axis_] += w * height_;
    return p;
  }
}

Eigen::Vector3d CylinderContainer::confine(const Eigen::Vector3d& c, double r) const {
  const int a = (axis_ + 1) % 3, b = (axis_ + 2) % 3;
  Eigen::Vector3d p = c;
  const double lo = base_[axis_] + r, hi = base_[axis_] + height_ - r;
  p[axis_] = lo <= hi ? std::clamp(c[axis_], lo, hi) : base_[axis_] + 0.5 * height_;
  const double du = c[a] - base_[a], dv = c[b] - base_[b];
  const double rho = std::sqrt(du * du + dv * dv), room = std::max(radius_ - r, 0.0);
  if (rho > room) {
    const double f = rho > 0.0 ? room / rho : 0.0;
    p[a] = base_[a] + du * f;
    p[b] = base_[b] + dv * f;
  }
  return p;
}

double CylinderContainer::protrusion(const Eigen::Vector3d& c, double r) const {
  const int a = (axis_ + 1) % 3, b = (axis_ + 2) % 3;
  const double du = c[a] - base_[a], dv = c[b] - base_[b];
  const double radial = std::sqrt(du * du + dv * dv) + r - radius_;
  const double axial = std::max(base_[axis_] - (c[axis_] - r), (c[axis_] + r) - (base_[axis_] + height_));
  return std::max(radial, axial);
}

std::string CylinderContainer::describe() const {
  return "cylinder of diameter " + format_number(2.0 * radius_) + " m and height " + format_number(height_) + " m";
}

}  // namespace tbmdem::dem
