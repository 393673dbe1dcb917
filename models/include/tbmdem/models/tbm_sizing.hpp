#pragma once
// TBM sizing (paper §2, eqs. 2–6): from one cutter's mean loads at spacing S and
// penetration p to the head's thrust, torque, power, speed and rates, each checked
// against the machine's and the cutter's limits. SI throughout (N, N·m, W, rad/s,
// m/s); the command prints kN, kN·m, kW, rpm, m/h and m/day.
//
//   N_c       = cutters of make_cutterhead_layout(D, S)
//   F_T       = N_c·F_N·f_L                                  thrust (eq. 2)
//   T         = Σ r_k F_R                                    torque at the rock (eq. 3)
//   T_eq4     = N_c·F_R·D·f_L/4                              torque estimate (eq. 4)
//   T_drive   = f_L·T                                        drive torque: eq. 3 plus the
//               losses f_L stands for (as eq. 4 includes them); checked and powered
//   n         = min(n_max, v_rim/(D/2), P_inst/T_drive)      head speed, rad/s
//   P         = n·T_drive = 2π·RPM/60·T_drive                power (eq. 5)
//   SE        = F_R/(p·S)                                    (eq. 1)
//   PR        = p·n/(2π)                                     penetration rate
//   PR_eq6    = 4ηP_inst/(SE·πD²)                            (eq. 6), with installed power
//   η_implied = PR·SE·πD²/(4P_inst)                          η that makes eq. 6 give PR
//   AR        = PR·utilization                               advance rate (per calendar time)
//
// Limits: cutter load F_N <= rated load; F_T <= max thrust; T_drive <= max torque;
// P <= installed power, rim speed n·D/2 <= the cutter's maximum, n <= n_max (the
// last three hold by the choice of n). The design is feasible when all hold. The
// binding limit is the violated one with the largest demand/capacity ratio, or, when
// feasible, the one that sets the speed n (and so the penetration rate).

#include <string_view>
#include <vector>

#include "tbmdem/models/cutter_loads.hpp"
#include "tbmdem/models/cutterhead_layout.hpp"
#include "tbmdem/models/cutting_geometry.hpp"
#include "tbmdem/models/disc_cutter.hpp"
#include "tbmdem/models/machine.hpp"

namespace tbmdem::models {

enum class SizingLimit { CutterLoad, Thrust, Torque, InstalledPower, RimSpeed, MachineSpeed };

/// "cutter_load", "thrust", "torque", "installed_power", "rim_speed", "machine_rpm".
std::string_view sizing_limit_key(SizingLimit limit);

/// One limit: demand against capacity, in the same SI unit.
struct LimitCheck {
  SizingLimit limit = SizingLimit::Thrust;
  double demand = 0.0;
  double capacity = 0.0;

  double ratio() const { return demand / capacity; }
  bool satisfied() const;  ///< ratio <= 1 (to 1e-12, so a limit met exactly counts as met)
};

struct TbmSizing {
  CutterheadLayout layout;
  HeadLoads head_loads;                             ///< net loads on the head, every cutter carrying the loads
  CutterLoads loads;                                ///< per cutter, N
  double thrust = 0.0;                              ///< F_T (eq. 2), N
  double torque = 0.0;                              ///< T = Σ r_k F_R (eq. 3), N·m
  double torque_eq4 = 0.0;                          ///< T (eq. 4), N·m
  double drive_torque = 0.0;                        ///< f_L·T, N·m
  double rim_speed_limited_rotational_speed = 0.0;  ///< v_rim,max/(D/2), rad/s
  double power_limited_rotational_speed = 0.0;      ///< P_inst/T_drive, rad/s
  double rotational_speed = 0.0;                    ///< n, rad/s
  double power = 0.0;                               ///< P = n·T_drive (eq. 5), W
  double specific_energy = 0.0;                     ///< SE (eq. 1), J/m³
  double penetration_rate = 0.0;                    ///< p·n/(2π), m/s
  double penetration_rate_eq6 = 0.0;                ///< eq. 6 with installed power and the machine's η, m/s
  double implied_efficiency = 0.0;                  ///< η making eq. 6 (installed power) equal p·n/(2π)
  double advance_rate = 0.0;                        ///< PR·utilization, m/s of calendar time
  std::vector<LimitCheck> limits;                   ///< in SizingLimit order
  SizingLimit binding_limit = SizingLimit::RimSpeed;
  bool feasible = false;

  std::size_t cutters() const { return layout.cutters.size(); }  ///< N_c
  const LimitCheck& check(SizingLimit limit) const;
};

/// Sizes `machine` with `cutter` at `geometry`, every cutter carrying `loads`.
/// Validates every input first (InputError); the layout follows `layout_options`.
TbmSizing size_tbm(const Machine& machine, const DiscCutter& cutter, const CuttingGeometry& geometry,
                   const CutterLoads& loads, const LayoutOptions& layout_options = {});

}  // namespace tbmdem::models
