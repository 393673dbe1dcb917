// tbm design: the whole design study in one command — a CFM sweep of the
// paper's grid, the NLopt search for S and p within the cutter's and the machine's
// limits, DEM cuts around the optimum (a stencil in one parallel batch, then
// COBYLA), the TBM sized at the optimum, and the report.

#include <boost/program_options.hpp>
#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>

#include "command.hpp"
#include "command_line.hpp"
#include "design_inputs.hpp"
#include "design_study.hpp"
#include "job_ranks.hpp"
#include "report_writer.hpp"

namespace tbmdem::app {

namespace po = boost::program_options;

namespace {

constexpr const char* kDefaultStudyFolder = "tbm-design";

int run_design(const std::vector<std::string>& args) {
  DesignFlags flags;
  flags.out = kDefaultStudyFolder;
  std::string goal = "min-se";
  OptimizeSettings settings;
  settings.local_evaluations = 6;  // the stencil (its first 3 COBYLA points) + about 3 new cuts
  bool dem_sweep = false;
  po::options_description options(
      "tbm design: from a rock and a machine to a cutterhead design. Defaults: the paper's granite, the 17-inch\n"
      "(432 mm) disc, the 8 m gripper TBM, the shipped calibrated material; a CFM sweep of the paper's grid (S 30…200\n"
      "mm x p 4…12 mm), the NLopt search (GN_ORIG_DIRECT + LN_COBYLA on the CFM), DEM cuts at the coarse preset\n"
      "around the optimum (a stencil in one parallel batch, then LN_COBYLA), the TBM sized at the optimum, and\n"
      "the report (report.html, report.md, results.json, plots/) in --out. Cuts are cached in DIR/cache: a rerun\n"
      "simulates nothing twice.\n\n"
      "options");
  add_design_options(options, flags, "dem-coarse",
                     "fidelity of the cuts around the optimum: dem-coarse, dem-paper, dem-fine, dem (with --preset), "
                     "or cfm (no DEM)");
  add_bounds_options(options, flags);
  // clang-format off
  options.add_options()
      ("goal", po::value(&goal)->default_value(goal), "min-se (least specific energy) or max-pr (highest penetration rate)")
      ("local-evals", po::value(&settings.local_evaluations)->default_value(settings.local_evaluations),
       "COBYLA evaluations on DEM after the stencil (0: the stencil only)")
      ("dem-sweep", po::bool_switch(&dem_sweep), "also run DEM at every sweep point (50 cuts on the default grid)")
      ("help,h", "show this help");
  // clang-format on
  po::variables_map vm;
  if (!parse_flags(args, options, vm)) return kExitOk;
  const auto start = std::chrono::steady_clock::now();
  settings.goal = design::parse_design_goal(goal, "--goal");
  require_in_range("--local-evals", settings.local_evaluations, 0, 1000);
  const design::Fidelity fidelity = design::parse_fidelity(flags.fidelity, flags.preset, "--fidelity");
  if (dem_sweep && !fidelity.is_dem())
    throw InputError("--dem-sweep is not allowed with --fidelity cfm: the sweep's DEM cuts need a DEM fidelity.");
  const DesignSetup setup = load_design_setup(vm, flags, fidelity.is_dem(), "design");
  if (fidelity.is_dem()) settings.local = fidelity;

  std::fprintf(stderr, "tbm design: [1/3] sweep of the grid (%s)\n", dem_sweep ? fidelity.key().c_str() : "cfm");
  DesignSetup sweep_setup = setup;
  if (!dem_sweep) sweep_setup.fidelity = design::Fidelity::cfm();
  run_sweep_study(sweep_setup, design::SweepGrid::paper(), "design");
  std::fprintf(stderr, "tbm design: [2/3] design search and sizing\n");
  const nlohmann::ordered_json optimum = run_optimize_study(setup, settings, "design");
  std::fprintf(stderr, "tbm design: [3/3] report\n");
  if (job_ranks().is_root()) write_design_report(setup.out, "design");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  print_optimum(std::cout, optimum, "design");
  std::cout << "\n  study folder " << setup.out.string() << " (report.html, report.md, results.json), " << std::fixed
            << std::setprecision(0) << seconds << " s\n";
  return kExitOk;
}

}  // namespace

const CommandRegistration kDesignCommand(
    "design", "the whole design study: sweep, NLopt search, DEM around the optimum, sizing and report", run_design,
    420);

}  // namespace tbmdem::app
