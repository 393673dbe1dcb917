#include "tbmdem/models/cutter_loads.hpp"

#include <string>

#include "tbmdem/models/units.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::models {

namespace {
inline constexpr double kMaxCutterLoad_kN = 10000.0;  // a sanity bound, 30x the largest disc's rating
}

void CutterLoads::validate(std::string_view normal_label, std::string_view rolling_label,
                           std::string_view side_label) const {
  require_in_range(std::string(normal_label) + " (normal force per cutter)", units::to_kN(normal), 0.0,
                   kMaxCutterLoad_kN, false, true);
  require_in_range(std::string(rolling_label) + " (rolling force per cutter)", units::to_kN(rolling), 0.0,
                   kMaxCutterLoad_kN, false, true);
  require_in_range(std::string(side_label) + " (side force per cutter)", units::to_kN(side), -kMaxCutterLoad_kN,
                   kMaxCutterLoad_kN);
}

}  // namespace tbmdem::models
