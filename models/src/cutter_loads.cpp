#include "tbmdem/models/cutter_loads.hpp"

#include <string>

#include "tbmdem/models/units.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::models {

namespace {
inline constexpr double kMaxCutterLoad_kN = 10000.0;  // a sanity bound, 30x the largest disc's rating
inline constexpr double kMinCutterLoad_kN = 0.001;    // 1 N: keeps SE and the rates finite
}  // namespace

void CutterLoads::validate(std::string_view normal_label, std::string_view rolling_label,
                           std::string_view side_label) const {
  require_in_range(std::string(normal_label) + " (normal force per cutter)", units::to_kN(normal), kMinCutterLoad_kN,
                   kMaxCutterLoad_kN);
  require_in_range(std::string(rolling_label) + " (rolling force per cutter)", units::to_kN(rolling), kMinCutterLoad_kN,
                   kMaxCutterLoad_kN);
  require_in_range(std::string(side_label) + " (side force per cutter)", units::to_kN(side), -kMaxCutterLoad_kN,
                   kMaxCutterLoad_kN);
}

}  // namespace tbmdem::models
