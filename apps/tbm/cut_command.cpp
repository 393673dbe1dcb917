// tbm cut: the linear cutting test in DEM — a disc cutter rolls twice over
// a bonded rock block, beside its own first groove; forces, specific energy, damage,
// with the CSM model's numbers for the same case beside them.

#include <tbb/info.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "command.hpp"
#include "command_line.hpp"
#include "model_inputs.hpp"
#include "tbmdem/design/evaluation_cache.hpp"
#include "tbmdem/engine/cpu_time.hpp"
#include "tbmdem/io/vtk_output.hpp"
#include "tbmdem/models/atomic_write.hpp"
#include "tbmdem/models/csm_model.hpp"
#include "tbmdem/models/cutting_geometry.hpp"
#include "tbmdem/models/data_files.hpp"
#include "tbmdem/models/preset_files.hpp"
#include "tbmdem/models/specific_energy.hpp"
#include "tbmdem/models/units.hpp"
#include "tbmdem/scenes/cutting_presets.hpp"
#include "tbmdem/scenes/cutting_speed.hpp"
#include "tbmdem/scenes/disc_indentation.hpp"
#include "tbmdem/scenes/linear_cutting.hpp"
#include "tbmdem/scenes/material.hpp"
#include "tbmdem/tools/disc_cutter_tool.hpp"

