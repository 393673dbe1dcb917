#pragma once
// Cutterhead layout: where the N_c disc cutters sit on the head, for the torque of
// paper eq. 3 (T = Σ r_k F_R,k) and the balance of the head.
//
// Head frame: origin at the head's centre in the face plane; z along the tunnel
// axis towards the rock (the boring direction); θ in the face plane from x towards
// y; the head turns in +θ. A cutter's radius r is that of its tip track (the groove
// it cuts), so the gauge cutter cuts r = D/2. SI: metres and radians.
//
// Rules of make_cutterhead_layout(D, S):
// - Tracks r_k = k·S, k = 1..K (DESIGN.md "Design formulas"). The innermost
//   `centre_cutters` tracks carry centre cutters, the others face cutters.
// - N_g gauge cutters beyond track K at spacings λS·q, λS·q², ..., λS·q^N_g
//   (q = gauge_spacing_ratio <= 1: the spacing closes up towards the rim, as the
//   curved gauge profile needs), λ chosen so the last one cuts the gauge r = D/2;
//   K = round((D/2 − W)/S), W = S·Σ_{j=1..N_g} q^j, so N_c = K + N_g ≈ D/(2S) − W/S + N_g.
//   Gauge cutters are tilted outward, up to α_max for the outermost; the members of
//   one gauge group (below) share a tilt, α = α_max·j/N_g for the group's outermost j.
// - Angles: centre cutters on one diameter (θ = 0 or π in Thue–Morse order
//   0, π, π, 0, π, 0, 0, π, ..., which cancels the net force and first moment of
//   every block of 4). Face and gauge cutters on a two-start spiral: consecutive
//   tracks as opposed pairs (θ_g, θ_g + π), θ_g = g·golden angle for the g-th group
//   from the centre; an odd count of face (or of gauge) cutters has one triple 120°
//   apart instead of a pair. Each group is turned the way that leaves the smaller
//   imbalance (overturning moment and in-plane force of equal normal loads),
//   deciding from the rim inward so that the many face pairs correct the gauge
//   groups. Equal loads on every cutter then leave no net in-plane force (to
//   round-off, with a balanced centre block) and an overturning moment of about
//   0.1·F_N·D/2 or less.
//
// Loads (head_loads): a cutter at (r, θ) with tilt α and loads (F_N, F_R, F_S) acts
// on the head, at the point r·r̂ of the face plane, with
//   F = F_N·(−cos α ẑ − sin α r̂) − F_R·t̂ + F_S·(cos α r̂ − sin α ẑ),
// r̂ = (cos θ, sin θ, 0), t̂ = (−sin θ, cos θ, 0) the rolling direction.

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "tbmdem/models/cutter_loads.hpp"
#include "tbmdem/models/units.hpp"

namespace tbmdem::models {

enum class CutterRole { Centre, Face, Gauge };

/// "centre", "face" or "gauge".
std::string_view cutter_role_key(CutterRole role);

struct CutterPosition {
  CutterRole role = CutterRole::Face;
  double radius = 0.0;  ///< r, radius of the tip track, m
  double angle = 0.0;   ///< θ, rad in [0, 2π)
  double tilt = 0.0;    ///< α, outward tilt of the cutter's axis from the tunnel axis, rad
};

/// Automatic gauge cutter count: one per metre of diameter, 4 to 12 (an 8 m head
/// gets 8, a typical count for a gauge zone about 0.3 m wide with 17-inch discs).
int automatic_gauge_cutters(double diameter);

/// Ranges of LayoutOptions (commands check their flags against the same numbers).
inline constexpr int kMaxCentreCutters = 64;
inline constexpr int kMinGaugeCutters = 1;
inline constexpr int kMaxGaugeCutters = 30;
inline constexpr double kMinGaugeSpacingRatio = 0.5;
inline constexpr double kMaxGaugeSpacingRatio = 1.0;
inline constexpr double kMaxGaugeTiltDeg = 75.0;

struct LayoutOptions {
  int centre_cutters = 4;                         ///< innermost tracks cut by the centre block, >= 0 (4: a quad block)
  std::optional<int> gauge_cutters;               ///< N_g in [1, 30]; empty: automatic_gauge_cutters(D)
  double gauge_spacing_ratio = 0.8;               ///< q in [0.5, 1]: each gauge spacing is q times the previous
  double max_gauge_tilt = units::from_deg(60.0);  ///< α_max, rad, in [0°, 75°]: the outermost gauge cutter's tilt

  /// Throws InputError naming the option, its value and its range.
  void validate() const;
};

struct CutterheadLayout {
  double diameter = 0.0;                ///< D, m
  double spacing = 0.0;                 ///< S, m
  std::vector<CutterPosition> cutters;  ///< ordered by radius, centre outward

  std::size_t count(CutterRole role) const;
  /// Σ r_k over all cutters, m: eq. 3 gives T = F_R·Σ r_k when every cutter carries F_R.
  double sum_of_radii() const;
};

/// The layout for diameter D and spacing S (both m). Throws InputError for a bad
/// option, or when S leaves fewer tracks than centre cutters (one sentence naming
/// the spacing, the diameter and the largest spacing that fits).
CutterheadLayout make_cutterhead_layout(double diameter, double spacing, const LayoutOptions& options = {});

/// Net loads the cutters put on the head (about its centre in the face plane).
struct HeadLoads {
  Eigen::Vector2d in_plane_force = Eigen::Vector2d::Zero();      ///< N, net force in the face plane
  double axial_force = 0.0;                                      ///< N, along −z (thrust reaction), positive
  Eigen::Vector2d overturning_moment = Eigen::Vector2d::Zero();  ///< N·m, moment about in-plane axes
  double torque = 0.0;  ///< N·m, moment about the axis against the rotation: Σ r_k F_R,k (eq. 3)
};

/// Every cutter carrying the same loads.
HeadLoads head_loads(std::span<const CutterPosition> cutters, const CutterLoads& loads);
/// Cutter k carrying loads[k]; the spans must have the same length (InputError otherwise).
HeadLoads head_loads(std::span<const CutterPosition> cutters, std::span<const CutterLoads> loads);

}  // namespace tbmdem::models
