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

struct SizeFlags {
  std::string machine_file = kDefaultMachine;
  RockFlags rock;
  CutterFlags cutter;
  CsmFlags csm;
  double spacing_mm = 0.0, penetration_mm = 0.0, normal_kN = 0.0, rolling_kN = 0.0, side_kN = 0.0;
  int centre_cutters = LayoutOptions{}.centre_cutters, gauge_cutters = 0;
  double gauge_ratio = LayoutOptions{}.gauge_spacing_ratio;
  double max_tilt_deg = units::to_deg(LayoutOptions{}.max_gauge_tilt);
  bool json = false, show_layout = false;
};

/// The inputs of one sizing, loaded and checked: the machine, the cutter, S and p, the
/// layout and one cutter's mean forces (given, or the CSM model's for the rock).
struct SizeCase {
  Loaded<Machine> machine;
  Loaded<DiscCutter> cutter;
  CuttingGeometry geometry;
  LayoutOptions layout;
  CutterLoads loads;
  bool forces_given = false;
  std::optional<Loaded<Rock>> rock;  ///< with the CSM model's forces only
  std::optional<CsmForces> csm;
  CsmOptions csm_options;
};

po::options_description size_options(SizeFlags& f) {
  po::options_description options(
      "tbm size: sizes a TBM for one cutter's mean forces at spacing S and penetration p (paper eqs. 2–6):\n"
      "cutterhead layout (tracks r_k = k·S, gauge and centre cutters), thrust N_c·F_N·f_L, torque Σ r_k F_R and\n"
      "eq. 4, power, RPM (machine and rim-speed limits), penetration and advance rate, each against the limits.\n"
      "Forces: --normal-kN and --rolling-kN (from DEM, a lab, ...), or neither to take them from the CSM model.\n\n"
      "options");
  // clang-format off
  options.add_options()
      ("machine", po::value(&f.machine_file)->default_value(f.machine_file),
       "machine file (TOML) or preset name under data/machines");
  // clang-format on
  add_cutter_options(options, f.cutter);
  // clang-format off
  options.add_options()
      ("spacing-mm", po::value(&f.spacing_mm)->required(), "spacing S between neighbouring tracks, mm (required)")
      ("penetration-mm", po::value(&f.penetration_mm)->required(), "penetration p per revolution, mm (required)")
      ("normal-kN", po::value(&f.normal_kN), "mean normal force per cutter F_N, kN (with --rolling-kN)")
      ("rolling-kN", po::value(&f.rolling_kN), "mean rolling force per cutter F_R, kN (with --normal-kN)")
      ("side-kN", po::value(&f.side_kN)->default_value(f.side_kN), "mean side force per cutter F_S, kN (+ outward)");
  // clang-format on
  po::options_description csm_group("CSM model, used when the forces are not given");
  add_rock_options(csm_group, f.rock);
  add_csm_options(csm_group, f.csm);
  po::options_description layout_group("cutterhead layout");
  // clang-format off
  layout_group.add_options()
      ("centre-cutters", po::value(&f.centre_cutters)->default_value(f.centre_cutters),
       "innermost tracks cut by the centre block")
      ("gauge-cutters", po::value(&f.gauge_cutters), "gauge cutters (default: one per metre of diameter, 4 to 12)")
      ("gauge-spacing-ratio", number_flag(&f.gauge_ratio),
       "ratio of successive gauge spacings, in [0.5, 1]")
      ("max-gauge-tilt-deg", number_flag(&f.max_tilt_deg),
       "tilt of the outermost gauge cutter, deg")
      ("show-layout", po::bool_switch(&f.show_layout), "also print every cutter's position");
  // clang-format on
  options.add(csm_group).add(layout_group);
  // clang-format off
  options.add_options()
      ("json", po::bool_switch(&f.json), "print one JSON object on stdout")
      ("help,h", "show this help");
  // clang-format on
  return options;
}