namespace tbmdem::app {

namespace po = boost::program_options;
using namespace tbmdem::dem;

namespace {

constexpr double kJoulesPerKwh = 3.6e6;

nlohmann::ordered_json pass_json(const PassResult& r) {
  nlohmann::ordered_json j;
  j["normal_kN"] = r.normal.mean / 1e3;
  j["rolling_kN"] = r.rolling.mean / 1e3;
  j["side_kN"] = r.side.mean / 1e3;
  j["normal_sd_kN"] = r.normal.standard_deviation / 1e3;
  j["rolling_sd_kN"] = r.rolling.standard_deviation / 1e3;
  j["side_sd_kN"] = r.side.standard_deviation / 1e3;
  // Standard error of the means (batch means over quarter chords); null when the steady
  // part holds fewer than two batches.
  auto error_json = [&](const ForceStatistics& f) {
    return f.has_standard_error() ? nlohmann::ordered_json(f.standard_error / 1e3) : nlohmann::ordered_json(nullptr);
  };
  j["normal_se_kN"] = error_json(r.normal);
  j["rolling_se_kN"] = error_json(r.rolling);
  j["side_se_kN"] = error_json(r.side);
  j["error_batches"] = r.normal.batches;
  // The rolling force with the prescribed spin's share of the work (F_R − T_y/R).
  j["rolling_equivalent_kN"] = r.rolling_equivalent.mean / 1e3;
  j["rolling_equivalent_se_kN"] = error_json(r.rolling_equivalent);
  j["normal_peak_kN"] = r.normal.maximum / 1e3;
  j["rolling_peak_kN"] = r.rolling.maximum / 1e3;
  j["normal_p95_kN"] = r.normal.percentile95 / 1e3;
  j["rolling_p95_kN"] = r.rolling.percentile95 / 1e3;
  j["specific_energy_kWh_m3"] = r.specific_energy / kJoulesPerKwh;
  j["specific_energy_by_volume_kWh_m3"] = r.specific_energy_by_volume / kJoulesPerKwh;
  j["excavated_volume_cm3"] = r.excavated_volume * 1e6;
  j["detached_particles"] = r.detached_particles;
  j["broken_bonds_tension"] = r.broken_bonds_tension;
  j["broken_bonds_shear"] = r.broken_bonds_shear;
  j["broken_bonds_outside_band"] = r.broken_bonds_outside_band;
  j["debris_cleared_before"] = r.debris_cleared;
  j["steady_from_mm"] = r.steady_from * 1e3;
  j["steady_to_mm"] = r.steady_to * 1e3;
  j["steady_samples"] = r.steady_samples;
  j["cutter_work_J"] = r.cutter_work;
  j["steps"] = r.steps;
  j["wall_seconds"] = r.wall_seconds;
  return j;
}

/// `tbm cut --indent`: the JSON (and DIR/indentation.json, DIR/indentation.csv) or a line.
int report_indentation(const DiscIndentationResult& r, const models::DemMaterial& dem, const std::string& preset,
                       double penetration_mm, const models::Rock& rock, const models::CsmForces& cfm,
                       double cpu_seconds, const std::string& out_dir, bool json) {
  nlohmann::ordered_json j;
  j["material"] = dem.name;
  j["preset"] = preset;
  j["penetration_mm"] = penetration_mm;
  j["force_at_depth_kN"] = r.force_at_depth / 1e3;
  j["peak_force_kN"] = r.peak_force / 1e3;
  j["mean_pressure_MPa"] = r.mean_pressure / 1e6;
  j["contacts_at_depth"] = r.curve.empty() ? 0 : r.curve.back().contacts;
  j["rock_ucs_MPa"] = rock.ucs / 1e6;
  j["csm_crushed_zone_pressure_MPa"] = cfm.crushed_zone_pressure / 1e6;
  j["csm_normal_kN"] = cfm.normal / 1e3;
  j["broken_bonds"] = r.broken_bonds;
  j["broken_bonds_outside_band"] = r.broken_bonds_outside_band;
  j["ejected_particles"] = r.ejected;
  j["particles"] = r.particles;
  j["bonds"] = r.bonds;
  j["steps"] = r.steps;
  j["time_step_s"] = r.time_step;
  j["wall_seconds"] = r.wall_seconds;
  j["cpu_seconds"] = cpu_seconds;
  if (!out_dir.empty()) {
    std::filesystem::create_directories(out_dir);
    std::ostringstream csv;
    csv << std::setprecision(9) << "depth_mm,force_kN,contacts,broken_bonds\n";
    for (const auto& s : r.curve)
      csv << s.depth * 1e3 << ',' << s.force / 1e3 << ',' << s.contacts << ',' << s.broken_bonds << '\n';
    write_file_atomically(std::filesystem::path(out_dir) / "indentation.csv", csv.str());
    write_file_atomically(std::filesystem::path(out_dir) / "indentation.json", j.dump(2) + "\n");
  }
  if (json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "tbm cut --indent: " << dem.name << ", disc pressed to p " << table_number(penetration_mm)
              << " mm: " << table_number(r.force_at_depth / 1e3) << " kN (peak " << table_number(r.peak_force / 1e3)
              << " kN), mean pressure " << table_number(r.mean_pressure / 1e6) << " MPa over the nominal footprint "
              << "(rock UCS " << table_number(rock.ucs / 1e6) << " MPa, CSM crushed-zone pressure "
              << table_number(cfm.crushed_zone_pressure / 1e6) << " MPa); " << r.broken_bonds << " bonds broken ("
              << r.broken_bonds_outside_band << " outside the band), " << r.particles << " spheres, "
              << table_number(cpu_seconds, 3) << " CPU-s\n";
  }
  return kExitOk;
}

struct CutFlags {
  std::string material_file = kDefaultCutMaterial, preset_name = "paper", block = "auto", out_dir;
  RockFlags rock;
  CutterFlags cutter;
  double spacing_mm = 0.0, penetration_mm = 0.0, speed = 0.0, steady_mm = 0.0, side_mm = 0.0, below_mm = 0.0;
  double time_step_safety = 0.0, local_damping = 0.0;
  double fine_radius_mm = 0.0, coarse_radius_mm = 0.0, band_depth_mm = 0.0, fine_diameters = 3.0;
  bool graded = false, free_disc = false, at_rest = false, single_pass = false, indent = false;
  double indent_speed = DiscIndentationOptions{}.speed;
  double vtk_every_mm = -1.0, checkpoint_minutes = 5.0;
  std::uint64_t seed = 1;
  int threads = tbb::info::default_concurrency();
  bool json = false, no_sleep = false, no_gravity = false, progress_flag = false, resume = false;
};

/// The files a cut reads: the fidelity preset, the cutter, the rock of the CSM model
/// beside it and the DEM material (re-sized by the preset).
struct CutInputs {
  const CuttingPreset* preset = nullptr;
  Loaded<models::DiscCutter> cutter;
  Loaded<models::Rock> rock;
  std::filesystem::path material_path;
  models::DemMaterial dem;
  LabMaterial material;
};

/// The CSM model for the same case (the zero-cost cross-check).
struct CsmCheck {
  models::CuttingGeometry geometry;
  models::CsmOptions options;
  models::CsmForces forces;
};

po::options_description cut_options(CutFlags& f) {
  po::options_description options(
      "tbm cut: the linear cutting test in DEM — a disc cutter rolls over a bonded rock block at penetration p\n"
      "(pass 1, unrelieved), then beside that groove at spacing S (pass 2, relieved: the force at spacing S).\n"
      "Forces are the reactions on the cutter: F_N up, F_R against the cut, F_S along the axle; means, spread\n"
      "and peaks over each pass's steady part, SE = F_R/(p S) (eq. 1), and the CSM model's forces beside them.\n\n"
      "options");
  add_cutter_options(options, f.cutter);
  add_rock_options(options, f.rock);
  // clang-format off
  options.add_options()
      ("material", po::value(&f.material_file)->default_value(f.material_file), "DEM material file or preset name (data/materials)")
      ("spacing-mm", po::value(&f.spacing_mm)->required(), "spacing S between the two grooves, mm (required)")
      ("penetration-mm", po::value(&f.penetration_mm)->required(), "penetration p, mm (required)")
      ("preset", po::value(&f.preset_name)->default_value(f.preset_name), ("fidelity: " + cutting_presets_help()).c_str())
      ("speed-m-s", po::value(&f.speed), "cutter speed, m/s (default: the preset's)")
      ("block", po::value(&f.block)->default_value(f.block), "auto (sized from the scene) or paper (0.4 x 0.2 x 0.05 m)")
      ("steady-mm", po::value(&f.steady_mm), "steady length of each pass, mm (auto block; default: the preset's)")
      ("side-margin-mm", po::value(&f.side_mm), "rock beyond each outer groove edge, mm (default max(S, 40))")
      ("depth-margin-mm", po::value(&f.below_mm), "rock below the cut, mm (default max(5p, 45))")
      ("no-sleep", po::bool_switch(&f.no_sleep), "integrate every sphere every step (sleeping off)")
      ("local-damping", po::value(&f.local_damping),
       "Cundall local damping in the cut, in [0, 1) (default: the material's, that of its lab tests)")
      ("free-disc", po::bool_switch(&f.free_disc),
       "the disc turns freely on its bearing, spun by the rock (bearing_rolling_resistance of the cutter file), "
       "instead of the prescribed rolling spin v/R")
      ("single-pass", po::bool_switch(&f.single_pass),
       "the first (unrelieved) pass only: a quick screen; the relieved force at spacing S needs both passes")
      ("at-rest", po::bool_switch(&f.at_rest),
       "no cut: build the block as the cut would, bond it and leave it without the cutter, with the cut's damping "
       "and gravity, for the time both passes take; report broken bonds, ejected spheres and the fastest sphere")
      ("indent", po::bool_switch(&f.indent),
       "no cut: press the disc, not turning, straight down into the block (first groove's line, mid-length) to "
       "p; report the force at p, the mean pressure over the nominal footprint and the damage")
      ("indent-speed-m-s", number_flag(&f.indent_speed),
       "--indent: the disc's downward speed, m/s")
      ("graded", po::bool_switch(&f.graded),
       "a graded block: fine spheres only in the cutting band (both grooves and the ridge, p beyond them, down "
       "to the band depth), growing to the coarse radius away from it")
      ("fine-radius-mm", po::value(&f.fine_radius_mm), "graded: mean sphere radius in the band, mm (default p / (2 x "
       "--fine-diameters-per-p))")
      ("fine-diameters-per-p", po::value(&f.fine_diameters)->default_value(f.fine_diameters),
       "graded: p over the fine sphere diameter when --fine-radius-mm is not given, in [0.5, 10]")
      ("coarse-radius-mm", po::value(&f.coarse_radius_mm), "graded: mean sphere radius far from the band, mm "
       "(default: the material's, or the preset's)")
      ("band-depth-mm", po::value(&f.band_depth_mm), "graded: the band's depth below the top face, mm (default 3 p)")
      ("no-gravity", po::bool_switch(&f.no_gravity), "a scene without gravity (to study what settles the debris)")
      ("seed", po::value(&f.seed)->default_value(f.seed), "packing seed")
      ("threads", po::value(&f.threads)->default_value(f.threads), "TBB threads")
      ("out", po::value(&f.out_dir), "write summary.json and forces.csv into DIR")
      ("vtk-every-mm", po::value(&f.vtk_every_mm),
       "with --out: ParaView frames (DIR/vtk/*.pvd: spheres with damage and displacement, cracks, the cutter) every\n"
       "X mm of cutter travel (0: the start and the end of each pass only)")
      ("time-step-safety", po::value(&f.time_step_safety),
       "time step as a fraction of the estimated critical step, in (0, 1] (default: the preset's, 0.5 coarse, "
       "0.8 paper and fine; a fidelity knob: docs/cut.md)")
      ("checkpoint-minutes", po::value(&f.checkpoint_minutes)->default_value(f.checkpoint_minutes),
       "with --out: write DIR/cut.checkpoint every M minutes of wall time (0: never); removed when the cut ends")
      ("resume", po::bool_switch(&f.resume), "with --out: continue from DIR/cut.checkpoint (bitwise the same result)")
      ("progress", po::bool_switch(&f.progress_flag), "progress on stderr even when it is not a terminal")
      ("json", po::bool_switch(&f.json), "print one JSON object on stdout")
      ("help,h", "show this help");
  // clang-format on
  return options;
}

/// The modes (cut, --at-rest, --indent) and the flags each takes.
void refuse_mode_conflicts(const po::variables_map& vm, const CutFlags& f) {
  require_in_range("--threads", f.threads, 1, 256);
  if (f.at_rest && (f.resume || vm.count("vtk-every-mm")))
    throw InputError("--at-rest runs no cut: it takes neither --resume nor --vtk-every-mm.");
  if (f.indent && (f.at_rest || f.resume || f.free_disc || vm.count("vtk-every-mm")))
    throw InputError(
        "--indent presses the disc without a cut: it takes none of --at-rest, --resume, --free-disc "
        "and --vtk-every-mm.");
  if (!f.indent && !vm["indent-speed-m-s"].defaulted())
    throw InputError("--indent-speed-m-s is the speed of an indentation: give --indent with it.");
  if (f.block != "auto" && f.block != "paper")
    throw InputError("--block = " + f.block + " is not allowed: it must be auto or paper.");
}

CutInputs load_cut_inputs(const po::variables_map& vm, const CutFlags& f) {
  CutInputs in;
  in.preset = &cutting_preset(f.preset_name);
  in.cutter = load_cutter_input(vm, f.cutter);
  in.rock = load_rock_input(vm, f.rock);
  in.material_path = models::resolve_preset_file(f.material_file, models::PresetKind::Material);
  in.dem = models::load_dem_material(in.material_path);
  if (in.preset->radius > 0.0) in.dem.radius_mean = in.preset->radius;
  in.material = make_lab_material(in.dem);
  return in;
}

/// --graded and the flags that shape the graded block (refused without it).
void apply_graded_flags(const po::variables_map& vm, const CutFlags& f, LinearCuttingOptions& o) {
  const bool graded_flags = vm.count("fine-radius-mm") || vm.count("coarse-radius-mm") || vm.count("band-depth-mm") ||
                            !vm["fine-diameters-per-p"].defaulted();
  if (graded_flags && !f.graded)
    throw InputError(
        "--fine-radius-mm, --coarse-radius-mm, --band-depth-mm and --fine-diameters-per-p shape a "
        "graded block: give --graded with them.");
  if (!f.graded) return;
  o.graded.enabled = true;
  set_positive_mm(vm, "fine-radius-mm", f.fine_radius_mm, o.graded.fine_radius);
  require_in_range("--fine-diameters-per-p", f.fine_diameters, 0.5, 10.0);
  o.graded.penetration_diameters = f.fine_diameters;
  set_positive_mm(vm, "coarse-radius-mm", f.coarse_radius_mm, o.graded.coarse_radius);
  set_positive_mm(vm, "band-depth-mm", f.band_depth_mm, o.graded.band_depth);
}

/// The scene: the preset's, then each flag given.
LinearCuttingOptions cut_scene_options(const po::variables_map& vm, const CutFlags& f, const CutInputs& in) {
  LinearCuttingOptions o;
  apply_cutting_preset(*in.preset, in.dem, o);
  o.spacing = models::units::from_mm(f.spacing_mm);
  o.penetration = models::units::from_mm(f.penetration_mm);
  if (vm.count("speed-m-s")) o.speed = f.speed;
  o.paper_block = f.block == "paper";
  if (vm.count("steady-mm")) o.margins.steady_length = models::units::from_mm(f.steady_mm);
  set_positive_mm(vm, "side-margin-mm", f.side_mm, o.margins.side);
  set_positive_mm(vm, "depth-margin-mm", f.below_mm, o.margins.below);
  o.sleeping = !f.no_sleep;
  if (vm.count("local-damping")) {
    require_in_range("--local-damping", f.local_damping, 0.0, 1.0, true, false);
    o.local_damping = f.local_damping;
  }
  if (f.free_disc) o.spin = DiscSpin::Free;
  o.second_pass = !f.single_pass;
  apply_graded_flags(vm, f, o);
  if (vm.count("time-step-safety")) {
    require_in_range("--time-step-safety", f.time_step_safety, 0.0, 1.0, false, true);
    o.safety_factor = f.time_step_safety;
  }
  o.gravity = !f.no_gravity;
  o.seed = f.seed;
  return o;
}

/// S and p against the disc, named by their flags and in mm (the scene's own check speaks SI).
void check_cut_geometry(const CutFlags& f, const models::DiscCutter& cutter) {
  models::CuttingGeometry asked;
  asked.spacing = models::units::from_mm(f.spacing_mm);
  asked.penetration = models::units::from_mm(f.penetration_mm);
  asked.validate(cutter, "--spacing-mm", "--penetration-mm");
  // The cut's block is sized for p up to a tenth of the disc radius.
  require_in_range("--penetration-mm (penetration, at most a tenth of the disc radius)", f.penetration_mm, 0.1,
                   models::units::to_mm(0.1 * cutter.radius()));
}

/// Most VTK frames one cut may write (each a few MB at the paper's resolution).
constexpr double kMaxVtkFrames = 2000.0;

/// --vtk-every-mm: the scene writes a frame into `frames` (made at the first) as the cutter moves.
void add_vtk_frames(const po::variables_map& vm, const CutFlags& f, double cutter_diameter, LinearCuttingOptions& o,
                    std::unique_ptr<VtkFrameSeries>& frames) {
  if (!vm.count("vtk-every-mm")) return;
  require_non_negative("--vtk-every-mm", f.vtk_every_mm);
  if (f.out_dir.empty()) throw InputError("--vtk-every-mm was given without --out: the frames need a folder.");
  o.frame_every = models::units::from_mm(f.vtk_every_mm);
  const std::filesystem::path vtk_dir = std::filesystem::path(f.out_dir) / "vtk";
  if (o.frame_every > 0.0) {
    // A pass travels its steady part and at most a disc diameter on either side.
    const double travel = (o.second_pass ? 2.0 : 1.0) * (o.margins.steady_length + 2.0 * cutter_diameter);
    const double count = travel / o.frame_every + 3.0;  // and one at the start and at each pass's end
    const double least_mm = std::ceil(100.0 * models::units::to_mm(travel / (kMaxVtkFrames - 3.0))) / 100.0;
    if (count > kMaxVtkFrames)
      throw InputError("--vtk-every-mm = " + format_number(f.vtk_every_mm) + " would write about " +
                       format_number(std::round(count)) + " frames: it must be at least " + format_number(least_mm) +
                       " mm for this cut (at most " + format_number(kMaxVtkFrames) + " frames).");
    std::fprintf(stderr, "tbm cut: writing up to %.0f VTK frames into %s (one every %g mm of travel)\n", count,
                 vtk_dir.c_str(), f.vtk_every_mm);
  }
  o.frame = [&frames, vtk_dir](const Simulation& sim, const DiscCutterTool& tool, int pass) {
    if (pass == 0) frames = std::make_unique<VtkFrameSeries>(vtk_dir, capture_particle_reference(sim));
    // The cutter's turn: the distance rolled from x = 0 over R (rolling without slip).
    frames->write(sim, &tool, tool.pivot().x() / tool.radius());
  };
}

/// DIR/cut.checkpoint with --out (unless --checkpoint-minutes 0 without --resume); empty: none.
std::filesystem::path add_checkpoint(const po::variables_map& vm, const CutFlags& f, LinearCuttingOptions& o) {
  require_in_range("--checkpoint-minutes", f.checkpoint_minutes, 0.0, 1e4);
  if (f.resume && f.out_dir.empty())
    throw InputError("--resume was given without --out: the checkpoint is DIR/cut.checkpoint.");
  if (!vm["checkpoint-minutes"].defaulted() && f.out_dir.empty())
    throw InputError("--checkpoint-minutes was given without --out: the checkpoint is DIR/cut.checkpoint.");
  const std::filesystem::path checkpoint_file = f.out_dir.empty() || (f.checkpoint_minutes == 0.0 && !f.resume)
                                                    ? std::filesystem::path()
                                                    : std::filesystem::path(f.out_dir) / "cut.checkpoint";
  if (!checkpoint_file.empty()) {
    std::filesystem::create_directories(f.out_dir);
    o.checkpoint.file = checkpoint_file;
    o.checkpoint.every_seconds = f.checkpoint_minutes > 0.0 ? 60.0 * f.checkpoint_minutes : 1e30;
    o.checkpoint.resume = f.resume;
    if (f.resume && !std::filesystem::exists(checkpoint_file))
      std::fprintf(stderr, "tbm cut: no checkpoint %s yet: starting from the beginning\n", checkpoint_file.c_str());
    if (!f.resume && std::filesystem::exists(std::filesystem::symlink_status(checkpoint_file)))
      throw InputError("the checkpoint " + checkpoint_file.string() +
                       " holds a cut under way: --resume continues it; delete it to start the cut again.");
  }
  return checkpoint_file;
}

/// v/v* of the disc's motion (`disc_speed`, m/s, down or along), with a warning above
/// the quasi-static bound.
double checked_speed_number(double disc_speed, const models::DemMaterial& dem) {
  const double speed_number = cutting_speed_number(disc_speed, dem);
  if (speed_number > kQuasiStaticSpeedNumber)
    std::fprintf(
        stderr,
        "tbm cut: warning: the cutter speed %.3g m/s is %.2f v* (v* = sigma_b/sqrt(rho E_c) = %.3g m/s for %s); "
        "above %.2f v* the forces grow with the speed (docs/cut.md), so they overstate the "
        "quasi-static forces.\n",
        disc_speed, speed_number, bond_strength_wave_speed(dem), dem.name.c_str(), kQuasiStaticSpeedNumber);
  return speed_number;
}

/// A warning when the fixed base lies close enough under the cut to carry part of its
/// load: below max(5 p, 45 mm) F_N reads high (+14 % at 30 mm, S 80 / p 6), and at a
/// few p it reads many times the CSM's.
void warn_if_the_base_props_the_cut(const LinearCuttingOptions& o, const models::DiscCutter& cutter) {
  const BlockMargins m = effective_margins(o, cutter);
  const double fair = std::max(5.0 * o.penetration, 0.045);
  if (o.paper_block || m.below >= fair) return;
  std::fprintf(stderr,
               "tbm cut: warning: the fixed base is %.3g mm below the cut, less than max(5 p, 45 mm) = %.3g mm: "
               "it props the cut and carries part of its load, so F_N and F_R read high (docs/cut.md).\n",
               models::units::to_mm(m.below), models::units::to_mm(fair));
}

/// The cut's local damping: the flag's, or the material's (that of its lab tests).
double cut_damping(const LinearCuttingOptions& o, const LabMaterial& material) {
  return o.local_damping >= 0.0 ? o.local_damping : material.local_damping;
}

/// `tbm cut --at-rest`: the block left without the cutter; exit 0 when it stands.
int run_at_rest(const CutInputs& in, const CutFlags& f, LinearCuttingOptions& o) {
  o.checkpoint = {};
  tbb::task_arena arena(f.threads);
  BlockAtRest rest;
  arena.execute([&] { rest = run_block_at_rest(in.material, in.cutter.value, o); });
  nlohmann::ordered_json j;
  j["material"] = in.dem.name;
  j["preset"] = in.preset->name;
  j["spacing_mm"] = f.spacing_mm;
  j["penetration_mm"] = f.penetration_mm;
  j["local_damping"] = cut_damping(o, in.material);
  j["graded"] = o.graded.enabled;
  j["particles"] = rest.spheres;
  j["bonds"] = rest.bonds;
  j["simulated_seconds"] = rest.simulated_seconds;
  j["steps"] = rest.steps;
  j["broken_bonds"] = rest.broken_bonds;
  j["ejected_particles"] = rest.ejected;
  j["max_speed_m_s"] = rest.max_speed;
  j["kinetic_energy_J"] = rest.kinetic_energy;
  j["fastest_bonds"] = rest.fastest_bonds;
  j["stands"] = rest.broken_bonds == 0 && rest.ejected == 0;
  if (!f.out_dir.empty()) {
    std::filesystem::create_directories(f.out_dir);
    write_file_atomically(std::filesystem::path(f.out_dir) / "at_rest.json", j.dump(2) + "\n");
  }
  if (f.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "tbm cut --at-rest: " << in.material.law->name() << " material " << in.dem.name << ", block of S "
              << table_number(f.spacing_mm) << " / p " << table_number(f.penetration_mm) << " mm, " << rest.spheres
              << " spheres, " << rest.bonds << " bonds, left " << table_number(rest.simulated_seconds, 3)
              << " s without the cutter (" << rest.steps << " steps, local damping "
              << table_number(cut_damping(o, in.material), 3) << "): " << rest.broken_bonds << " bonds broken, "
              << rest.ejected << " spheres ejected, fastest sphere " << table_number(rest.max_speed * 1e3, 3)
              << " mm/s (" << rest.fastest_bonds << " bonds) — "
              << (rest.broken_bonds == 0 && rest.ejected == 0 ? "it stands" : "it does NOT stand") << "\n";
  }
  return rest.broken_bonds == 0 && rest.ejected == 0 ? kExitOk : kExitSimulation;
}

CsmCheck csm_check(const LinearCuttingOptions& o, const CutInputs& in) {
  CsmCheck c;
  c.geometry.spacing = o.spacing;
  c.geometry.penetration = o.penetration;
  c.geometry.validate(in.cutter.value, "--spacing-mm", "--penetration-mm");
  c.forces = models::csm_forces(in.rock.value, in.cutter.value, c.geometry, c.options);
  return c;
}

/// `tbm cut --indent`: the disc pressed into the block of the cut's scene.
int run_indentation(const CutInputs& in, const CutFlags& f, const LinearCuttingOptions& o,
                    const models::CsmForces& cfm) {
  DiscIndentationOptions io;
  io.scene = o;
  io.scene.checkpoint = {};
  require_in_range("--indent-speed-m-s", f.indent_speed, 1e-4, 10.0);
  io.speed = f.indent_speed;
  const bool show = f.progress_flag || ::isatty(2);
  if (show)
    io.progress = [](const IndentationProgress& p) {
      const double done = (p.depth - p.start_depth) / (p.final_depth - p.start_depth);
      std::fprintf(stderr, "\rtbm cut --indent: disc at %6.2f of %5.2f mm, wall %.0f s, ETA %.0f s   ", p.depth * 1e3,
                   p.final_depth * 1e3, p.wall_seconds, done > 0.0 ? p.wall_seconds * (1.0 - done) / done : 0.0);
      std::fflush(stderr);
    };
  tbb::task_arena arena(f.threads);
  const double cpu0 = process_cpu_seconds();
  const DiscIndentationResult r = run_disc_indentation(in.material, in.cutter.value, io, &arena);
  if (show) std::fprintf(stderr, "\n");
  return report_indentation(r, in.dem, in.preset->name, f.penetration_mm, in.rock.value, cfm,
                            process_cpu_seconds() - cpu0, f.out_dir, f.json);
}

/// Both passes (or the first), with progress on stderr when it is a terminal or --progress.
LinearCuttingResult run_cutting(const CutInputs& in, const CutFlags& f, const LinearCuttingOptions& o) {
  const bool show_progress = f.progress_flag || ::isatty(2);
  auto progress = [&](const LinearCuttingProgress& p) {
    if (!show_progress) return;
    std::fprintf(stderr,
                 "\rtbm cut: pass %d, cutter at %6.1f of %6.1f mm, simulated %.4f s, wall %.0f s, ETA %.0f s   ",
                 p.pass, p.cutter_x * 1e3, p.pass_end_x * 1e3, p.simulated_time, p.wall_seconds, p.eta_seconds);
    std::fflush(stderr);
  };
  tbb::task_arena arena(f.threads);
  LinearCuttingResult r = run_linear_cutting_test(in.material, in.cutter.value, o, &arena, progress);
  if (show_progress) std::fprintf(stderr, "\n");
  return r;
}

/// summary.json: the reported pass's numbers on top, then the scene, the run and the CSM model.
nlohmann::ordered_json cut_json(const LinearCuttingResult& r, const CutInputs& in, const CutFlags& f,
                                const LinearCuttingOptions& o, double speed_number, const CsmCheck& csm) {
  // The reported pass: the relieved one (the force at spacing S), or the only one.
  nlohmann::ordered_json j = pass_json(f.single_pass ? r.pass1 : r.pass2);
  j["reported_pass"] = f.single_pass ? 1 : 2;
  j["pass1"] = pass_json(r.pass1);
  j["spacing_mm"] = f.spacing_mm;
  j["penetration_mm"] = f.penetration_mm;
  j["spacing_to_penetration"] = f.spacing_mm / f.penetration_mm;
  j["preset"] = in.preset->name;
  j["speed_m_s"] = o.speed;
  j["strength_wave_speed_m_s"] = bond_strength_wave_speed(in.dem);  // v* = σ_b/√(ρ E_c)
  j["cutting_speed_number"] = speed_number;                         // v/v*
  // At or below the presets' bound 0.27 v*: not proof of rate-free forces (docs/studies/2026-12-12-fidelity/README.md
  // "A slower cutter").
  j["quasi_static"] = speed_number <= kQuasiStaticSpeedNumber;
  j["sleeping"] = o.sleeping;
  j["gravity"] = o.gravity;
  j["local_damping"] = cut_damping(o, in.material);
  j["free_disc"] = o.spin == DiscSpin::Free;
  j["single_pass"] = f.single_pass;
  j["graded"] = o.graded.enabled;
  j["zones"] = {{"fine", r.zones.fine},
                {"graded", r.zones.graded},
                {"coarse", r.zones.coarse},
                {"fine_radius_mm", r.zones.fine_radius * 1e3},
                {"coarse_radius_mm", r.zones.coarse_radius * 1e3}};
  j["loose_spheres_left_out"] = r.loose_removed;
  j["awake_fraction"] = r.awake_fraction;
  j["broken_bonds"] = r.broken_bonds.size();
  j["bonds"] = r.bonds;
  j["particles"] = r.particles;
  j["ejected_particles"] = r.ejected;
  j["sphere_radius_mm"] = in.dem.radius_mean * 1e3;
  j["block_mm"] = {r.block_length * 1e3, r.block_width * 1e3, r.block_depth * 1e3};
  j["cuts_y_mm"] = {r.first_cut_y * 1e3, r.second_cut_y * 1e3};
  j["steps"] = r.steps;
  j["time_step_s"] = r.time_step;
  j["time_step_safety"] = o.safety_factor;
  j["threads"] = f.threads;
  j["seed"] = f.seed;
  j["packing_seconds"] = r.packing_seconds;
  j["wall_seconds"] = r.wall_seconds;
  j["cpu_seconds"] = r.cpu_seconds;  // all threads; a resumed run counts the time before its checkpoint
  {
    const StageSeconds& e = r.engine_seconds;  // where the engine's time went (the rest: packing, sampling, files)
    j["engine_seconds"] = {
        {"neighbour", e.neighbour}, {"pair_forces", e.pair_forces}, {"boundary_forces", e.boundary_forces},
        {"gather", e.gather},       {"breakage", e.breakage},       {"integrate_and_sleep", e.integrate},
        {"total", e.total()}};
  }
  j["resumed"] = r.resumed;
  j["checkpoints_written"] = r.checkpoints_written;
  {
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(r.state_hash));
    j["state_hash"] = hash;  // the engine's final state: equal hashes, equal runs
  }
  j["material"] = in.dem.name;
  j["material_file"] = models::data_relative_name(in.material_path);
  j["cutter"] = cutter_json(in.cutter);
  nlohmann::ordered_json c = csm_json(csm.forces, csm.options, in.cutter.value, csm.geometry);
  c["rock"] = in.rock.value.name;
  c["specific_energy_kWh_m3"] = models::specific_energy(csm.forces.rolling, csm.geometry) / kJoulesPerKwh;
  j["cfm"] = c;
  return j;
}

/// DIR/forces.csv and DIR/summary.json (`j` gains the names of the files and frames).
void write_cut_files(const std::string& out_dir, const LinearCuttingResult& r, const VtkFrameSeries* frames,
                     nlohmann::ordered_json& j) {
  const std::filesystem::path dir(out_dir);
  write_file_atomically(dir / "forces.csv", design::force_history_csv(r.history));
  j["forces_file"] = (dir / "forces.csv").string();
  if (frames) j["vtk_frames"] = frames->frames(), j["vtk_folder"] = frames->directory().string();
  write_file_atomically(dir / "summary.json", j.dump(2) + "\n");
}

/// The scene in two lines, then both passes and the CSM model side by side.
void print_cut(std::ostream& out, const LinearCuttingResult& r, const CutInputs& in, const CutFlags& f,
               const LinearCuttingOptions& o, double speed_number, const CsmCheck& csm) {
  const models::DemMaterial& dem = in.dem;
  out << "tbm cut: linear cutting test, " << in.material.law->name() << " material " << dem.name << " ("
      << table_number(dem.radius_mean * 1e3, 3) << " mm spheres, preset " << in.preset->name << "), S "
      << table_number(f.spacing_mm) << " mm, p " << table_number(f.penetration_mm) << " mm, v " << table_number(o.speed)
      << " m/s (" << table_number(speed_number, 3) << " v*; paper and fine cut at "
      << table_number(kQuasiStaticSpeedNumber, 3) << " v*, where forces may still read high)\n  block "
      << table_number(r.block_length * 1e3) << " x " << table_number(r.block_width * 1e3) << " x "
      << table_number(r.block_depth * 1e3) << " mm, " << r.particles << " spheres, " << r.bonds << " bonds, " << r.steps
      << " steps, " << table_number(r.wall_seconds, 3) << " s on " << f.threads << " thread(s)\n";
  if (o.graded.enabled)
    out << "  graded: " << r.zones.fine << " fine (" << table_number(r.zones.fine_radius * 1e3, 3) << " mm), "
        << r.zones.graded << " graded, " << r.zones.coarse << " coarse ("
        << table_number(r.zones.coarse_radius * 1e3, 3) << " mm) spheres\n";
  out << "  local damping " << table_number(cut_damping(o, in.material), 3) << ", disc "
      << (o.spin == DiscSpin::Free ? "turning freely on its bearing" : "spin prescribed (v/R)") << "\n\n";
  out << "  " << pad("", 28) << pad("pass 1", 12, true) << pad("pass 2", 12, true) << pad("CSM", 12, true) << "\n";
  auto line = [&](const std::string& name, double a, double b, double c_value, const std::string& unit) {
    auto cell = [](double v) { return std::isnan(v) ? std::string("—") : table_number(v); };  // — : undefined
    if (f.single_pass) b = std::nan("");                                                      // no second pass was cut
    out << "  " << pad(name, 28) << pad(cell(a), 12, true) << pad(cell(b), 12, true)
        << pad(std::isnan(c_value) ? "" : table_number(c_value), 12, true) << "  " << unit << "\n";
  };
  const models::CsmForces& cfm = csm.forces;
  const double none = std::nan("");
  line("normal force F_N (mean)", r.pass1.normal.mean / 1e3, r.pass2.normal.mean / 1e3, cfm.normal / 1e3, "kN");
  line("rolling force F_R (mean)", r.pass1.rolling.mean / 1e3, r.pass2.rolling.mean / 1e3, cfm.rolling / 1e3, "kN");
  line("side force F_S (mean)", r.pass1.side.mean / 1e3, r.pass2.side.mean / 1e3, none, "kN");
  auto error = [&](const ForceStatistics& s) { return s.has_standard_error() ? s.standard_error / 1e3 : none; };
  line("F_R + spin share (F_R - T/R)", r.pass1.rolling_equivalent.mean / 1e3, r.pass2.rolling_equivalent.mean / 1e3,
       none, "kN");
  line("F_N standard error of mean", error(r.pass1.normal), error(r.pass2.normal), none, "kN");
  line("F_R standard error of mean", error(r.pass1.rolling), error(r.pass2.rolling), none, "kN");
  line("F_N peak (max / 95 %)", r.pass1.normal.maximum / 1e3, r.pass2.normal.maximum / 1e3, none, "kN");
  line("F_N 95th percentile", r.pass1.normal.percentile95 / 1e3, r.pass2.normal.percentile95 / 1e3, none, "kN");
  line("specific energy (eq. 1)", r.pass1.specific_energy / kJoulesPerKwh, r.pass2.specific_energy / kJoulesPerKwh,
       models::specific_energy(cfm.rolling, csm.geometry) / kJoulesPerKwh, "kWh/m³");
  line("work / excavated volume", r.pass1.specific_energy_by_volume / kJoulesPerKwh,
       r.pass2.specific_energy_by_volume / kJoulesPerKwh, none, "kWh/m³");
  line("broken bonds", double(r.pass1.broken_bonds_tension + r.pass1.broken_bonds_shear),
       double(r.pass2.broken_bonds_tension + r.pass2.broken_bonds_shear), none, "");
  line("broken outside the band", double(r.pass1.broken_bonds_outside_band), double(r.pass2.broken_bonds_outside_band),
       none, "");
  line("debris cleared before it", 0.0, double(r.pass2.debris_cleared), none, "");
  line("detached spheres", double(r.pass1.detached_particles), double(r.pass2.detached_particles), none, "");
  line("steady part from", r.pass1.steady_from * 1e3, r.pass2.steady_from * 1e3, none, "mm");
  line("steady part to", r.pass1.steady_to * 1e3, r.pass2.steady_to * 1e3, none, "mm");
}

int run_cut(const std::vector<std::string>& args) {
  CutFlags f;
  const po::options_description options = cut_options(f);
  po::variables_map vm;
  if (!parse_flags(args, options, vm)) return kExitOk;
  refuse_mode_conflicts(vm, f);
  const CutInputs in = load_cut_inputs(vm, f);
  LinearCuttingOptions o = cut_scene_options(vm, f, in);
  std::unique_ptr<VtkFrameSeries> frames;  // made by the scene at its first frame
  add_vtk_frames(vm, f, in.cutter.value.diameter, o, frames);
  const std::filesystem::path checkpoint_file = add_checkpoint(vm, f, o);
  check_cut_geometry(f, in.cutter.value);
  o.validate(in.cutter.value);
  const double speed_number = checked_speed_number(f.indent ? f.indent_speed : o.speed, in.dem);
  warn_if_the_base_props_the_cut(o, in.cutter.value);
  if (f.at_rest) return run_at_rest(in, f, o);

  const CsmCheck csm = csm_check(o, in);
  if (f.indent) return run_indentation(in, f, o, csm.forces);

  const LinearCuttingResult r = run_cutting(in, f, o);
  if (!checkpoint_file.empty()) std::filesystem::remove(checkpoint_file);  // the cut is complete
  nlohmann::ordered_json j = cut_json(r, in, f, o, speed_number, csm);
  if (!f.out_dir.empty()) write_cut_files(f.out_dir, r, frames.get(), j);
  if (f.json) {
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  print_cut(std::cout, r, in, f, o, speed_number, csm);
  return kExitOk;
}

}  // namespace

const CommandRegistration kCutCommand("cut", "linear cutting test in DEM: forces of a disc cutter on bonded rock",
                                      run_cut, 200);

}  // namespace tbmdem::app
