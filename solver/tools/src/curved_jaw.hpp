#pragma once
// A curved loading jaw (ISRM suggested method for the Brazilian test): a concave
// circular-cylindrical surface of radius R_j (1.5 × the disc radius) whose axis is
// parallel to the disc's, spanning ±half_angle about its loading direction. The
// spheres live inside the cylinder. The pivot is the jaw's axis point.

#include "tbmdem/engine/boundary.hpp"

namespace tbmdem::dem {

class CurvedJaw final : public Boundary {
 public:
  /// `axis_point`: a point of the jaw's cylinder axis; `axis`: its direction;
  /// `facing`: unit direction from the axis to the middle of the jaw's arc (the
  /// direction the jaw pushes from, e.g. +z for the upper jaw); radius R_j, m;
  /// half_angle of the arc, rad.
  CurvedJaw(std::string name, ContactLawPtr law, const Eigen::Vector3d& axis_point, const Eigen::Vector3d& axis,
            const Eigen::Vector3d& facing, double radius, double half_angle);
  SurfacePoint closest_point(const Eigen::Vector3d& centre) const override;
  bool may_touch(const Eigen::Vector3d& centre, double radius, double range) const override;

 private:
  Eigen::Vector3d axis_, facing_;
  double radius_, cos_half_angle_;
};

}  // namespace tbmdem::dem
