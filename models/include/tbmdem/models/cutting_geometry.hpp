#pragma once
// CuttingGeometry: where a disc cuts. Spacing S is the distance between neighbouring
// grooves (the LCT's cut 2 runs at y0 + S beside cut 1); penetration p is the depth
// of the ring's lowest point below the rock surface (z = -p). SI, metres.

#include <string_view>

#include "tbmdem/models/disc_cutter.hpp"

namespace tbmdem::models {

/// Largest penetration, as a share of the disc radius R.
inline constexpr double kMaxPenetrationToRadius = 0.25;
/// Smallest penetration, m: 10 µm, below the roughness of a sawn rock surface.
inline constexpr double kMinPenetration = 10e-6;

struct CuttingGeometry {
  double spacing = 0.0;      ///< S, m
  double penetration = 0.0;  ///< p, m (per cutterhead revolution on a TBM)

  /// The range where the CSM model and the LCT make sense: 0.01 mm <= p <= R/4 and
  /// T <= S <= 2R. Geometry alone needs p < R (φ = acos((R − p)/R) < π/2); R/4
  /// (54 mm for a 17-inch disc) is far beyond any TBM penetration (2–20 mm per
  /// revolution), would already bury the ring's flanks, and keeps the CSM trend
  /// physical (its F_N = F_t cos β falls with p once φ·tan(φ/2) > 4/3, p > 0.64R).
  /// Grooves are no closer than the tip is wide and no farther apart than the disc is
  /// large. Labels name the two values in messages (file keys by default; commands
  /// pass their flags).
  void validate(const DiscCutter& cutter, std::string_view spacing_label = "spacing_mm",
                std::string_view penetration_label = "penetration_mm") const;
};

}  // namespace tbmdem::models
