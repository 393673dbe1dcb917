#include "tbmdem/models/cutting_geometry.hpp"

#include <cmath>
#include <string>

#include "tbmdem/models/units.hpp"

namespace tbmdem::models {

namespace {
std::string mm(double metres) { return format_number(units::to_mm(metres)); }
}  // namespace

void CuttingGeometry::validate(const DiscCutter& cutter, std::string_view spacing_label,
                               std::string_view penetration_label) const {
  const double R = cutter.radius();
  const double T = cutter.tip_width;
  const double p_max = kMaxPenetrationToRadius * R;
  if (!(std::isfinite(penetration) && penetration >= kMinPenetration && penetration <= p_max)) {
    throw InputError(std::string(penetration_label) + " (penetration) = " + mm(penetration) +
                     " is not allowed: it must be in [" + mm(kMinPenetration) + ", " + mm(p_max) +
                     "], at most a quarter of the disc radius R = " + mm(R) + " mm.");
  }
  if (!(std::isfinite(spacing) && spacing >= T && spacing <= 2.0 * R)) {
    throw InputError(std::string(spacing_label) + " (spacing) = " + mm(spacing) + " is not allowed: it must be in [" +
                     mm(T) + ", " + mm(2.0 * R) + "], from the tip width T = " + mm(T) +
                     " mm to the disc diameter 2R = " + mm(2.0 * R) + " mm.");
  }
}

}  // namespace tbmdem::models