/// Both forces or neither; given forces replace the CSM model, so its rock flags are
/// refused with them. Returns whether the forces are given.
bool require_forces_or_csm(const po::variables_map& vm) {
  const bool has_normal = vm.count("normal-kN") > 0, has_rolling = vm.count("rolling-kN") > 0;
  if (has_normal != has_rolling)
    throw InputError(std::string(has_normal ? "--rolling-kN" : "--normal-kN") + " is missing, which is not allowed: " +
                     "give both --normal-kN and --rolling-kN, or neither to take the forces from the CSM model.");
  if (has_normal) {
    for (const char* flag : {"rock", "ucs-MPa", "bts-MPa", "psi", "beta-rule"})
      if (given(vm, flag))
        throw InputError(std::string("--") + flag + " is not allowed with --normal-kN and --rolling-kN: it only " +
                         "feeds the CSM model, which given forces replace.");
  }
  return has_normal;
}

LayoutOptions layout_options(const po::variables_map& vm, const SizeFlags& f) {
  require_in_range("--centre-cutters (centre cutter count)", f.centre_cutters, 0, kMaxCentreCutters);
  if (vm.count("gauge-cutters"))
    require_in_range("--gauge-cutters (gauge cutter count)", f.gauge_cutters, kMinGaugeCutters, kMaxGaugeCutters);
  require_in_range("--gauge-spacing-ratio (ratio of successive gauge spacings)", f.gauge_ratio, kMinGaugeSpacingRatio,
                   kMaxGaugeSpacingRatio);
  require_in_range("--max-gauge-tilt-deg (tilt of the outermost gauge cutter)", f.max_tilt_deg, 0.0, kMaxGaugeTiltDeg);
  LayoutOptions layout;
  layout.centre_cutters = f.centre_cutters;
  if (vm.count("gauge-cutters")) layout.gauge_cutters = f.gauge_cutters;
  layout.gauge_spacing_ratio = f.gauge_ratio;
  layout.max_gauge_tilt = units::from_deg(f.max_tilt_deg);
  return layout;
}

/// Loads and checks every input, in the order the refusals are reported.
SizeCase load_size_case(const po::variables_map& vm, const SizeFlags& f) {
  SizeCase c;
  c.forces_given = require_forces_or_csm(vm);
  c.machine.file = resolve_preset_file(f.machine_file, PresetKind::Machine);
  c.machine.value = load_machine(c.machine.file);
  c.cutter = load_cutter_input(vm, f.cutter);
  c.geometry.spacing = units::from_mm(f.spacing_mm);
  c.geometry.penetration = units::from_mm(f.penetration_mm);
  c.geometry.validate(c.cutter.value, "--spacing-mm", "--penetration-mm");
  c.layout = layout_options(vm, f);
  if (c.forces_given) {
    c.loads.normal = units::from_kN(f.normal_kN);
    c.loads.rolling = units::from_kN(f.rolling_kN);
  } else {
    c.rock = load_rock_input(vm, f.rock);
    c.csm_options = csm_options(f.csm);
    c.csm = csm_forces(c.rock->value, c.cutter.value, c.geometry, c.csm_options);
    c.loads.normal = c.csm->normal;
    c.loads.rolling = c.csm->rolling;
  }
  c.loads.side = units::from_kN(f.side_kN);
  c.loads.validate();
  return c;
}

nlohmann::ordered_json size_json(const SizeCase& c, const SizeFlags& f, const TbmSizing& s) {
  const auto& m = c.machine.value;
  nlohmann::ordered_json j = sizing_json(s, m);
  j["forces_source"] = c.forces_given ? "given" : "csm";
  j["normal_kN"] = units::to_kN(c.loads.normal);
  j["rolling_kN"] = units::to_kN(c.loads.rolling);
  j["side_kN"] = units::to_kN(c.loads.side);
  j["spacing_mm"] = f.spacing_mm;
  j["penetration_mm"] = f.penetration_mm;
  j["head_balance"] = {{"in_plane_force_kN", units::to_kN(s.head_loads.in_plane_force.norm())},
                       {"overturning_moment_kNm", units::to_kNm(s.head_loads.overturning_moment.norm())},
                       {"axial_force_kN", units::to_kN(s.head_loads.axial_force)},
                       {"torque_kNm", units::to_kNm(s.head_loads.torque)}};
  nlohmann::ordered_json mj;
  mj["file"] = models::data_relative_name(c.machine.file);
  mj["name"] = m.name;
  for (const auto& field : machine_fields()) mj[std::string(field.key)] = field.in_key_unit(m);
  j["machine"] = mj;
  j["cutter"] = cutter_json(c.cutter);
  if (c.rock) {
    j["rock"] = rock_json(*c.rock);
    j["csm"] = csm_json(*c.csm, c.csm_options, c.cutter.value, c.geometry);
  }
  j["layout"] = layout_json(s.layout);
  return j;
}

