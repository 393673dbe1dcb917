#include "tbmdem/tools/disc_cutter_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

namespace {
constexpr double kHalfPi = 1.57079632679489661923;

/// One piece's answer in the ζ ≥ 0 half, before the sign is known.
struct Candidate {
  double rho, zeta;  // closest point of the piece, m
  double nr, nz;     // the piece's outward normal there
  double distance2;  // squared distance, m² (one square root at the end, for the winner)
  bool corner;       // the point is a sharp corner of the profile (a convex vertex):
                     // outside, the normal is then the direction to the point
};

/// Closest point of the segment a + s·e, s ∈ [0, length] (e unit), with outward
/// normal n. `sharp_start`/`sharp_end`: whether that end is a sharp corner of the
/// profile. A smooth end (shared with an arc, or the mid-plane and axle where the
/// mirror image continues the piece) keeps the piece's normal: the neighbour
/// answers that region, and a tie must not turn the normal.
Candidate segment(double pr, double pz, double ar, double az, double er, double ez, double length, double nr, double nz,
                  bool sharp_start, bool sharp_end) {
  const double s = (pr - ar) * er + (pz - az) * ez;
  const double t = std::clamp(s, 0.0, length);
  const double qr = ar + t * er, qz = az + t * ez;
  const double dr = pr - qr, dz = pz - qz;
  return {qr, qz, nr, nz, dr * dr + dz * dz, (sharp_start && s < 0.0) || (sharp_end && s > length)};
}
}  // namespace

DiscCutterProfile::DiscCutterProfile(double radius, double tip_width, double tip_fillet_radius, double flank_half_angle,
                                     double hub_depth)
    : radius_(radius),
      tip_width_(tip_width),
      fillet_(tip_fillet_radius),
      angle_(flank_half_angle),
      hub_depth_(hub_depth) {
  require_positive("disc cutter radius (m)", radius);
  require_positive("disc cutter tip width (m)", tip_width);
  require_non_negative("disc cutter tip fillet radius (m)", tip_fillet_radius);
  // Two fillets wider than the tip would overlap: there would be no tip to round.
  if (!(tip_fillet_radius <= 0.5 * tip_width))
    throw InputError("disc cutter tip fillet radius (m) = " + format_number(tip_fillet_radius) +
                     " is not allowed: it must be at most half the tip width, " + format_number(0.5 * tip_width) + ".");
  // At 90° the flanks would be parallel to the tip: no ring.
  require_in_range("disc cutter flank half-angle (rad)", flank_half_angle, 0.0, kHalfPi, true, false);
  sin_ = std::sin(flank_half_angle);
  cos_ = std::cos(flank_half_angle);
  // The flank must begin above the hub (positive length) and the hub must not
  // reach through the axle.
  const double fillet_depth = tip_fillet_radius * (1.0 - sin_);
  require_in_range("disc cutter hub depth below the tip (m)", hub_depth, fillet_depth, radius, false, false);

  // Fillet tangent to the tip line ρ = R and to the flank line through the sharp
  // corner K = (R, T/2): its centre is r_f inside both lines. On the tip's inner
  // offset ρ = R − r_f, the flank's inner offset (ρ − R) sin α + (ζ − T/2) cos α = −r_f
  // gives ζ_c = T/2 − r_f (1 − sin α)/cos α = T/2 − r_f tan(π/4 − α/2).
  fillet_centre_zeta_ = 0.5 * tip_width - tip_fillet_radius * (1.0 - sin_) / cos_;
  // r_f ≤ T/2 and tan(π/4 − α/2) ≤ 1 keep ζ_c ≥ 0; clamp the rounding when r_f = T/2, α = 0.
  fillet_centre_zeta_ = std::max(fillet_centre_zeta_, 0.0);
  flank_start_rho_ = radius - tip_fillet_radius + tip_fillet_radius * sin_;
  flank_start_zeta_ = fillet_centre_zeta_ + tip_fillet_radius * cos_;
  side_zeta_ = 0.5 * tip_width + hub_depth * std::tan(flank_half_angle);
  // Along the flank direction (−cos α, sin α) from B to D; ρ_B − ρ_D = H − r_f(1 − sin α) > 0.
  flank_length_ = (hub_depth - fillet_depth) / cos_;
}

bool DiscCutterProfile::contains(double rho, double zeta) const {
  const double p = std::abs(rho), z = std::abs(zeta);
  if (p > radius_ || z > side_zeta_) return false;
  if ((p - radius_) * sin_ + (z - 0.5 * tip_width_) * cos_ > 0.0) return false;  // beyond the flank line
  // Inside the sharp section: trimmed only in the corner the fillet rounds, i.e.
  // in the wedge of the arc seen from its centre C and farther than r_f from C.
  const double wr = p - (radius_ - fillet_), wz = z - fillet_centre_zeta_;
  const bool in_wedge = wz >= 0.0 && wr * cos_ - wz * sin_ >= 0.0;
  return !(in_wedge && wr * wr + wz * wz > fillet_ * fillet_);
}

