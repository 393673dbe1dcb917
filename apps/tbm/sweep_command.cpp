// tbm sweep: forces and specific energy over a grid of spacings and penetrations
// (paper §4.1–4.3, Figs. 17–27): the CSM/CFM model at every point and, at a DEM
// fidelity, the linear cutting test beside it, with DEM − CFM in percent.

#include <boost/program_options.hpp>
#include <iostream>
#include <sstream>

#include "command.hpp"
#include "command_line.hpp"
#include "design_inputs.hpp"
#include "design_study.hpp"
#include "tbmdem/models/units.hpp"

namespace tbmdem::app {

namespace po = boost::program_options;
namespace units = models::units;

namespace {

/// "30,40,50" -> metres (number_list's rules); an empty list is refused too.
std::vector<double> parse_list_mm(const std::string& text, const char* flag) {
  std::vector<double> v = number_list(text, flag);
  if (v.empty())
    throw InputError(std::string(flag) + " = '' is not allowed: it must be numbers in mm separated by commas.");
  for (double& x : v) x = units::from_mm(x);
  return v;
}

int run_sweep_command(const std::vector<std::string>& args) {
  DesignFlags flags;
  std::string spacings, penetrations;
  int spacing_count = 0, penetration_count = 0;
  bool json = false;
  po::options_description options(
      "tbm sweep: F_N, F_R, F_S and SE = F_R/(p S) (eq. 1) over a grid of spacings S and penetrations p — the CSM\n"
      "model (eq. 18) everywhere and, at a DEM fidelity, the linear cutting test beside it (DEM − CFM in %).\n"
      "Default grid: the paper's 10 spacings from 30 to 200 mm x p = 4, 6, 8, 10, 12 mm. With --out DIR:\n"
      "DIR/sweep.json, DIR/sweep.csv and the DEM cuts cached in DIR/cache (a rerun simulates nothing twice).\n\n"
      "options");
  add_design_options(options, flags, "cfm", "cfm, or dem (with --preset) / dem-coarse / dem-paper / dem-fine");
  add_bounds_options(options, flags);
  // clang-format off
  options.add_options()
      ("spacings-mm", po::value(&spacings), "spacings, mm, comma-separated (replaces the default grid's)")
      ("penetrations-mm", po::value(&penetrations), "penetrations, mm, comma-separated")
      ("spacing-count", po::value(&spacing_count), "evenly spaced spacings from --spacing-min-mm to --spacing-max-mm")
      ("penetration-count", po::value(&penetration_count),
       "evenly spaced penetrations from --penetration-min-mm to --penetration-max-mm")
      ("json", po::bool_switch(&json), "print one JSON object on stdout")
      ("help,h", "show this help");
  // clang-format on
  po::variables_map vm;
  if (!parse_flags(args, options, vm)) return kExitOk;
  if (vm.count("spacings-mm") && vm.count("spacing-count"))
    throw InputError("--spacings-mm is not allowed with --spacing-count: give the list or the count.");
  if (vm.count("penetrations-mm") && vm.count("penetration-count"))
    throw InputError("--penetrations-mm is not allowed with --penetration-count: give the list or the count.");
  const DesignSetup setup =
      load_design_setup(vm, flags, design::parse_fidelity(flags.fidelity, flags.preset).is_dem(), "sweep");
  design::SweepGrid grid = design::SweepGrid::paper();
  if (vm.count("spacings-mm")) grid.spacings = parse_list_mm(spacings, "--spacings-mm");
  if (vm.count("penetrations-mm")) grid.penetrations = parse_list_mm(penetrations, "--penetrations-mm");
  if (vm.count("spacing-count"))
    grid.spacings =
        design::SweepGrid::even(setup.bounds.spacing_min, setup.bounds.spacing_max, spacing_count, "--spacing-count");
  if (vm.count("penetration-count"))
    grid.penetrations = design::SweepGrid::even(setup.bounds.penetration_min, setup.bounds.penetration_max,
                                                penetration_count, "--penetration-count");
  const nlohmann::ordered_json j = run_sweep_study(setup, grid, "sweep");
  if (json) {
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  auto& out = std::cout;
  const bool dem = setup.fidelity.is_dem();
  out << "tbm sweep: " << j.at("points").size() << " points, CFM"
      << (dem ? " and DEM (" + setup.fidelity.key() + ")" : "") << "; forces in kN, SE in kWh/m³\n\n";
  out << "  " << pad("S mm", 7, true) << pad("p mm", 7, true) << pad("S/p", 7, true) << pad("F_N", 9, true)
      << pad("F_R", 9, true) << pad("SE", 9, true);
  if (dem) out << pad("DEM F_N", 9, true) << pad("DEM F_R", 9, true) << pad("DEM SE", 9, true) << pad("ΔSE %", 8, true);
  out << "\n";
  for (const auto& p : j.at("points")) {
    const auto& c = p.at("cfm");
    out << "  " << pad(table_number(p.at("spacing_mm"), 4), 7, true)
        << pad(table_number(p.at("penetration_mm"), 3), 7, true)
        << pad(table_number(p.at("spacing_to_penetration"), 3), 7, true)
        << pad(table_number(c.at("normal_kN")), 9, true) << pad(table_number(c.at("rolling_kN")), 9, true)
        << pad(table_number(c.at("specific_energy_kWh_m3")), 9, true);
    if (p.contains("dem")) {
      const auto& d = p.at("dem");
      out << pad(table_number(d.at("normal_kN")), 9, true) << pad(table_number(d.at("rolling_kN")), 9, true)
          << pad(table_number(d.at("specific_energy_kWh_m3")), 9, true)
          << pad(table_number(p.at("dem_minus_cfm_percent").at("specific_energy"), 3), 8, true);
    }
    out << "\n";
  }
  return kExitOk;
}

}  // namespace

const CommandRegistration kSweepCommand("sweep", "forces and specific energy over a grid of S and p, DEM beside CFM",
                                        run_sweep_command, 400);

}  // namespace tbmdem::app
