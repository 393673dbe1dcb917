#include "sizing_json.hpp"

#include "tbmdem/models/units.hpp"

namespace tbmdem::app {

using namespace tbmdem::models;

LimitUnit limit_unit(SizingLimit limit) {
  switch (limit) {
    case SizingLimit::CutterLoad:
    case SizingLimit::Thrust:
      return {"kN", units::to_kN};
    case SizingLimit::Torque:
      return {"kN·m", units::to_kNm};
    case SizingLimit::InstalledPower:
      return {"kW", units::to_kW};
    case SizingLimit::RimSpeed:
      return {"m/min", units::to_m_per_min};
    case SizingLimit::MachineSpeed:
      return {"rpm", units::to_rpm};
  }
  return {"", units::identity};
}

const char* limit_title(SizingLimit limit) {
  switch (limit) {
    case SizingLimit::CutterLoad:
      return "cutter load F_N";
    case SizingLimit::Thrust:
      return "thrust F_T";
    case SizingLimit::Torque:
      return "drive torque f_L·T";
    case SizingLimit::InstalledPower:
      return "power P";
    case SizingLimit::RimSpeed:
      return "gauge rim speed";
    case SizingLimit::MachineSpeed:
      return "cutterhead speed";
  }
  return "";
}

double per_day(double metres_per_second) { return metres_per_second * units::kSecondsPerHour * units::kHoursPerDay; }

nlohmann::ordered_json sizing_json(const TbmSizing& s, const Machine& m) {
  nlohmann::ordered_json j;
  j["cutters"] = s.cutters();
  j["centre_cutters"] = s.layout.count(CutterRole::Centre);
  j["face_cutters"] = s.layout.count(CutterRole::Face);
  j["gauge_cutters"] = s.layout.count(CutterRole::Gauge);
  j["face_tracks_estimate"] = m.diameter / (2.0 * s.layout.spacing);
  j["thrust_kN"] = units::to_kN(s.thrust);
  j["torque_kNm"] = units::to_kNm(s.torque);
  j["torque_eq4_kNm"] = units::to_kNm(s.torque_eq4);
  j["drive_torque_kNm"] = units::to_kNm(s.drive_torque);
  j["power_kW"] = units::to_kW(s.power);
  j["rpm"] = units::to_rpm(s.rotational_speed);
  j["rpm_machine_limit"] = units::to_rpm(m.max_rotational_speed);
  j["rpm_rim_speed_limit"] = units::to_rpm(s.rim_speed_limited_rotational_speed);
  j["rpm_power_limit"] = units::to_rpm(s.power_limited_rotational_speed);
  j["specific_energy_kWh_m3"] = units::to_kWh_per_m3(s.specific_energy);
  j["penetration_rate_m_h"] = units::to_m_per_h(s.penetration_rate);
  j["penetration_rate_eq6_m_h"] = units::to_m_per_h(s.penetration_rate_eq6);
  j["implied_efficiency"] = s.implied_efficiency;
  j["advance_rate_m_day"] = per_day(s.advance_rate);
  j["binding_limit"] = std::string(sizing_limit_key(s.binding_limit));
  j["feasible"] = s.feasible;
  nlohmann::ordered_json limits;
  for (const auto& c : s.limits) {
    const LimitUnit u = limit_unit(c.limit);
    limits[std::string(sizing_limit_key(c.limit))] = {{"demand", u.from_si(c.demand)},
                                                      {"capacity", u.from_si(c.capacity)},
                                                      {"unit", u.unit},
                                                      {"ratio", c.ratio()},
                                                      {"satisfied", c.satisfied()}};
  }
  j["limits"] = limits;
  return j;
}

std::string cutter_roles_text(const nlohmann::ordered_json& s) {
  return std::to_string(s.at("centre_cutters").get<int>()) + " centre, " +
         std::to_string(s.at("face_cutters").get<int>()) + " face, " +
         std::to_string(s.at("gauge_cutters").get<int>()) + " gauge";
}

nlohmann::ordered_json layout_json(const CutterheadLayout& head) {
  nlohmann::ordered_json layout = nlohmann::ordered_json::array();
  for (const auto& c : head.cutters)
    layout.push_back({{"role", std::string(cutter_role_key(c.role))},
                      {"radius_mm", units::to_mm(c.radius)},
                      {"angle_deg", units::to_deg(c.angle)},
                      {"tilt_deg", units::to_deg(c.tilt)}});
  return layout;
}

}  // namespace tbmdem::app
