#pragma once
// The meridian profile of a constant-cross-section (CCS) disc cutter ring
// (DESIGN.md "Disc cutter") and the exact signed distance of a point to it.
//
// Frame: the (ρ, ζ) half-plane of the cutter. ρ ≥ 0 is the distance from the axle,
// ζ the coordinate along the axle measured from the disc's mid-plane. SI units (m,
// rad). The solid is symmetric in ζ; its half (ζ ≥ 0) is bounded by, from the tip
// inwards:
//   tip     ρ = R, 0 ≤ ζ ≤ ζ_c                      outward normal (1, 0)
//   fillet  circle of radius r_f about C = (R − r_f, ζ_c), tangent to the tip at
//           A = (R, ζ_c) and to the flank at B = C + r_f (sin α, cos α)
//   flank   the line through the sharp corner K = (R, T/2) with |ζ| growing by
//           tan α per unit decrease of ρ, from B down to D at depth H below the
//           tip: D = (R − H, T/2 + H tan α)       outward normal (sin α, cos α)
//   side    ζ = ζ_D = T/2 + H tan α, from D in to the axle   outward normal (0, 1)
// so below the hub depth H the solid is a plain disc of half-width ζ_D, which
// closes the shape (only the outer tens of mm ever touch rock).
// T is the width of the tip between the sharp corners K (where the tip line meets
// the flank lines): the reading under which r_f ≤ T/2, the models' invariant, is
// what makes the two fillets fit for every α ≥ 0. The fillet trims each corner K,
// so the flat that remains is 2ζ_c with
//   ζ_c = T/2 − r_f tan(π/4 − α/2) = T/2 − r_f (1 − sin α)/cos α.
// Invariants (checked on construction): R > 0, T > 0, 0 ≤ r_f ≤ T/2 (hence ζ_c ≥ 0:
// the two fillets never overlap), 0 ≤ α < π/2, r_f (1 − sin α) < H < R (a flank
// of positive length and a hub of positive radius). The section is convex.

namespace tbmdem::dem {

/// Closest profile point to a point of the (ρ, ζ) half-plane.
struct ProfilePoint {
  double rho = 0.0;          ///< closest point's distance from the axle, m
  double zeta = 0.0;         ///< its axial coordinate from the mid-plane, m
  double normal_rho = 0.0;   ///< unit outward normal of the solid there, ρ component
  double normal_zeta = 0.0;  ///< ... ζ component
  double distance = 0.0;     ///< signed distance from the point to the profile, m (< 0 inside the solid)
};

class DiscCutterProfile {
 public:
  /// radius R, tip width T (between the sharp corners), tip fillet radius r_f,
  /// flank half-angle α (rad, from the mid-plane), hub depth H below the tip (m).
  /// Throws InputError naming the field, its value and the allowed range.
  DiscCutterProfile(double radius, double tip_width, double tip_fillet_radius, double flank_half_angle,
                    double hub_depth);

  /// Closest point of the profile to (ρ, ζ), its outward normal and the signed
  /// distance: exact, closed form per piece (segments and arcs). A negative ρ is
  /// read as the point mirrored through the axle (the same meridian, other side).
  ProfilePoint closest(double rho, double zeta) const;
  /// Whether (ρ, ζ) lies in the solid (boundary included).
  bool contains(double rho, double zeta) const;
  /// A cheap lower bound on closest(ρ, ζ).distance outside the solid: the largest
  /// signed distance to the three half-planes that contain the solid (ρ ≤ R,
  /// |ζ| ≤ ζ_D, the sharp flank lines). Never above the true distance.
  double distance_lower_bound(double rho, double zeta) const;

  double max_radius() const { return radius_; }               ///< R, m
  double tip_width() const { return tip_width_; }             ///< T, m
  double fillet_radius() const { return fillet_; }            ///< r_f, m
  double flank_half_angle() const { return angle_; }          ///< α, rad
  double hub_depth() const { return hub_depth_; }             ///< H, m
  double hub_radius() const { return radius_ - hub_depth_; }  ///< R − H, m
  double max_half_width() const { return side_zeta_; }        ///< ζ_D = T/2 + H tan α, m
  /// ζ_c: half-width of the flat part of the tip left between the fillets, m.
  double flat_half_width() const { return fillet_centre_zeta_; }
  /// Fillet centre C (ρ, ζ ≥ 0), m.
  double fillet_centre_rho() const { return radius_ - fillet_; }
  double fillet_centre_zeta() const { return fillet_centre_zeta_; }
  /// Fillet–flank tangent point B (ρ, ζ ≥ 0), m.
  double flank_start_rho() const { return flank_start_rho_; }
  double flank_start_zeta() const { return flank_start_zeta_; }
  /// Depth below the tip where the fillet ends and the flank begins, r_f (1 − sin α), m.
  double fillet_depth() const { return radius_ - flank_start_rho_; }

  /// Half-width of the solid at `depth` below the tip (ρ = R − depth), m: the half
  /// width of the groove a cutter at penetration `depth` cuts. 0 above the tip
  /// (depth < 0); ζ_D below the hub depth.
  double half_width_at(double depth) const;

 private:
  double radius_, tip_width_, fillet_, angle_, hub_depth_;
  double sin_, cos_;                           // of α
  double fillet_centre_zeta_;                  // ζ_c
  double flank_start_rho_, flank_start_zeta_;  // B
  double side_zeta_;                           // ζ_D
  double flank_length_;                        // |D − B|
};

}  // namespace tbmdem::dem
