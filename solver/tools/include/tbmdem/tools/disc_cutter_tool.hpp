#pragma once
// The disc cutter as a rigid boundary of the DEM engine (DESIGN.md "Disc cutter"):
// a solid of revolution about its axle, the axle along y through the pivot (the
// axle's centre point, on the disc's mid-plane), with the meridian profile of a
// DiscCutterProfile. Sphere–cutter contact is the exact 2D distance from the
// sphere centre's (ρ, ζ) to that profile, no mesh.
//
// Frame (DESIGN.md "Frame and units"): cutting direction +x, axle y, up +z, SI.
// For the centre c, with r = c − pivot: ζ = r_y, ρ = |(r_x, r_z)|, azimuth unit
// vector e_ρ = (r_x, 0, r_z)/ρ (−z on the axle itself, where every azimuth is the
// same). The 3D closest point is pivot + ρ_q e_ρ + ζ_q ŷ and the outward normal
// n_ρ e_ρ + n_ζ ŷ: the closest point of a solid of revolution lies in the centre's
// meridian half-plane.
//
// Motion: the pivot translates at velocity v; the cutter spins at ω about it,
// ω ∥ ŷ. The surface moves at v + ω × (p − pivot); for a cutter rolling without
// slip on the rock below while it translates at v_x, its lowest point
// p = pivot − R ẑ must be at rest: v_x x̂ + ω_y ŷ × (−R ẑ) = (v_x − R ω_y) x̂ = 0,
// so ω_y = +v_x/R (ω along +y for a cut along +x: the top of the disc moves
// forward, the bottom backwards). set_rolling() sets both.
//
// A linear cutting machine's disc is not driven: it turns freely on its bearing, the
// rock's friction spinning it. set_free_spin() makes ω_y a degree of freedom,
//   I dω_y/dt = T_y − T_b,   T_b = c_b·|F|·R opposing the spin,
// T_y the rock's moment on the disc about its axle, |F| the rock's force on it, c_b the
// bearing's rolling-resistance coefficient: Coulomb-like, the bearing holds the disc
// still while |T_y| ≤ T_b and never reverses its spin (advance()). The disc's own
// rotational mode is left out of the time-step estimate: with the ring's inertia
// (~0.4 kg·m² for a 17-inch ring) and even a hundred rock contacts on its rim, its
// critical step (~1e-4 s) is about a thousand times the spheres' (~1e-7 s).

#include "tbmdem/engine/boundary.hpp"
#include "tbmdem/models/disc_cutter.hpp"
#include "tbmdem/tools/disc_cutter_profile.hpp"

namespace tbmdem::dem {

class DiscCutterTool final : public Boundary {
 public:
  /// Hub depth below the tip used when none is given, m: deeper than any
  /// penetration a cut reaches (≲ 20 mm), so the hub never matters.
  static constexpr double kDefaultHubDepth = 0.060;

  /// `axle_centre`: the point of the axle on the disc's mid-plane (the pivot), m.
  DiscCutterTool(std::string name, ContactLawPtr law, const Eigen::Vector3d& axle_centre,
                 const DiscCutterProfile& profile);

  /// The profile of a cutter preset, its hub `hub_depth` below the tip (m).
  /// Throws InputError if the preset's numbers do not make a profile.
  static DiscCutterProfile profile_from(const models::DiscCutter& cutter, double hub_depth);
  /// The same with the default hub depth, min(kDefaultHubDepth, R/2) (small rings).
  static DiscCutterProfile profile_from(const models::DiscCutter& cutter);

  SurfacePoint closest_point(const Eigen::Vector3d& centre) const override;
  /// Rejects spheres outside the three half-spaces that bound the ring (ρ ≤ R,
  /// |ζ| ≤ ζ_D, the flank cone) at once; only the rest pay for the exact distance.
  bool may_touch(const Eigen::Vector3d& centre, double radius, double range) const override;

  const DiscCutterProfile& profile() const { return profile_; }
  double radius() const { return profile_.max_radius(); }  ///< R, m
  /// The lowest point of the tip, pivot − R ẑ (at z = −p during a cut), m.
  Eigen::Vector3d lowest_point() const { return pivot() - radius() * Eigen::Vector3d::UnitZ(); }
  /// Spin ω_y that makes the lowest point roll without slip at translation speed
  /// v_x (m/s) along +x: ω_y = v_x/R, rad/s.
  double rolling_spin(double speed_x) const { return speed_x / radius(); }
  /// Sets the pivot's velocity (m/s) and the rolling spin ω = (0, v_x/R, 0) (the
  /// start of a free disc's spin too).
  void set_rolling(const Eigen::Vector3d& velocity);

  /// The spin about the axle becomes free: `inertia` kg·m² about the axle (> 0), the
  /// bearing's rolling-resistance coefficient c_b = T_b/(|F| R) (≥ 0).
  void set_free_spin(double inertia, double bearing_coefficient);
  bool free_spin() const { return spin_inertia_ > 0.0; }
  double spin_inertia() const { return spin_inertia_; }
  /// The bearing's torque for the rock's present load, N·m (T_b = c_b·|F|·R).
  double bearing_torque() const { return bearing_coefficient_ * loads().force.norm() * radius(); }
  /// Moves the pivot; a free disc's spin follows the rock's moment and the bearing.
  void advance(double dt) override;

  /// I of the ring about its axle, kg·m²: the profile's solid of revolution from the
  /// hub to the rim in steel (7850 kg/m³); the hub and bearing are left out.
  static double ring_inertia(const DiscCutterProfile& profile);

 private:
  DiscCutterProfile profile_;
  double spin_inertia_ = 0.0;  // kg·m²; 0: the spin is prescribed
  double bearing_coefficient_ = 0.0;
};

}  // namespace tbmdem::dem