double DiscCutterProfile::distance_lower_bound(double rho, double zeta) const {
  const double p = std::abs(rho), z = std::abs(zeta);
  const double flank = (p - radius_) * sin_ + (z - 0.5 * tip_width_) * cos_;
  return std::max({p - radius_, z - side_zeta_, flank});
}

ProfilePoint DiscCutterProfile::closest(double rho, double zeta) const {
  // Work in the quadrant ρ ≥ 0, ζ ≥ 0 and mirror back: the section is symmetric in ζ
  // and, as a solid of revolution, in ρ. A point of that quadrant is never closer
  // to a mirrored piece than to its own.
  const double rs = rho < 0.0 ? -1.0 : 1.0, zs = zeta < 0.0 ? -1.0 : 1.0;
  const double p = std::abs(rho), z = std::abs(zeta);
  const double rc = radius_ - fillet_;     // fillet centre ρ
  const double rd = radius_ - hub_depth_;  // hub corner D

  Candidate best{0.0, 0.0, 0.0, 0.0, std::numeric_limits<double>::infinity(), false};
  auto consider = [&best](const Candidate& c) {
    if (c.distance2 < best.distance2) best = c;
  };

  // Tip: ρ = R, ζ ∈ [0, ζ_c] (the other half of the flat is the mirror).
  const bool sharp_tip = !(fillet_ > 0.0), sharp_hub = sin_ > 0.0;
  consider(segment(p, z, radius_, 0.0, 0.0, 1.0, fillet_centre_zeta_, 1.0, 0.0, false, sharp_tip));
  // Fillet arc: only for points in its wedge (normal angles 0 … π/2 − α seen from C);
  // elsewhere its end points A and B are covered by the tip and the flank.
  {
    const double wr = p - rc, wz = z - fillet_centre_zeta_;
    if (wz >= 0.0 && wr * cos_ - wz * sin_ >= 0.0) {
      const double len = std::sqrt(wr * wr + wz * wz);
      // At C itself every arc point is r_f away: take A (the tip gives the same).
      const double ur = len > 0.0 ? wr / len : 1.0, uz = len > 0.0 ? wz / len : 0.0;
      // r_f = 0 leaves the sharp corner K, a vertex: its normal is the direction to the point.
      consider(
          {rc + fillet_ * ur, fillet_centre_zeta_ + fillet_ * uz, ur, uz, (len - fillet_) * (len - fillet_), false});
    }
  }
  // Flank: from B along (−cos α, sin α) to D.
  consider(
      segment(p, z, flank_start_rho_, flank_start_zeta_, -cos_, sin_, flank_length_, sin_, cos_, sharp_tip, sharp_hub));
  // Hub corner D: a convex vertex with normals from the flank's (sin α, cos α) to the
  // side's (0, 1); with α = 0 the two are one line and D is no corner.
  if (sharp_hub) {
    const double wr = p - rd, wz = z - side_zeta_;
    if (wr >= 0.0 && wz * sin_ - wr * cos_ >= 0.0 && wr * wr + wz * wz > 0.0)
      consider({rd, side_zeta_, 0.0, 1.0, wr * wr + wz * wz, true});
  }
  // Side of the hub disc: ζ = ζ_D, ρ from D in to the axle.
  consider(segment(p, z, rd, side_zeta_, -1.0, 0.0, rd, 0.0, 1.0, sharp_hub, false));

  const double distance = std::sqrt(best.distance2);
  const bool inside = contains(p, z);
  double nr = best.nr, nz = best.nz;
  // Outside and closest to a sharp corner: the normal is the direction from the
  // corner to the point (any direction of the corner's normal fan is one).
  if (!inside && best.corner && distance > 0.0) {
    nr = (p - best.rho) / distance;
    nz = (z - best.zeta) / distance;
  }
  return {rs * best.rho, zs * best.zeta, rs * nr, zs * nz, inside ? -distance : distance};
}

double DiscCutterProfile::half_width_at(double depth) const {
  if (depth < 0.0) return 0.0;
  const double fillet_depth = radius_ - flank_start_rho_;
  if (depth <= fillet_depth) return fillet_centre_zeta_ + std::sqrt(std::max(depth * (2.0 * fillet_ - depth), 0.0));
  if (depth <= hub_depth_) return 0.5 * tip_width_ + depth * std::tan(angle_);
  return side_zeta_;
}

}  // namespace tbmdem::dem
