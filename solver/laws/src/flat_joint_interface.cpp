#include "tbmdem/laws/flat_joint_interface.hpp"

#include <cmath>

#include "tbmdem/engine/pair_kinematics.hpp"

namespace tbmdem::dem {

FlatJointInterface::FlatJointInterface(int radial, int around) : radial_(radial), around_(around) {
  const double span = 2.0 * kPi / around;  // Δ, rad
  // Centroid of an annular sector [a, b] × [φ0, φ0 + Δ]: radius (2/3)(b³ − a³)/(b² − a²)·sin(Δ/2)/(Δ/2)
  // on the bisector φ0 + Δ/2.
  const double chord = std::sin(0.5 * span) / (0.5 * span);
  for (int ring = 0; ring < radial; ++ring) {
    const double a = double(ring) / radial, b = double(ring + 1) / radial;
    const double radius = 2.0 / 3.0 * (b * b * b - a * a * a) / (b * b - a * a) * chord;
    for (int sector = 0; sector < around; ++sector) {
      const double angle = (sector + 0.5) * span;
      x_.push_back(radius * std::cos(angle));
      y_.push_back(radius * std::sin(angle));
      fraction_.push_back((b * b - a * a) / around);
    }
  }
}

int FlatJointInterface::mirrored(int k) const {
  const int ring = k / around_, sector = k % around_;
  return ring * around_ + (around_ - 1 - sector);
}

}  // namespace tbmdem::dem
