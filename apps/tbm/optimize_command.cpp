// tbm optimize: the spacing and penetration of least specific energy (or of the
// highest penetration rate) within the cutter's rating and the machine's thrust,
// torque and power (NLopt, design_search.hpp), and the TBM sized at the optimum.

#include <boost/program_options.hpp>
#include <iostream>

#include "command.hpp"
#include "command_line.hpp"
#include "design_inputs.hpp"
#include "design_study.hpp"
#include "tbmdem/models/units.hpp"

namespace tbmdem::app {

namespace po = boost::program_options;
namespace units = models::units;

namespace {

int run_optimize(const std::vector<std::string>& args) {
  DesignFlags flags;
  std::string goal = "min-se", local = "none";
  OptimizeSettings settings;
  double spacing_step_mm = 20.0, penetration_step_mm = 2.0;
  bool json = false, no_stencil = false;
  po::options_description options(
      "tbm optimize: NLopt over (S, p) within the bounds — minimize SE (eq. 1), or maximize the penetration rate\n"
      "p·RPM, subject to the cutter's rated load and the machine's thrust, torque and power (eqs. 2–5) as\n"
      "nonlinear constraints. Global stage on the CFM model (GN_ORIG_DIRECT, then LN_COBYLA on the active\n"
      "constraint); optional local stage on DEM (--local dem-coarse: a stencil of cuts around the CFM optimum in\n"
      "one parallel batch, then LN_COBYLA). Then the TBM sized at the optimum. With --out DIR: DIR/optimum.json and\n"
      "the DEM cuts cached in DIR/cache.\n\n"
      "options");
  add_design_options(options, flags, "cfm", "fidelity of the global stage: cfm (the only one it accepts)");
  add_bounds_options(options, flags);
  // clang-format off
  options.add_options()
      ("goal", po::value(&goal)->default_value(goal), "min-se (least specific energy) or max-pr (highest penetration rate)")
      ("local", po::value(&local)->default_value(local),
       "fidelity of the local stage: none, dem (with --preset), dem-coarse, dem-paper or dem-fine")
      ("local-evals", po::value(&settings.local_evaluations)->default_value(settings.local_evaluations),
       "COBYLA evaluations of the local stage (0: the stencil only)")
      ("no-stencil", po::bool_switch(&no_stencil), "local stage: no stencil batch before COBYLA")
      ("spacing-step-mm", po::value(&spacing_step_mm)->default_value(spacing_step_mm),
       "local stage: first step in S (and the stencil's), mm")
      ("penetration-step-mm", po::value(&penetration_step_mm)->default_value(penetration_step_mm),
       "local stage: first step in p (and the stencil's), mm")
      ("direct-evals", po::value(&settings.global.direct_evaluations)->default_value(settings.global.direct_evaluations),
       "global stage: GN_ORIG_DIRECT evaluations")
      ("json", po::bool_switch(&json), "print one JSON object on stdout")
      ("help,h", "show this help");
  // clang-format on
  po::variables_map vm;
  if (!parse_flags(args, options, vm)) return kExitOk;
  if (design::parse_fidelity(flags.fidelity, flags.preset).is_dem())
    throw InputError("--fidelity = " + flags.fidelity +
                     " is not allowed: the global stage runs on cfm; give a DEM fidelity with --local.");
  settings.goal = design::parse_design_goal(goal, "--goal");
  if (local != "none") settings.local = design::parse_fidelity(local, flags.preset, "--local");
  require_in_range("--local-evals", settings.local_evaluations, 0, 1000);
  require_positive("--spacing-step-mm", spacing_step_mm);
  require_positive("--penetration-step-mm", penetration_step_mm);
  settings.spacing_step = units::from_mm(spacing_step_mm);
  settings.penetration_step = units::from_mm(penetration_step_mm);
  settings.stencil = !no_stencil;
  const DesignSetup setup = load_design_setup(vm, flags, settings.local.has_value(), "optimize");
  const nlohmann::ordered_json j = run_optimize_study(setup, settings, "optimize");
  if (json)
    std::cout << j.dump(2) << "\n";
  else
    print_optimum(std::cout, j, "optimize");
  return kExitOk;
}

}  // namespace

const CommandRegistration kOptimizeCommand(
    "optimize", "NLopt design search: S and p of least SE within the cutter's and the machine's limits, then sizing",
    run_optimize, 410);

}  // namespace tbmdem::app
