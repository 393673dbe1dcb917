// tbm cfm: one disc cutter's forces from the CSM/CFM model (Rostami; paper eq. 18)
// and the specific energy they imply (eq. 1). The zero-cost fidelity level.

#include <boost/program_options.hpp>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "command_line.hpp"
#include "model_inputs.hpp"
#include "tbmdem/models/csm_model.hpp"
#include "tbmdem/models/specific_energy.hpp"
#include "tbmdem/models/units.hpp"

namespace tbmdem::app {

namespace po = boost::program_options;
using namespace tbmdem::models;

namespace {
int run_cfm(const std::vector<std::string>& args) {
  RockFlags rock_flags;
  CutterFlags cutter_flags;
  CsmFlags csm_flags;
  double spacing_mm = 0.0, penetration_mm = 0.0;
  bool json = false;

  po::options_description options(
      "tbm cfm: the CSM/CFM model's forces on one disc cutter (Rostami 1997; paper eq. 18):\n"
      "  φ = acos((R−p)/R), P0 = C·∛(S σc² σt/(φ√(RT))), F_t = P0 φ R T/(1+ψ), F_N = F_t cos β, F_R = F_t sin β,\n"
      "and the specific energy SE = F_R/(p S) (eq. 1). Files are paths or preset names (data/rocks, data/cutters).\n\n"
      "options");
  add_rock_options(options, rock_flags);
  add_cutter_options(options, cutter_flags);
  // clang-format off
  options.add_options()
      ("spacing-mm", po::value(&spacing_mm)->required(), "spacing S between neighbouring cuts, mm (required)")
      ("penetration-mm", po::value(&penetration_mm)->required(), "penetration p per pass, mm (required)");
  // clang-format on
  add_csm_options(options, csm_flags);
  // clang-format off
  options.add_options()
      ("json", po::bool_switch(&json), "print one JSON object on stdout")
      ("help,h", "show this help");
  // clang-format on
  po::variables_map vm;
  if (!parse_flags(args, options, vm)) return kExitOk;

  const auto rock = load_rock_input(vm, rock_flags);
  const auto cutter = load_cutter_input(vm, cutter_flags);
  const CsmOptions csm = csm_options(csm_flags);
  CuttingGeometry geometry;
  geometry.spacing = units::from_mm(spacing_mm);
  geometry.penetration = units::from_mm(penetration_mm);
  geometry.validate(cutter.value, "--spacing-mm", "--penetration-mm");

  const CsmForces forces = csm_forces(rock.value, cutter.value, geometry, csm);
  const double se = specific_energy(forces.rolling, geometry);

  nlohmann::ordered_json j = csm_json(forces, csm, cutter.value, geometry);
  j["spacing_mm"] = spacing_mm;
  j["penetration_mm"] = penetration_mm;
  j["spacing_to_penetration"] = spacing_mm / penetration_mm;
  j["rock"] = rock_json(rock);
  j["cutter"] = cutter_json(cutter);
  if (json) {
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }

  auto& out = std::cout;
  out << "tbm cfm: CSM/CFM cutter forces (Rostami; paper eq. 18)\n";
  out << "  rock    " << rock.value.name << " (" << rock.file.string() << "): UCS "
      << table_number(units::to_MPa(rock.value.ucs)) << " MPa, BTS " << table_number(units::to_MPa(rock.value.bts))
      << " MPa\n";
  out << "  cutter  " << cutter.value.name << " (" << cutter.file.string() << "): 2R "
      << table_number(units::to_mm(cutter.value.diameter)) << " mm, T "
      << table_number(units::to_mm(cutter.value.tip_width)) << " mm\n";
  out << "  model   C = " << table_number(csm.coefficient, 3) << ", ψ = " << table_number(csm.psi, 3) << ", β rule '"
      << resultant_angle_rule_key(csm.beta_rule) << "'\n\n";
  print_row(out, "spacing S", table_number(spacing_mm), "mm");
  print_row(out, "penetration p", table_number(penetration_mm), "mm");
  print_row(out, "S/p", table_number(spacing_mm / penetration_mm), "");
  print_row(out, "contact angle φ", table_number(units::to_deg(forces.contact_angle)), "deg");
  print_row(out, "crushed-zone pressure P0", table_number(units::to_MPa(forces.crushed_zone_pressure)), "MPa");
  print_row(out, "resultant force F_t", table_number(units::to_kN(forces.resultant)), "kN");
  print_row(out, "resultant angle β", table_number(units::to_deg(forces.resultant_angle)), "deg");
  print_row(out, "normal force F_N", table_number(units::to_kN(forces.normal)), "kN");
  print_row(out, "rolling force F_R", table_number(units::to_kN(forces.rolling)), "kN");
  print_row(out, "cutting coefficient F_R/F_N", table_number(forces.cutting_coefficient()), "");
  print_row(out, "specific energy SE", table_number(units::to_kWh_per_m3(se)), "kWh/m³");
  print_row(out, "F_N / rated load", table_number(forces.normal / cutter.value.rated_load, 3),
            "of " + table_number(units::to_kN(cutter.value.rated_load)) + " kN");
  return kExitOk;
}
}  // namespace

const CommandRegistration kCfmCommand("cfm", "CSM/CFM model: one disc cutter's normal and rolling force, and SE",
                                      run_cfm, 300);

}  // namespace tbmdem::app
