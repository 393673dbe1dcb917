#pragma once
// Shapes a packing fills: a box (the cutting block), a cylinder (UCS specimen,
// Brazilian disc). Each can say its volume, sample a point inside, and move a
// sphere centre to the nearest place where the whole sphere is inside.

#include <Eigen/Core>
#include <string>

namespace tbmdem::dem {

class Random;

class Container {
 public:
  virtual ~Container() = default;
  virtual double volume() const = 0;          ///< m³
  virtual Eigen::Vector3d lower() const = 0;  ///< bounding box, m
  virtual Eigen::Vector3d upper() const = 0;
  virtual Eigen::Vector3d sample(Random& random) const = 0;  ///< uniform point inside
  /// Nearest centre to `c` at which a sphere of radius r lies wholly inside.
  virtual Eigen::Vector3d confine(const Eigen::Vector3d& c, double r) const = 0;
  /// How far (m) a sphere of radius r at c sticks out of the container (≤ 0: inside).
  virtual double protrusion(const Eigen::Vector3d& c, double r) const = 0;
  virtual std::string describe() const = 0;
};

/// Axis-aligned box [lower, upper].
class BoxContainer final : public Container {
 public:
  BoxContainer(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper);
  double volume() const override;
  Eigen::Vector3d lower() const override { return lo_; }
  Eigen::Vector3d upper() const override { return hi_; }
  Eigen::Vector3d sample(Random& random) const override;
  Eigen::Vector3d confine(const Eigen::Vector3d& c, double r) const override;
  double protrusion(const Eigen::Vector3d& c, double r) const override;
  std::string describe() const override;

 private:
  Eigen::Vector3d lo_, hi_;
};

/// Circular cylinder with its axis along `axis` (0 = x, 1 = y, 2 = z) through
/// `base_centre`, from the base to base + height along the axis.
class CylinderContainer final : public Container {
 public:
  CylinderContainer(const Eigen::Vector3d& base_centre, double radius, double height, int axis = 2);
  double volume() const override;
  Eigen::Vector3d lower() const override;
  Eigen::Vector3d upper() const override;
  Eigen::Vector3d sample(Random& random) const override;
  Eigen::Vector3d confine(const Eigen::Vector3d& c, double r) const override;
  double protrusion(const Eigen::Vector3d& c, double r) const override;
  std::string describe() const override;
  double radius() const { return radius_; }
  double height() const { return height_; }
  int axis() const { return axis_; }

 private:
  Eigen::Vector3d base_;
  double radius_, height_;
  int axis_;
};

}  // namespace tbmdem::dem
