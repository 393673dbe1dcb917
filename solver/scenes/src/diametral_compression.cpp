#include "diametral_compression.hpp"

#include "tbmdem/engine/pair_kinematics.hpp"

namespace tbmdem::dem {

namespace {
constexpr int kSimpsonIntervals = 256;  // even; the field is smooth away from the load points
}

void DiametralCompression::unit_stress(double x, double z, double& sx, double& sz) const {
  const double R = radius_;
  const double a = R - z, b = R + z;
  const double r1_2 = x * x + a * a, r2_2 = x * x + b * b;
  const double r1_4 = r1_2 * r1_2, r2_4 = r2_2 * r2_2;
  const double k = -2.0 / (kPi * thickness_);
  sx = k * (x * x * a / r1_4 + x * x * b / r2_4 - 0.5 / R);
  sz = k * (a * a * a / r1_4 + b * b * b / r2_4 - 0.5 / R);
}

void DiametralCompression::unit_displacement_integrals(double x, double z, double& ix, double& iz) const {
  const double h = x / kSimpsonIntervals;
  ix = iz = 0.0;
  for (int k = 0; k <= kSimpsonIntervals; ++k) {
    const double w = (k == 0 || k == kSimpsonIntervals) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    double sx, sz;
    unit_stress(k * h, z, sx, sz);
    ix += w * sx;
    iz += w * sz;
  }
  ix *= h / 3.0;
  iz *= h / 3.0;
}

}  // namespace tbmdem::dem
