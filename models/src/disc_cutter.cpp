#include "tbmdem/models/disc_cutter.hpp"

#include <array>

#include "tbmdem/models/units.hpp"

namespace tbmdem::models {

namespace {
// Ranges cover every disc cutter in use (6.5-inch, 165 mm, to 20-inch, 508 mm,
// with margin) and catch a wrong unit (a diameter typed in inches or metres).
// Closed lower bounds above zero keep every model result finite.
const std::array<QuantityField<DiscCutter>, 7> kDiscCutterFields{{
    {"diameter_mm", "disc diameter", &DiscCutter::diameter, units::from_mm, units::to_mm, 100.0, 700.0, true, true},
    {"tip_width_mm", "tip width", &DiscCutter::tip_width, units::from_mm, units::to_mm, 1.0, 50.0, true, true},
    {"tip_fillet_radius_mm", "tip fillet radius", &DiscCutter::tip_fillet_radius, units::from_mm, units::to_mm, 0.0,
     25.0, true, true},
    {"flank_half_angle_deg", "flank half-angle", &DiscCutter::flank_half_angle, units::from_deg, units::to_deg, 0.0,
     60.0, true, true},
    {"rated_load_kN", "rated cutter load", &DiscCutter::rated_load, units::from_kN, units::to_kN, 10.0, 1000.0, true,
     true},
    {"max_rim_speed_m_min", "maximum rim speed", &DiscCutter::max_rim_speed, units::from_m_per_min, units::to_m_per_min,
     10.0, 600.0, true, true},
    {"bearing_rolling_resistance", "bearing rolling-resistance coefficient T_b/(F R)",
     &DiscCutter::bearing_rolling_resistance, units::identity, units::identity, 0.0, 0.05, true, true, true,
     DiscCutter::kDefaultBearingRollingResistance},
}};

const std::array<TextField<DiscCutter>, 2> kDiscCutterTextFields{{
    {"name", "the cutter's name", &DiscCutter::name, true},
    {"source", "where the values come from", &DiscCutter::source, false},
}};
}  // namespace

std::span<const QuantityField<DiscCutter>> disc_cutter_fields() { return kDiscCutterFields; }
std::span<const TextField<DiscCutter>> disc_cutter_text_fields() { return kDiscCutterTextFields; }

void DiscCutter::validate(std::string_view context) const {
  check_fields<DiscCutter>(*this, kDiscCutterFields, context);
  // Two corner fillets wider than the tip would leave no flat tip at all.
  if (!(tip_fillet_radius <= 0.5 * tip_width)) {
    rethrow_with_context(context, InputError("tip_fillet_radius_mm (tip fillet radius) = " +
                                             format_number(units::to_mm(tip_fillet_radius)) +
                                             " is not allowed: it must be at most half the tip width, " +
                                             format_number(units::to_mm(0.5 * tip_width)) + "."));
  }
}

}  // namespace tbmdem::models
