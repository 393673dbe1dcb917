#include "tbmdem/models/tbm_sizing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "tbmdem/models/specific_energy.hpp"
#include "tbmdem/models/units.hpp"

namespace tbmdem::models {

namespace {
inline constexpr double kLimitTolerance = 1e-12;
}

std::string_view sizing_limit_key(SizingLimit limit) {
  switch (limit) {
    case SizingLimit::CutterLoad:
      return "cutter_load";
    case SizingLimit::Thrust:
      return "thrust";
    case SizingLimit::Torque:
      return "torque";
    case SizingLimit::InstalledPower:
      return "installed_power";
    case SizingLimit::RimSpeed:
      return "rim_speed";
    case SizingLimit::MachineSpeed:
      return "machine_rpm";
  }
  return "thrust";
}

bool LimitCheck::satisfied() const { return demand <= capacity * (1.0 + kLimitTolerance); }

const LimitCheck& TbmSizing::check(SizingLimit limit) const {
  for (const auto& c : limits)
    if (c.limit == limit) return c;
  throw std::out_of_range("TbmSizing::check: limit '" + std::string(sizing_limit_key(limit)) + "' was not checked");
}

TbmSizing size_tbm(const Machine& machine, const DiscCutter& cutter, const CuttingGeometry& geometry,
                   const CutterLoads& loads, const LayoutOptions& layout_options) {
  machine.validate();
  cutter.validate();
  geometry.validate(cutter);
  loads.validate();

  TbmSizing s;
  s.loads = loads;
  s.layout = make_cutterhead_layout(machine.diameter, geometry.spacing, layout_options);
  s.head_loads = head_loads(s.layout.cutters, loads);

  const double D = machine.diameter;
  const double n_c = double(s.layout.cutters.size());
  const double f_L = machine.friction_loss_factor;

  s.thrust = n_c * loads.normal * f_L;                 // eq. 2
  s.torque = s.layout.sum_of_radii() * loads.rolling;  // eq. 3, equal F_R on every cutter
  s.torque_eq4 = n_c * loads.rolling * D * f_L / 4.0;  // eq. 4
  s.drive_torque = f_L * s.torque;

  // Head speed: the machine's maximum, the gauge cutter's rim speed, or the speed at
  // which the drive torque uses all the installed power, whichever is lowest.
  s.rim_speed_limited_rotational_speed = cutter.max_rim_speed / (0.5 * D);
  s.power_limited_rotational_speed = machine.installed_power / s.drive_torque;
  s.rotational_speed = machine.max_rotational_speed;
  SizingLimit speed_limit = SizingLimit::MachineSpeed;
  if (s.rim_speed_limited_rotational_speed < s.rotational_speed) {
    s.rotational_speed = s.rim_speed_limited_rotational_speed;
    speed_limit = SizingLimit::RimSpeed;
  }
  if (s.power_limited_rotational_speed < s.rotational_speed) {
    s.rotational_speed = s.power_limited_rotational_speed;
    speed_limit = SizingLimit::InstalledPower;
  }
  const double n = s.rotational_speed;
  s.power = n * s.drive_torque;  // eq. 5: 2π·RPM/60 = n in rad/s

  s.specific_energy = specific_energy(loads.rolling, geometry);  // eq. 1
  const double face_area = units::kPi * D * D / 4.0;
  s.penetration_rate = geometry.penetration * n / (2.0 * units::kPi);
  s.penetration_rate_eq6 =
      4.0 * machine.energy_transfer_efficiency * machine.installed_power / (s.specific_energy * units::kPi * D * D);
  s.implied_efficiency = s.penetration_rate * s.specific_energy * face_area / machine.installed_power;
  s.advance_rate = s.penetration_rate * machine.utilization;

  s.limits = {
      {SizingLimit::CutterLoad, loads.normal, cutter.rated_load},
      {SizingLimit::Thrust, s.thrust, machine.max_thrust},
      {SizingLimit::Torque, s.drive_torque, machine.max_torque},
      {SizingLimit::InstalledPower, s.power, machine.installed_power},
      {SizingLimit::RimSpeed, n * 0.5 * D, cutter.max_rim_speed},
      {SizingLimit::MachineSpeed, n, machine.max_rotational_speed},
  };
  s.feasible = std::all_of(s.limits.begin(), s.limits.end(), [](const auto& c) { return c.satisfied(); });
  if (s.feasible) {
    s.binding_limit = speed_limit;
  } else {
    const LimitCheck* worst = nullptr;
    for (const auto& c : s.limits)
      if (!c.satisfied() && (!worst || c.ratio() > worst->ratio())) worst = &c;
    s.binding_limit = worst->limit;
  }
  return s;
}

}  // namespace tbmdem::models
