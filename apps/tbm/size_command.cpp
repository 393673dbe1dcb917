// tbm size: cutterhead layout, thrust, torque, power, speed and advance rate of a
// TBM (paper §2, eqs. 2–6) from one cutter's mean forces — given (from DEM, a lab,
// anywhere) or, without force flags, from the CSM/CFM model — checked against the
// machine's and the cutter's limits.

#include <boost/program_options.hpp>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "command.hpp"
#include "command_line.hpp"
#include "model_inputs.hpp"
#include "sizing_json.hpp"
#include "tbmdem/models/csm_model.hpp"
#include "tbmdem/models/data_files.hpp"
#include "tbmdem/models/preset_files.hpp"
#include "tbmdem/models/tbm_sizing.hpp"
#include "tbmdem/models/units.hpp"

namespace tbmdem::app {

namespace po = boost::program_options;
using namespace tbmdem::models;

namespace {

int run_size(const std::vector<std::string>& args) {
  std::string machine_file = kDefaultMachine;
  RockFlags rock_flags;
  CutterFlags cutter_flags;
  CsmFlags csm_flags;
  double spacing_mm = 0.0, penetration_mm = 0.0, normal_kN = 0.0, rolling_kN = 0.0, side_kN = 0.0;
  int centre_cutters = LayoutOptions{}.centre_cutters, gauge_cutters = 0;
  double gauge_ratio = LayoutOptions{}.gauge_spacing_ratio;
  double max_tilt_deg = units::to_deg(LayoutOptions{}.max_gauge_tilt);
  bool json = false, show_layout = false;

  po::options_description options(
      "tbm size: sizes a TBM for one cutter's mean forces at spacing S and penetration p (paper eqs. 2–6):\n"
      "cutterhead layout (tracks r_k = k·S, gauge and centre cutters), thrust N_c·F_N·f_L, torque Σ r_k F_R and\n"
      "eq. 4, power, RPM (machine and rim-speed limits), penetration and advance rate, each against the limits.\n"
      "Forces: --normal-kN and --rolling-kN (from DEM, a lab, ...), or neither to take them from the CSM model.\n\n"
      "options");
  // clang-format off
  options.add_options()
      ("machine", po::value(&machine_file)->default_value(machine_file),
       "machine file (TOML) or preset name under data/machines");
  // clang-format on
  add_cutter_options(options, cutter_flags);
  // clang-format off
  options.add_options()
      ("spacing-mm", po::value(&spacing_mm)->required(), "spacing S between neighbouring tracks, mm (required)")
      ("penetration-mm", po::value(&penetration_mm)->required(), "penetration p per revolution, mm (required)")
      ("normal-kN", po::value(&normal_kN), "mean normal force per cutter F_N, kN (with --rolling-kN)")
      ("rolling-kN", po::value(&rolling_kN), "mean rolling force per cutter F_R, kN (with --normal-kN)")
      ("side-kN", po::value(&side_kN)->default_value(side_kN), "mean side force per cutter F_S, kN (+ outward)");
  // clang-format on
  po::options_description csm_group("CSM model, used when the forces are not given");
  add_rock_options(csm_group, rock_flags);
  add_csm_options(csm_group, csm_flags);
  po::options_description layout_group("cutterhead layout");
  // clang-format off
  layout_group.add_options()
      ("centre-cutters", po::value(&centre_cutters)->default_value(centre_cutters),
       "innermost tracks cut by the centre block")
      ("gauge-cutters", po::value(&gauge_cutters), "gauge cutters (default: one per metre of diameter, 4 to 12)")
      ("gauge-spacing-ratio", po::value(&gauge_ratio)->default_value(gauge_ratio),
       "ratio of successive gauge spacings, in [0.5, 1]")
      ("max-gauge-tilt-deg", po::value(&max_tilt_deg)->default_value(max_tilt_deg),
       "tilt of the outermost gauge cutter, deg")
      ("show-layout", po::bool_switch(&show_layout), "also print every cutter's position");
  // clang-format on
  options.add(csm_group).add(layout_group);
  // clang-format off
  options.add_options()
      ("json", po::bool_switch(&json), "print one JSON object on stdout")
      ("help,h", "show this help");
  // clang-format on
  po::variables_map vm;
  if (!parse_flags(args, options, vm)) return kExitOk;

  const bool has_normal = vm.count("normal-kN") > 0, has_rolling = vm.count("rolling-kN") > 0;
  if (has_normal != has_rolling)
    throw InputError(std::string(has_normal ? "--rolling-kN" : "--normal-kN") + " is missing, which is not allowed: " +
                     "give both --normal-kN and --rolling-kN, or neither to take the forces from the CSM model.");
  const bool forces_given = has_normal;
  if (forces_given) {
    for (const char* flag : {"rock", "ucs-MPa", "bts-MPa", "psi", "beta-rule"})
      if (given(vm, flag))
        throw InputError(std::string("--") + flag + " is not allowed with --normal-kN and --rolling-kN: it only " +
                         "feeds the CSM model, which given forces replace.");
  }

  Loaded<Machine> machine;
  machine.file = resolve_preset_file(machine_file, PresetKind::Machine);
  machine.value = load_machine(machine.file);
  const auto cutter = load_cutter_input(vm, cutter_flags);
  CuttingGeometry geometry;
  geometry.spacing = units::from_mm(spacing_mm);
  geometry.penetration = units::from_mm(penetration_mm);
  geometry.validate(cutter.value, "--spacing-mm", "--penetration-mm");

  require_in_range("--centre-cutters (centre cutter count)", centre_cutters, 0, kMaxCentreCutters);
  if (vm.count("gauge-cutters"))
    require_in_range("--gauge-cutters (gauge cutter count)", gauge_cutters, kMinGaugeCutters, kMaxGaugeCutters);
  require_in_range("--gauge-spacing-ratio (ratio of successive gauge spacings)", gauge_ratio, kMinGaugeSpacingRatio,
                   kMaxGaugeSpacingRatio);
  require_in_range("--max-gauge-tilt-deg (tilt of the outermost gauge cutter)", max_tilt_deg, 0.0, kMaxGaugeTiltDeg);
  LayoutOptions layout_options;
  layout_options.centre_cutters = centre_cutters;
  if (vm.count("gauge-cutters")) layout_options.gauge_cutters = gauge_cutters;
  layout_options.gauge_spacing_ratio = gauge_ratio;
  layout_options.max_gauge_tilt = units::from_deg(max_tilt_deg);

  CutterLoads loads;
  std::optional<Loaded<Rock>> rock;
  std::optional<CsmForces> csm;
  CsmOptions csm_opts;
  if (forces_given) {
    loads.normal = units::from_kN(normal_kN);
    loads.rolling = units::from_kN(rolling_kN);
  } else {
    rock = load_rock_input(vm, rock_flags);
    csm_opts = csm_options(csm_flags);
    csm = csm_forces(rock->value, cutter.value, geometry, csm_opts);
    loads.normal = csm->normal;
    loads.rolling = csm->rolling;
  }
  loads.side = units::from_kN(side_kN);
  loads.validate();

  const TbmSizing s = size_tbm(machine.value, cutter.value, geometry, loads, layout_options);
  const auto& m = machine.value;

  nlohmann::ordered_json j = sizing_json(s, m);
  j["forces_source"] = forces_given ? "given" : "csm";
  j["normal_kN"] = units::to_kN(loads.normal);
  j["rolling_kN"] = units::to_kN(loads.rolling);
  j["side_kN"] = units::to_kN(loads.side);
  j["spacing_mm"] = spacing_mm;
  j["penetration_mm"] = penetration_mm;
  j["head_balance"] = {{"in_plane_force_kN", units::to_kN(s.head_loads.in_plane_force.norm())},
                       {"overturning_moment_kNm", units::to_kNm(s.head_loads.overturning_moment.norm())},
                       {"axial_force_kN", units::to_kN(s.head_loads.axial_force)},
                       {"torque_kNm", units::to_kNm(s.head_loads.torque)}};
  nlohmann::ordered_json mj;
  mj["file"] = models::data_relative_name(machine.file);
  mj["name"] = m.name;
  for (const auto& f : machine_fields()) mj[std::string(f.key)] = f.in_key_unit(m);
  j["machine"] = mj;
  j["cutter"] = cutter_json(cutter);
  if (rock) {
    j["rock"] = rock_json(*rock);
    j["csm"] = csm_json(*csm, csm_opts, cutter.value, geometry);
  }
  j["layout"] = layout_json(s.layout);

  if (json) {
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }

  auto& out = std::cout;
  out << "tbm size: TBM sizing (paper eqs. 2–6)\n";
  out << "  machine  " << m.name << " (" << machine.file.string() << ")\n";
  out << "  cutter   " << cutter.value.name << " (" << cutter.file.string() << ")\n";
  if (rock)
    out << "  forces   CSM model for " << rock->value.name << " (" << rock->file.string()
        << "), ψ = " << table_number(csm_opts.psi, 3) << ", β rule '" << resultant_angle_rule_key(csm_opts.beta_rule)
        << "'\n";
  else
    out << "  forces   given on the command line\n";
  out << "\n";
  print_row(out, "spacing S", table_number(spacing_mm), "mm");
  print_row(out, "penetration p", table_number(penetration_mm), "mm");
  print_row(out, "normal force per cutter F_N", table_number(units::to_kN(loads.normal)), "kN");
  print_row(out, "rolling force per cutter F_R", table_number(units::to_kN(loads.rolling)), "kN");
  print_row(out, "specific energy SE (eq. 1)", table_number(units::to_kWh_per_m3(s.specific_energy)), "kWh/m³");
  print_row(out, "cutters N_c", std::to_string(s.cutters()),
            std::to_string(s.layout.count(CutterRole::Centre)) + " centre, " +
                std::to_string(s.layout.count(CutterRole::Face)) + " face, " +
                std::to_string(s.layout.count(CutterRole::Gauge)) +
                " gauge (D/2S = " + table_number(m.diameter / (2.0 * geometry.spacing), 3) + ")");
  print_row(out, "thrust F_T (eq. 2)", table_number(units::to_kN(s.thrust)), "kN");
  print_row(out, "torque Σ r_k F_R (eq. 3)", table_number(units::to_kNm(s.torque)), "kN·m");
  print_row(out, "torque (eq. 4)", table_number(units::to_kNm(s.torque_eq4)), "kN·m");
  print_row(out, "drive torque f_L·Σ r_k F_R", table_number(units::to_kNm(s.drive_torque)), "kN·m");
  print_row(out, "cutterhead speed", table_number(units::to_rpm(s.rotational_speed)),
            "rpm (machine " + table_number(units::to_rpm(m.max_rotational_speed), 3) + ", rim speed " +
                table_number(units::to_rpm(s.rim_speed_limited_rotational_speed), 3) + ", power " +
                table_number(units::to_rpm(s.power_limited_rotational_speed), 3) + ")");
  print_row(out, "power (eq. 5)", table_number(units::to_kW(s.power)), "kW");
  print_row(out, "penetration rate p·RPM", table_number(units::to_m_per_h(s.penetration_rate)), "m/h");
  print_row(out, "penetration rate (eq. 6)", table_number(units::to_m_per_h(s.penetration_rate_eq6)),
            "m/h (η = " + table_number(m.energy_transfer_efficiency, 3) + ", installed power)");
  print_row(out, "η implied by p·RPM", table_number(s.implied_efficiency, 3), "");
  print_row(out, "advance rate", table_number(per_day(s.advance_rate)),
            "m/day (utilization " + table_number(m.utilization, 3) + ")");
  // Round-off (1e-14 kN from cancelling pairs) prints as 0; --json keeps the raw value.
  const auto denoise = [&](double v) { return std::abs(v) < 1e-9 * units::to_kN(s.thrust) ? 0.0 : v; };
  print_row(out, "head: net in-plane force", table_number(denoise(units::to_kN(s.head_loads.in_plane_force.norm()))),
            "kN");
  print_row(out, "head: overturning moment", table_number(units::to_kNm(s.head_loads.overturning_moment.norm())),
            "kN·m");

  out << "\n  " << pad("limit", 22) << pad("demand", 12, true) << pad("capacity", 12, true) << "  " << pad("unit", 7)
      << pad("ratio", 7, true) << "\n";
  for (const auto& c : s.limits) {
    const LimitUnit u = limit_unit(c.limit);
    out << "  " << pad(limit_title(c.limit), 22) << pad(table_number(u.from_si(c.demand)), 12, true)
        << pad(table_number(u.from_si(c.capacity)), 12, true) << "  " << pad(u.unit, 7)
        << pad(table_number(c.ratio(), 3), 7, true) << (c.satisfied() ? "" : "  EXCEEDED")
        << (c.limit == s.binding_limit ? "  <- binding" : "") << "\n";
  }
  out << "\n  " << (s.feasible ? "feasible" : "NOT feasible")
      << "; binding limit: " << sizing_limit_key(s.binding_limit) << "\n";

  if (show_layout) {
    out << "\n  " << pad("cutter", 8) << pad("role", 8) << pad("r [mm]", 10, true) << pad("θ [deg]", 10, true)
        << pad("tilt [deg]", 12, true) << "\n";
    for (std::size_t k = 0; k < s.layout.cutters.size(); ++k) {
      const auto& c = s.layout.cutters[k];
      out << "  " << pad(std::to_string(k + 1), 8) << pad(std::string(cutter_role_key(c.role)), 8)
          << pad(table_number(units::to_mm(c.radius), 5), 10, true)
          << pad(table_number(units::to_deg(c.angle), 4), 10, true)
          << pad(table_number(units::to_deg(c.tilt), 3), 12, true) << "\n";
    }
  }
  return kExitOk;
}
}  // namespace

const CommandRegistration kSizeCommand(
    "size", "TBM sizing: cutter layout, thrust, torque, power, RPM and advance rate against the machine's limits",
    run_size, 310);

}  // namespace tbmdem::app
