#pragma once
// Small scenes and closed-form helpers shared by the solver's physics tests.
// SI units throughout (m, kg, s, N). Scenes are kept small (at most a few thousand
// spheres) so that every test runs in seconds, also under the sanitizers.

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "tbmdem/engine/particles.hpp"
#include "tbmdem/engine/simulation.hpp"
#include "tbmdem/laws/contact_laws.hpp"
#include "tbmdem/scenes/container.hpp"
#include "tbmdem/scenes/packing.hpp"

namespace tbmdem::dem::test {

/// Granite-like density, kg/m³.
inline constexpr double kRockDensity = 2650.0;
/// A bond or contact strength no test load reaches, Pa.
inline constexpr double kUnbreakable = 1e15;

/// m = ρ·4/3·π·r³.
inline double sphere_mass(double radius, double density = kRockDensity) {
  return density * 4.0 / 3.0 * kPi * radius * radius * radius;
}
/// I = 2/5·m·r².
inline double sphere_inertia(double radius, double density = kRockDensity) {
  return 0.4 * sphere_mass(radius, density) * radius * radius;
}
/// k_n = E_c·π r_min²/L (DESIGN.md "Physics").
inline double normal_stiffness(double youngs_modulus, double contact_radius, double length) {
  return youngs_modulus * kPi * contact_radius * contact_radius / length;
}

inline SphereSpec make_sphere(const Eigen::Vector3d& position, double radius, double density = kRockDensity,
                              Motion motion = Motion::Free, const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero(),
                              const Eigen::Vector3d& spin = Eigen::Vector3d::Zero()) {
  SphereSpec s;
  s.position = position;
  s.radius = radius;
  s.density = density;
  s.motion = motion;
  s.velocity = velocity;
  s.spin = spin;
  return s;
}

/// Bonded law that never breaks: E_c, k_t/k_n for bonds and contacts alike.
inline ContactLawPtr unbreakable_bond_law(double youngs_modulus, double stiffness_ratio, double friction = 0.5,
                                          double damping_ratio = 0.0) {
  return make_elastic_brittle_law({youngs_modulus, stiffness_ratio, kUnbreakable, kUnbreakable},
                                  {youngs_modulus, stiffness_ratio, friction}, {damping_ratio});
}

/// Moment-carrying bonds (parallel-bond, λ = 1) with the benchmark's micro-parameters
/// (benchmark_granite_law: E_c 60 GPa, k_t/k_n 0.3, σ_b 40 MPa, τ_b 80 MPa, μ 0.879, damping 0.05).
inline ContactLawPtr benchmark_parallel_bond_law() {
  return make_contact_law("parallel-bond", {{"youngs_modulus_Pa", 60e9},
                                            {"stiffness_ratio", 0.3},
                                            {"tensile_strength_Pa", 40e6},
                                            {"shear_strength_Pa", 80e6},
                                            {"friction", 0.879},
                                            {"damping_ratio", 0.05}});
}

/// Flat joints (2 × 4 elements, λ_F = 1, every joint bonded) with the benchmark's strengths
/// (E_c 60 GPa, k_s/k_n 0.3, σ_b 40 MPa, c 80 MPa, tan φ_b 0.5, μ 0.879, damping 0.05).
inline ContactLawPtr benchmark_flat_joint_law(double bonded_fraction = 1.0) {
  return make_contact_law("flat-joint", {{"youngs_modulus_Pa", 60e9},
                                         {"stiffness_ratio", 0.3},
                                         {"tensile_strength_Pa", 40e6},
                                         {"shear_strength_Pa", 80e6},
                                         {"bond_friction_coefficient", 0.5},
                                         {"joint_elements_radial", 2},
                                         {"joint_elements_around", 4},
                                         {"bonded_fraction", bonded_fraction},
                                         {"friction", 0.879},
                                         {"damping_ratio", 0.05}});
}

/// A dense random packing of about `count` spheres (mean radius r, ±10 %) in a cube
/// at porosity 0.4, reproducible for a seed.
inline Packing cube_packing(std::size_t count, double mean_radius, std::uint64_t seed = 7) {
  PackingOptions o;
  o.radii = {mean_radius, 0.1};
  o.porosity = 0.4;
  o.seed = seed;
  const double mean_volume =
      4.0 / 3.0 * kPi * std::pow(mean_radius, 3) * (1.0 + o.radii.relative_spread * o.radii.relative_spread);
  const double side = std::cbrt(double(count) * mean_volume / (1.0 - o.porosity));
  return generate_packing(BoxContainer(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(side)), o);
}

/// Uniform random velocities (components in ±speed) and spins (components in
/// ±speed/r), from a fixed seed: a reproducible thermal state for a block.
inline void randomize_motion(std::vector<SphereSpec>& spheres, double speed, std::uint32_t seed = 11) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto& s : spheres) {
    s.velocity = speed * Eigen::Vector3d(u(random), u(random), u(random));
    s.spin = speed / s.radius * Eigen::Vector3d(u(random), u(random), u(random));
  }
}

/// Upward zero crossings of a sampled signal, interpolated linearly in time.
class ZeroCrossings {
 public:
  void add(double time, double value) {
    if (has_last_ && last_value_ < 0.0 && value >= 0.0)
      times_.push_back(time - (time - last_time_) * value / (value - last_value_));
    last_time_ = time;
    last_value_ = value;
    has_last_ = true;
  }
  const std::vector<double>& times() const { return times_; }
  /// Mean period between the first and the last crossing, s.
  double period() const { return (times_.back() - times_.front()) / double(times_.size() - 1); }

 private:
  std::vector<double> times_;
  double last_time_ = 0.0, last_value_ = 0.0;
  bool has_last_ = false;
};

}  // namespace tbmdem::dem::test
