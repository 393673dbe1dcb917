#pragma once
// DiscCutter: a constant-cross-section (CCS) disc cutter ring and its ratings.
// Profile in the (radius ρ, axial ζ) half-plane of the ring (DESIGN.md "Disc
// cutter"): a flat tip of width T at the outer radius R = diameter/2, its corners
// rounded with the tip fillet radius, and two flanks that widen the ring inwards,
// each at the flank half-angle from the disc's mid-plane.
// SI inside; files use the keys of disc_cutter_fields() (diameter_mm, ...).
// Invariants after validate(): fields in range, tip fillet radius <= T/2.

#include <span>
#include <string>
#include <string_view>

#include "tbmdem/models/field_spec.hpp"

namespace tbmdem::models {

struct DiscCutter {
  std::string name;                ///< e.g. "17-inch CCS disc"
  std::string source;              ///< where the numbers come from (free text, may be empty)
  double diameter = 0.0;           ///< 2R, outer diameter of the ring, m
  double tip_width = 0.0;          ///< T, width of the flat tip, m
  double tip_fillet_radius = 0.0;  ///< radius rounding the tip's two corners, m, in [0, T/2]
  double flank_half_angle = 0.0;   ///< angle between a flank and the disc's mid-plane, rad
                                   ///< (half the ring's included edge angle; 0 = straight sides)
  double rated_load = 0.0;         ///< maximum normal load per cutter (bearing rating), N
  double max_rim_speed = 0.0;      ///< maximum rolling speed of the ring (bearing limit), m/s
  /// Bearing and seal drag as a rolling-resistance coefficient c_b = T_b/(F R), dimensionless:
  /// the torque that resists a free disc's spin on a linear cutting machine.
  double bearing_rolling_resistance = kDefaultBearingRollingResistance;
  /// Tapered roller bearings run near μ 0.002 on a bore radius of ~50 mm: T_b ≈ 0.002·F·0.05 m,
  /// plus the seals' drag; 0.002·F·R is ~90 N·m at 200 kN on a 17-inch disc.
  static constexpr double kDefaultBearingRollingResistance = 0.002;

  double radius() const { return 0.5 * diameter; }  ///< R, m

  /// Throws InputError naming the field (with its unit), the value and the allowed
  /// range; the sentence starts with `context` (e.g. the file name).
  void validate(std::string_view context = "disc cutter") const;
};

/// The numeric fields as files and messages name them, in file order.
std::span<const QuantityField<DiscCutter>> disc_cutter_fields();
/// The text fields: name (required), source (optional).
std::span<const TextField<DiscCutter>> disc_cutter_text_fields();

}  // namespace tbmdem::models
