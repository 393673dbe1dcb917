#pragma once
// Spheres: what a user describes (SphereSpec) and how the engine stores them
// (ParticleArrays, structure of arrays). SI units throughout: m, kg, s, N.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace tbmdem::dem {

/// How a sphere moves. Free spheres follow Newton (paper eqs. 7–10); fixed ones
/// never move; prescribed ones move at their given velocity and spin. Removed ones
/// (spheres ejected from the domain) take part in nothing any more.
enum class Motion : std::uint8_t { Free = 0, Fixed = 1, Prescribed = 2, Removed = 3 };

/// One sphere as the user describes it.
struct SphereSpec {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< centre, m
  double radius = 0.0;                                 ///< m, > 0
  double density = 0.0;                                ///< kg/m³, > 0: m = ρ·4/3·π·r³, I = 2/5·m·r²
  Motion motion = Motion::Free;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< m/s (kept constant if Prescribed)
  Eigen::Vector3d spin = Eigen::Vector3d::Zero();      ///< rad/s (kept constant if Prescribed)
};

/// Checks one sphere; throws InputError naming sphere `index` and the bad field.
void validate_sphere(const SphereSpec& sphere, std::size_t index);

/// Structure-of-arrays storage. The engine re-sorts particles spatially; `id`
/// maps each slot back to the index the user gave it.
struct ParticleArrays {
  std::vector<double> x, y, z;              ///< centre, m
  std::vector<double> vx, vy, vz;           ///< velocity at the last half step, m/s
  std::vector<double> wx, wy, wz;           ///< angular velocity at the last half step, rad/s
  std::vector<double> fx, fy, fz;           ///< total force of the current step, N
  std::vector<double> tx, ty, tz;           ///< total torque of the current step, N·m
  std::vector<double> radius;               ///< m
  std::vector<double> mass;                 ///< kg
  std::vector<double> inv_mass;             ///< 1/kg
  std::vector<double> inv_inertia;          ///< 1/(kg·m²)
  std::vector<double> x_ref, y_ref, z_ref;  ///< centre at the last neighbour rebuild, m
  std::vector<std::uint32_t> id;            ///< the user's index of this sphere
  std::vector<std::uint8_t> motion;         ///< Motion as a byte
  std::vector<std::uint8_t> asleep;         ///< 1: a free sphere at rest, not integrated (SleepOptions)
  std::vector<std::uint16_t> calm;          ///< sleep checks in a row it was found at rest

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  /// Reorders every array so that new slot k holds old slot order[k].
  void permute(const std::vector<std::uint32_t>& order);
  /// Bytes held by the arrays (capacity), for memory reports.
  std::size_t bytes() const;
};

}  // namespace tbmdem::dem
