#pragma once
// A TBM sizing (models/tbm_sizing.hpp) as JSON and table text, shared by `tbm size`
// and the design commands: each limit's unit and title, the sizing's numbers in
// report units, the cutter positions.

#include <nlohmann/json.hpp>

#include "tbmdem/models/machine.hpp"
#include "tbmdem/models/tbm_sizing.hpp"

namespace tbmdem::app {

/// The unit a limit's demand and capacity are printed in, and the SI -> unit map.
struct LimitUnit {
  const char* unit;
  double (*from_si)(double);
};
LimitUnit limit_unit(models::SizingLimit limit);
/// "cutter load F_N", "thrust F_T", ...
const char* limit_title(models::SizingLimit limit);
/// m/s -> m/day.
double per_day(double metres_per_second);

/// cutters, thrust_kN, torque_kNm, power_kW, rpm, rates, binding_limit, feasible, limits{...}.
nlohmann::ordered_json sizing_json(const models::TbmSizing& s, const models::Machine& m);
/// "4 centre, 14 face, 8 gauge" from sizing_json()'s counts.
std::string cutter_roles_text(const nlohmann::ordered_json& sizing);
/// [{role, radius_mm, angle_deg, tilt_deg}, ...].
nlohmann::ordered_json layout_json(const models::CutterheadLayout& layout);

}  // namespace tbmdem::app