/// The inputs and the sizing's numbers, one row each.
void print_sizing(std::ostream& out, const SizeCase& c, const SizeFlags& f, const TbmSizing& s) {
  const auto& m = c.machine.value;
  out << "tbm size: TBM sizing (paper eqs. 2–6)\n";
  out << "  machine  " << m.name << " (" << c.machine.file.string() << ")\n";
  out << "  cutter   " << c.cutter.value.name << " (" << c.cutter.file.string() << ")\n";
  if (c.rock)
    out << "  forces   CSM model for " << c.rock->value.name << " (" << c.rock->file.string()
        << "), ψ = " << table_number(c.csm_options.psi, 3) << ", β rule '"
        << resultant_angle_rule_key(c.csm_options.beta_rule) << "'\n";
  else
    out << "  forces   given on the command line\n";
  out << "\n";
  print_row(out, "spacing S", table_number(f.spacing_mm), "mm");
  print_row(out, "penetration p", table_number(f.penetration_mm), "mm");
  print_row(out, "normal force per cutter F_N", table_number(units::to_kN(c.loads.normal)), "kN");
  print_row(out, "rolling force per cutter F_R", table_number(units::to_kN(c.loads.rolling)), "kN");
  print_row(out, "specific energy SE (eq. 1)", table_number(units::to_kWh_per_m3(s.specific_energy)), "kWh/m³");
  print_row(out, "cutters N_c", std::to_string(s.cutters()),
            std::to_string(s.layout.count(CutterRole::Centre)) + " centre, " +
                std::to_string(s.layout.count(CutterRole::Face)) + " face, " +
                std::to_string(s.layout.count(CutterRole::Gauge)) +
                " gauge (D/2S = " + table_number(m.diameter / (2.0 * c.geometry.spacing), 3) + ")");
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
}

/// Each limit's demand against its capacity, and the verdict.
void print_limits(std::ostream& out, const TbmSizing& s) {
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
}

/// --show-layout: every cutter's track radius, angle and tilt.
void print_layout(std::ostream& out, const CutterheadLayout& layout) {
  out << "\n  " << pad("cutter", 8) << pad("role", 8) << pad("r [mm]", 10, true) << pad("θ [deg]", 10, true)
      << pad("tilt [deg]", 12, true) << "\n";
  for (std::size_t k = 0; k < layout.cutters.size(); ++k) {
    const auto& c = layout.cutters[k];
    out << "  " << pad(std::to_string(k + 1), 8) << pad(std::string(cutter_role_key(c.role)), 8)
        << pad(table_number(units::to_mm(c.radius), 5), 10, true)
        << pad(table_number(units::to_deg(c.angle), 4), 10, true)
        << pad(table_number(units::to_deg(c.tilt), 3), 12, true) << "\n";
  }
}

int run_size(const std::vector<std::string>& args) {
  SizeFlags f;
  const po::options_description options = size_options(f);
  po::variables_map vm;
  if (!parse_flags(args, options, vm)) return kExitOk;
  const SizeCase c = load_size_case(vm, f);
  const TbmSizing s = size_tbm(c.machine.value, c.cutter.value, c.geometry, c.loads, c.layout);
  const nlohmann::ordered_json j = size_json(c, f, s);
  if (f.json) {
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  print_sizing(std::cout, c, f, s);
  print_limits(std::cout, s);
  if (f.show_layout) print_layout(std::cout, s.layout);
  return kExitOk;
}

}  // namespace

const CommandRegistration kSizeCommand(
    "size", "TBM sizing: cutter layout, thrust, torque, power, RPM and advance rate against the machine's limits",
    run_size, 310);

}  // namespace tbmdem::app
