#include "tbmdem/engine/boundary.hpp"

#include <utility>

#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

Boundary::Boundary(std::string name, ContactLawPtr law, const Eigen::Vector3d& pivot)
    : name_(std::move(name)), law_(std::move(law)), pivot_(pivot), pivot_at_build_(pivot) {
  if (!law_) throw InputError("boundary " + name_ + " has no contact law: it must be given one.");
  for (int k = 0; k < 3; ++k)
    require_finite("boundary " + name_ + " position[" + std::to_string(k) + "] (m)", pivot[k]);
}

bool Boundary::may_touch(const Eigen::Vector3d& centre, double radius, double range) const {
  return closest_point(centre).distance < radius + range;
}

PlanarWall::PlanarWall(std::string name, ContactLawPtr law, const Eigen::Vector3d& point, const Eigen::Vector3d& normal)
    : Boundary(std::move(name), std::move(law), point) {
  const double length = normal.norm();
  if (!(length > 0.0) || !std::isfinite(length))
    throw InputError("wall " + this->name() + " normal has length " + format_number(length) +
                     ": it must be a finite, non-zero vector.");
  normal_ = normal / length;
}

SurfacePoint PlanarWall::closest_point(const Eigen::Vector3d& centre) const {
  const double s = (centre - pivot()).dot(normal_);
  return {centre - s * normal_, -normal_, s};
}

}  // namespace tbmdem::dem
