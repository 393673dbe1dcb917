// tbm calibrate: fit a DEM material's micro-parameters to a rock's UCS, BTS, E and ν
// with Ceres and the virtual laboratory, check the fit on held-out
// packing seeds, and write the material file with its provenance.

#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "command.hpp"
#include "command_line.hpp"
#include "job_ranks.hpp"
#include "model_inputs.hpp"
#include "tbmdem/calibration/calibration.hpp"
#include "tbmdem/calibration/lab_objective.hpp"
#include "tbmdem/calibration/material_file.hpp"
#include "tbmdem/laws/contact_laws.hpp"
#include "tbmdem/models/atomic_write.hpp"
#include "tbmdem/models/data_files.hpp"
#include "tbmdem/models/preset_files.hpp"
#include "tbmdem/scenes/cutting_presets.hpp"
#include "tbmdem/scenes/material.hpp"

namespace tbmdem::app {

namespace po = boost::program_options;
using namespace tbmdem::calibration;

namespace {

/// Table 1 is reproduced when the held-out means are within these.
constexpr double kTable1RelativeTolerance = 0.05;  ///< UCS, BTS, E
constexpr double kTable1PoissonTolerance = 0.02;   ///< ν, absolute

struct CalibrateFlags {
  std::string rock = kDefaultRock, preset = "coarse", law = "elastic-brittle", start = kDefaultDemMaterial;
  std::string out, name, jacobian = "dimensional", fix;
  double particles_across = 10.0, strain_rate = dem::LabPropertiesOptions{}.strain_rate;
  double bond_range = 0.0, shear_to_tensile = 0.0, bond_friction = 1.0;  // 0: the start material's
  double bond_radius_factor = 1.0;
  double bond_moment_factor = 1.0;
  double weight_ucs = 1.0, weight_bts = 1.0, weight_e = 1.0, weight_nu = 1.0;
  double tolerance = CalibrationTargets{}.relative_tolerance, tolerance_nu = CalibrationTargets{}.poisson_tolerance;
  double difference_step = CalibrationOptions{}.difference_step;
  int max_iterations = CalibrationOptions{}.max_iterations, held_out = 3, scale_seeds = 0;
  int threads = tbb::info::default_concurrency();
  std::uint64_t seed = 1;
  bool free_friction = false, free_bond_range = false, json = false;
};

/// A start value of a law's own parameter: the flag that sets it, the law-table key,
/// the material member it goes to and the value a law without the key requires.
struct LawStartFlag {
  const char* flag;
  const char* key;
  const char* meaning;
  double* value;
  double models::DemMaterial::*member;
  double neutral;
};

std::array<LawStartFlag, 3> law_start_flags(CalibrateFlags& f) {
  return {{{"bond-friction", "bond_friction_coefficient", "start tan φ_b", &f.bond_friction,
            &models::DemMaterial::bond_friction_coefficient, 0.0},
           {"bond-radius-factor", "bond_radius_factor", "start λ (bond radius λ·r_min)", &f.bond_radius_factor,
            &models::DemMaterial::bond_radius_factor, 1.0},
           {"bond-moment-factor", "bond_moment_factor", "start β (share of the bond moments in its strength)",
            &f.bond_moment_factor, &models::DemMaterial::bond_moment_factor, 1.0}}};
}

/// The help of a law start flag, from the registry: which laws take it, in what range,
/// and which fit it.
std::string law_start_help(const LawStartFlag& start) {
  std::string taken, fitted;
  for (const auto* law : dem::contact_laws()) {
    const dem::LawParameterSpec* row = law->parameter(start.key);
    if (!row || !row->calibration) continue;
    taken += (taken.empty() ? "" : ", ") + law->name + " in [" + format_number(row->calibration->lower) + ", " +
             format_number(row->calibration->upper) + "]";
    if (row->calibration->fitted) fitted += (fitted.empty() ? "" : ", ") + law->name;
  }
  return std::string(start.meaning) + " (" + taken + (fitted.empty() ? "" : "; fitted for " + fitted) + ")";
}

nlohmann::ordered_json properties_json(const std::array<double, kPropertyCount>& v) {
  nlohmann::ordered_json j;
  for (int i = 0; i < kPropertyCount; ++i) j[property_keys()[i]] = v[i];
  return j;
}
nlohmann::ordered_json properties_json(const dem::LabProperties& p) { return properties_json(in_key_units(p)); }

std::string toml_array(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + format_number(v[i]);
  return s + "]";
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::ostringstream s;
  s << std::put_time(&tm, "%Y-%m-%dT%H:%M:%SZ");
  return s.str();
}

std::string quoted(const std::string& s) { return nlohmann::json(s).dump(); }  // a TOML basic string

bool meets_table1(const CalibrationTargets& targets, const HeldOutStatistics& h) {
  for (int i = 0; i < kPropertyCount; ++i) {
    const bool nu = Property(i) == Property::PoissonRatio;
    const double error = nu ? std::abs(h.mean[i] - targets.target.poisson_ratio) : std::abs(h.relative_error[i]);
    if (!(error <= (nu ? kTable1PoissonTolerance : kTable1RelativeTolerance))) return false;
  }
  return true;
}

/// What the fit starts from: the rock (its properties are the targets), the start
/// material as the fit takes it and the unknowns it frees.
struct CalibrationInputs {
  const dem::CuttingPreset* preset = nullptr;
  std::filesystem::path rock_file, start_file;
  models::Rock rock;
  CalibrationTargets targets;
  std::vector<UnknownSpec> unknowns;
  models::DemMaterial base;
};

po::options_description calibrate_options(CalibrateFlags& f) {
  po::options_description options(
      "tbm calibrate: fit a DEM material's micro-parameters (E_c, k_t/k_n, σ_b, τ_b/σ_b, and tan φ_b for the\n"
      "mohr-coulomb law) to a rock's UCS, BTS, E and ν with Ceres (Levenberg–Marquardt on relative residuals,\n"
      "log unknowns with bounds), measured by the virtual laboratory on one packing seed; then check the\n"
      "result on held-out seeds and write the material file with a [provenance] table.\n\noptions");
  // clang-format off
  options.add_options()
      ("rock", po::value(&f.rock)->default_value(f.rock), "rock file or preset name: the targets")
      ("preset", po::value(&f.preset)->default_value(f.preset), "resolution: coarse (4 mm spheres), paper (2.7 mm) or fine (2 mm)")
      ("law", po::value(&f.law)->default_value(f.law), ("bond law to calibrate: " + dem::joined_with_or(calibratable_laws())).c_str())
      ("start", po::value(&f.start)->default_value(f.start), "start material (file or preset name)")
      ("out", po::value(&f.out), "write the calibrated material file here (atomically)")
      ("name", po::value(&f.name), "material name (default <rock>-<preset>)")
      ("json", po::bool_switch(&f.json), "print one JSON object on stdout")
      ("threads", po::value(&f.threads)->default_value(f.threads), "TBB threads for all simulations")
      ("seed", po::value(&f.seed)->default_value(f.seed), "calibration packing seed (the same for every evaluation)")
      ("held-out-seeds", po::value(&f.held_out)->default_value(f.held_out),
       "check on this many other seeds (after the scale seeds)")
      ("scale-seeds", po::value(&f.scale_seeds)->default_value(f.scale_seeds),
       "correct E_c and σ_b with the mean over the calibration seed and this many more (seed+1, ...)")
      ("particles-across", po::value(&f.particles_across)->default_value(f.particles_across),
       "specimen diameter in mean particle diameters")
      ("strain-rate", po::value(&f.strain_rate)->default_value(f.strain_rate), "platen strain rate, 1/s")
      ("bond-range", po::value(&f.bond_range)->default_value(f.bond_range),
       "bond range (multiple of r_i + r_j); 0: the start material's")
      ("shear-to-tensile", po::value(&f.shear_to_tensile)->default_value(f.shear_to_tensile),
       "start τ_b/σ_b; 0: the start material's");
  for (const auto& start : law_start_flags(f))  // the laws' own parameters, from the registry
    options.add_options()(start.flag, po::value(start.value)->default_value(*start.value), law_start_help(start).c_str());
  options.add_options()
      ("free-friction", po::bool_switch(&f.free_friction), "fit μ too (otherwise the rock's friction_coefficient)")
      ("free-bond-range", po::bool_switch(&f.free_bond_range), "fit the bond range too")
      ("fix", po::value(&f.fix), "comma-separated unknowns held at their start values (e.g. shear_to_tensile_ratio)")
      ("weight-ucs", po::value(&f.weight_ucs)->default_value(f.weight_ucs), "weight of the UCS residual")
      ("weight-bts", po::value(&f.weight_bts)->default_value(f.weight_bts), "weight of the BTS residual")
      ("weight-E", po::value(&f.weight_e)->default_value(f.weight_e), "weight of the E residual")
      ("weight-nu", po::value(&f.weight_nu)->default_value(f.weight_nu), "weight of the ν residual")
      ("tolerance", po::value(&f.tolerance)->default_value(f.tolerance),
       "stop once UCS, BTS and E are within this relative error ...")
      ("tolerance-nu", po::value(&f.tolerance_nu)->default_value(f.tolerance_nu), "... and ν within this (absolute)")
      ("max-iterations", po::value(&f.max_iterations)->default_value(f.max_iterations), "Ceres iterations")
      ("difference-step", number_flag(&f.difference_step),
       "finite-difference step in ln(unknown)")
      ("jacobian", po::value(&f.jacobian)->default_value(f.jacobian),
       "E_c and σ_b columns: dimensional (from E ∝ E_c, strengths ∝ σ_b) or differences")
      ("help,h", "show this help");
  // clang-format on
  return options;
}

void check_run_flags(const CalibrateFlags& f) {
  require_in_range("--threads", f.threads, 1, 256);
  require_in_range("--held-out-seeds", f.held_out, 0, 64);
  require_in_range("--scale-seeds", f.scale_seeds, 0, 64);
  if (f.jacobian != "dimensional" && f.jacobian != "differences")
    throw InputError("--jacobian '" + f.jacobian + "' is not allowed: it must be dimensional or differences.");
}

/// The rock's properties, with the weights and tolerances of the flags.
CalibrationTargets calibration_targets(const CalibrateFlags& f, const models::Rock& rock) {
  CalibrationTargets targets = targets_from_rock(rock);
  targets.weights = {f.weight_ucs, f.weight_bts, f.weight_e, f.weight_nu};
  targets.relative_tolerance = f.tolerance;
  targets.poisson_tolerance = f.tolerance_nu;
  targets.validate();
  return targets;
}

/// The law's unknowns less those --fix holds at their start values.
std::vector<UnknownSpec> free_unknowns(const CalibrateFlags& f) {
  auto unknowns = default_unknowns(f.law, f.free_friction, f.free_bond_range);
  if (f.fix.empty()) return unknowns;
  std::istringstream list(f.fix);
  for (std::string key; std::getline(list, key, ',');) {
    const auto it = std::find_if(unknowns.begin(), unknowns.end(),
                                 [&](const UnknownSpec& u) { return unknown_key(u.unknown) == key; });
    if (it == unknowns.end()) {
      std::string known;
      for (const auto& u : unknowns) known += (known.empty() ? "" : ", ") + unknown_key(u.unknown);
      throw InputError("--fix '" + key + "' is not allowed: it must name free unknowns of law " + f.law + " (" + known +
                       ").");
    }
    unknowns.erase(it);
  }
  if (unknowns.empty()) throw InputError("--fix '" + f.fix + "' is not allowed: it leaves nothing to fit.");
  return unknowns;
}

/// The start material as the fit takes it: the rock's μ and density, the preset's
/// calibration radius, the start flags. `f` is only read (the start flags' table points into it).
models::DemMaterial start_material(CalibrateFlags& f, const CalibrationInputs& in) {
  const models::Rock& rock = in.rock;
  const dem::CuttingPreset& preset = *in.preset;
  models::DemMaterial base = models::load_dem_material(in.start_file);
  try {  // the start's own law must be one (--law says which is fitted)
    dem::contact_law(base.law);
  } catch (const InputError& e) {
    models::rethrow_with_context("--start " + in.start_file.string(), e);
  }
  base.name = f.name.empty() ? rock.name + "-" + preset.name : f.name;
  base.law = f.law;
  base.provenance.clear();
  base.friction = rock.friction_coefficient;  // μ from the rock unless freed
  base.density = rock.density;
  base.radius_mean = dem::preset_calibration_radius(preset);  // `paper`: 2.7 mm whatever the start's radius
  if (f.bond_range != 0.0) base.bond_range = f.bond_range;
  if (f.shear_to_tensile != 0.0) {
    require_in_range("--shear-to-tensile", f.shear_to_tensile, 0.25, 20.0);
    base.bond_shear_strength = f.shear_to_tensile * base.bond_tensile_strength;
  }
  // The law's own start values, in its table's calibration range; a law without the
  // parameter gets the neutral value (which it requires).
  const dem::LawDescriptor& law = dem::contact_law(f.law);
  for (const auto& start : law_start_flags(f)) {
    const dem::LawParameterSpec* row = law.parameter(start.key);
    base.*start.member = start.neutral;
    if (!row || !row->calibration) continue;
    require_in_range(std::string("--") + start.flag, *start.value, row->calibration->lower, row->calibration->upper);
    base.*start.member = *start.value;
  }
  base.source = "tbm calibrate --rock " + in.rock_file.filename().string() + " --preset " + preset.name + " --law " +
                f.law + " (Ceres, virtual laboratory); provenance below";
  (void)dem::make_lab_material(base);  // validates the start material under its law
  return base;
}

/// Reads and checks the rock, the targets, the unknowns and the start material, in that order.
CalibrationInputs load_calibration_inputs(CalibrateFlags& f) {
  CalibrationInputs in;
  in.preset = &dem::cutting_preset(f.preset);
  in.rock_file = models::resolve_preset_file(f.rock, models::PresetKind::Rock);
  in.rock = models::load_rock(in.rock_file);
  in.targets = calibration_targets(f, in.rock);
  in.unknowns = free_unknowns(f);
  in.start_file = models::resolve_preset_file(f.start, models::PresetKind::Material);
  in.base = start_material(f, in);
  return in;
}

CalibrationOptions calibration_options(const CalibrateFlags& f) {
  CalibrationOptions o;
  o.lab.particles_across = f.particles_across;
  o.lab.strain_rate = f.strain_rate;
  o.lab.seed = f.seed;
  o.max_iterations = f.max_iterations;
  o.difference_step = f.difference_step;
  o.scale_jacobian = f.jacobian == "dimensional" ? ScaleJacobian::Dimensional : ScaleJacobian::Differences;
  for (int k = 1; k <= f.scale_seeds; ++k) o.scale_seeds.push_back(f.seed + std::uint64_t(k));
  o.validate();
  return o;
}

/// The seeds of the held-out check: after the calibration seed and the scale seeds.
std::vector<std::uint64_t> held_out_seed_list(const CalibrateFlags& f) {
  std::vector<std::uint64_t> seeds;
  for (int k = 1; k <= f.held_out; ++k) seeds.push_back(f.seed + std::uint64_t(f.scale_seeds + k));
  return seeds;
}

void require_out_folder(const CalibrateFlags& f) {
  if (f.out.empty()) return;
  const auto dir = std::filesystem::absolute(f.out).parent_path();
  if (!std::filesystem::is_directory(dir))
    throw InputError("--out '" + f.out + "' is not allowed: its folder " + dir.string() + " does not exist.");
  try {
    refuse_unless_writable(f.out);  // before the calibration, not after it
  } catch (const InputError& e) {
    throw InputError("--out '" + f.out + "' is not allowed: " + e.what());
  }
}

/// The fit, a line on stderr per iteration.
CalibrationResult fit(const CalibrateFlags& f, const CalibrationInputs& in, const MicroParameters& parameters,
                      const CalibrationOptions& o, tbb::task_arena& arena) {
  std::cerr << "tbm calibrate: " << in.rock.name << " -> law " << f.law << ", preset " << in.preset->name << " ("
            << in.base.radius_mean * 1e3 << " mm spheres), " << f.particles_across << " across, seed " << f.seed << ", "
            << f.threads << " thread(s), " << in.unknowns.size() << " unknowns\n";
  const auto progress = [&](const CalibrationProgress& p) {
    const auto v = in_key_units(p.best);
    std::cerr << "  iteration " << p.iteration << ": cost " << std::setprecision(4) << p.cost << ", UCS " << v[0]
              << " MPa (" << std::showpos << 100 * p.relative_errors[0] << " %), BTS " << std::noshowpos << v[1]
              << " MPa (" << std::showpos << 100 * p.relative_errors[1] << " %), E " << std::noshowpos << v[2]
              << " GPa (" << std::showpos << 100 * p.relative_errors[2] << " %), nu " << std::noshowpos << v[3] << " ("
              << std::showpos << 100 * p.relative_errors[3] << std::noshowpos << " %), " << p.simulations
              << " simulations" << std::endl;
  };
  return calibrate(parameters, in.targets, o, arena, progress, &job_ranks());
}

std::string material_header(const CalibrationInputs& in) {
  return "DEM micro-parameters of " + in.rock.name + " (" + in.rock_file.filename().string() + ") at the " +
         in.preset->name +
         " resolution, calibrated by `tbm calibrate`.\nTargets, achieved values per seed and how it was done: "
         "[provenance] below.";
}

/// The held-out check (into r.held_out), on the material read back from its file's text.
void check_held_out(CalibrationResult& r, const std::string& header, const CalibrationInputs& in,
                    const CalibrationOptions& o, const std::vector<std::uint64_t>& seeds, tbb::task_arena& arena) {
  const models::DemMaterial written =
      models::parse_dem_material(format_material_file(r.material, header, ""), "calibrated material");
  const auto t1 = std::chrono::steady_clock::now();
  if (!seeds.empty()) {
    std::cerr << "  held-out check on " << seeds.size() << " seed(s)" << std::endl;
    r.held_out = held_out_statistics(in.targets, seeds, measure_on_seeds(written, o.lab, seeds, arena, &job_ranks()));
  }
  r.held_out_wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
}

/// The provenance's `method`: how the fit went.
std::string method_text(const CalibrateFlags& f, const CalibrationOptions& o, const CalibrationResult& r) {
  const std::string solve =
      r.iterations > 0 || f.max_iterations > 0
          ? "Ceres Levenberg-Marquardt (" + std::to_string(r.iterations) +
                " iterations) on relative residuals w_i(a_i/t_i - 1) of UCS, BTS, E, nu over ln(unknown/start); " +
                f.jacobian + " Jacobian for E_c and sigma_b, forward differences (step " +
                format_number(f.difference_step) + " in ln) for the others"
          : "no Ceres iterations (--max-iterations 0): the dimensional-analysis solve alone";
  return "start material measured once on the calibration seed, E_c and sigma_b rescaled by E ~ E_c, "
         "strengths ~ sigma_b (weighted compromise of UCS and BTS); then " +
         solve +
         (o.scale_seeds.empty() ? std::string()
                                : "; then E_c and sigma_b rescaled to the mean over the calibration seed and "
                                  "the scale seeds");
}

/// The material file's [provenance] table (TOML): the inputs, the targets, the achieved
/// values per seed and the held-out statistics. A flat list of keys.
std::string provenance_text(const CalibrateFlags& f, const CalibrationInputs& in, const CalibrationOptions& o,
                            const CalibrationResult& r, bool table1) {
  std::ostringstream p;
  const auto tv = in_key_units(in.targets.target);
  p << "method = " << quoted(method_text(f, o, r)) << "\n";
  p << "start = " << quoted(models::data_relative_name(in.start_file)) << "\n";
  p << "rock = " << quoted(models::data_relative_name(in.rock_file)) << "\n";
  p << "law = " << quoted(f.law) << "\n";
  p << "preset = " << quoted(in.preset->name) << "\n";
  p << "radius_mm = " << format_number(in.base.radius_mean * 1e3) << "\n";
  p << "particles_across = " << format_number(f.particles_across) << "\n";
  p << "strain_rate_per_s = " << format_number(f.strain_rate) << "\n";
  p << "packing = "
    << quoted("random sphere packing, porosity target " + format_number(in.base.porosity) + ", radii spread " +
              format_number(in.base.radius_spread) + ", bond range " + format_number(r.material.bond_range))
    << "\n";
  p << "calibration_seed = " << f.seed << "\n";
  std::string free_list;
  for (const auto& u : in.unknowns) free_list += (free_list.empty() ? "" : ", ") + quoted(unknown_key(u.unknown));
  p << "unknowns = [" << free_list << "]\n";
  for (int i = 0; i < kPropertyCount; ++i)
    p << "target_" << property_keys()[i] << " = " << format_number(tv[i]) << "\n";
  p << "weights = " << toml_array({in.targets.weights.begin(), in.targets.weights.end()}) << "\n";
  std::vector<double> seeds{double(f.seed)};
  std::vector<dem::LabProperties> all{r.achieved};
  for (std::size_t k = 0; k < r.held_out.seeds.size(); ++k) {
    seeds.push_back(double(r.held_out.seeds[k]));
    all.push_back(r.held_out.per_seed[k]);
  }
  if (!r.scale_correction.seeds.empty()) {
    p << "scale_seeds = " << toml_array({r.scale_correction.seeds.begin(), r.scale_correction.seeds.end()})
      << "  # E_c and sigma_b corrected with the mean over the calibration seed and these\n";
    for (int i = 0; i < kPropertyCount; ++i)
      p << "scale_seeds_mean_before_" << property_keys()[i] << " = "
        << format_number(in_key_unit(r.scale_correction.mean_before, Property(i))) << "\n";
    p << "scale_factor_bond_youngs_modulus = " << format_number(r.scale_correction.bond_modulus_factor) << "\n";
    p << "scale_factor_bond_strengths = " << format_number(r.scale_correction.tensile_strength_factor) << "\n";
  }
  p << "seeds = " << toml_array(seeds)
    << "  # first: the calibration seed (before any scale correction); then the held-out seeds\n";
  for (int i = 0; i < kPropertyCount; ++i) {
    std::vector<double> v;
    for (const auto& a : all) v.push_back(in_key_unit(a, Property(i)));
    p << "achieved_" << property_keys()[i] << " = " << toml_array(v) << "\n";
  }
  for (int i = 0; i < kPropertyCount; ++i)
    p << "held_out_mean_" << property_keys()[i] << " = " << format_number(r.held_out.mean[i]) << "\n";
  for (int i = 0; i < kPropertyCount; ++i)
    p << "held_out_spread_" << property_keys()[i] << " = " << format_number(r.held_out.spread[i])
      << "  # sample standard deviation\n";
  p << "held_out_meets_table1 = " << (table1 ? "true" : "false")
    << "  # means within 5 % (UCS, BTS, E) and 0.02 (nu)\n";
  p << "iterations = " << r.iterations << "\n";
  p << "simulations = " << r.simulations << "\n";
  p << "threads = " << f.threads << "\n";
  p << "wall_seconds = " << format_number(std::round(r.wall_seconds * 10) / 10) << "\n";
  p << "held_out_wall_seconds = " << format_number(std::round(r.held_out_wall_seconds * 10) / 10) << "\n";
  p << "termination = " << quoted(r.termination) << "\n";
  p << "date = " << quoted(utc_now()) << "\n";
  return p.str();
}

nlohmann::ordered_json micro_parameters_json(const models::DemMaterial& m) {
  nlohmann::ordered_json micro;
  micro["bond_youngs_modulus_GPa"] = m.bond_youngs_modulus / 1e9;
  micro["stiffness_ratio"] = m.stiffness_ratio;
  micro["bond_tensile_strength_MPa"] = m.bond_tensile_strength / 1e6;
  micro["bond_shear_strength_MPa"] = m.bond_shear_strength / 1e6;
  micro["bond_friction_coefficient"] = m.bond_friction_coefficient;
  micro["friction"] = m.friction;
  micro["bond_range"] = m.bond_range;
  micro["bond_radius_factor"] = m.bond_radius_factor;
  micro["bond_moment_factor"] = m.bond_moment_factor;
  return micro;
}

nlohmann::ordered_json held_out_json(const HeldOutStatistics& held_out, bool table1, double wall_seconds) {
  nlohmann::ordered_json h;
  h["seeds"] = held_out.seeds;
  h["per_seed"] = nlohmann::ordered_json::array();
  for (const auto& a : held_out.per_seed) h["per_seed"].push_back(properties_json(a));
  h["mean"] = properties_json(held_out.mean);
  h["spread"] = properties_json(held_out.spread);
  h["min"] = properties_json(held_out.min);
  h["max"] = properties_json(held_out.max);
  h["relative_error"] = properties_json(held_out.relative_error);
  h["ucs_to_bts"] = held_out.mean[1] > 0 ? held_out.mean[0] / held_out.mean[1] : 0.0;
  h["meets_table1"] = table1;
  h["wall_seconds"] = wall_seconds;
  return h;
}

nlohmann::ordered_json calibration_json(const CalibrateFlags& f, const CalibrationInputs& in,
                                        const CalibrationResult& r, bool table1, const std::string& text) {
  nlohmann::ordered_json j;
  j["rock"] = models::data_relative_name(in.rock_file);
  j["law"] = f.law;
  j["preset"] = in.preset->name;
  j["radius_mm"] = in.base.radius_mean * 1e3;
  j["particles_across"] = f.particles_across;
  j["seed"] = f.seed;
  j["threads"] = f.threads;
  j["target"] = properties_json(in.targets.target);
  j["start"] = properties_json(r.start);
  j["achieved"] = properties_json(r.achieved);
  j["relative_error"] = properties_json(r.relative_error);
  j["ucs_to_bts"] = r.achieved.ucs / r.achieved.bts;
  j["within_tolerance"] = r.within_tolerance;
  nlohmann::ordered_json sc;
  sc["seeds"] = r.scale_correction.seeds;
  sc["mean_before"] = properties_json(r.scale_correction.mean_before);
  sc["bond_modulus_factor"] = r.scale_correction.bond_modulus_factor;
  sc["bond_strength_factor"] = r.scale_correction.tensile_strength_factor;
  j["scale_correction"] = sc;
  j["micro_parameters"] = micro_parameters_json(r.material);
  j["held_out"] = held_out_json(r.held_out, table1, r.held_out_wall_seconds);
  j["iterations"] = r.iterations;
  j["evaluations"] = r.simulations;
  j["cache_hits"] = r.cache_hits;
  j["wall_seconds"] = r.wall_seconds;
  j["termination"] = r.termination;
  j["ceres_brief_report"] = r.ceres_brief_report;
  j["ceres_full_report"] = r.ceres_full_report;
  if (!f.out.empty()) j["out"] = f.out;
  j["material_toml"] = text;
  return j;
}

void print_calibration(const CalibrateFlags& f, const CalibrationInputs& in, const CalibrationResult& r, bool table1) {
  std::cout << "tbm calibrate: " << in.rock.name << ", law " << f.law << ", preset " << in.preset->name << "\n";
  std::cout << "  " << pad("property", 22) << pad("target", 12, true) << pad("achieved", 12, true)
            << pad("error", 10, true) << pad("held-out mean", 16, true) << pad("spread", 10, true) << "\n";
  const auto tv = in_key_units(in.targets.target);
  const auto av = in_key_units(r.achieved);
  for (int i = 0; i < kPropertyCount; ++i)
    std::cout << "  " << pad(property_keys()[i], 22) << pad(table_number(tv[i]), 12, true)
              << pad(table_number(av[i]), 12, true) << pad(table_number(100 * r.relative_error[i], 3) + " %", 10, true)
              << pad(table_number(r.held_out.mean[i]), 16, true) << pad(table_number(r.held_out.spread[i], 2), 10, true)
              << "\n";
  print_row(std::cout, "UCS/BTS reached", table_number(r.achieved.ucs / r.achieved.bts, 3));
  print_row(std::cout, "held-out meets Table 1", table1 ? "yes" : "no", "(5 %, ν 0.02)");
  print_row(std::cout, "iterations", std::to_string(r.iterations));
  print_row(std::cout, "evaluations", std::to_string(r.simulations), "(UCS + Brazilian each)");
  print_row(std::cout, "wall time", table_number(r.wall_seconds, 3), "s (fit)");
  print_row(std::cout, "termination", r.termination);
  if (!f.out.empty()) print_row(std::cout, "written", f.out);
  std::cout << "\n" << r.ceres_brief_report << "\n";
}

int run_calibrate(const std::vector<std::string>& args) {
  CalibrateFlags f;
  const po::options_description options = calibrate_options(f);
  po::variables_map vm;
  if (!parse_flags(args, options, vm)) return kExitOk;

  // Everything is checked before the first simulation.
  check_run_flags(f);
  const CalibrationInputs in = load_calibration_inputs(f);
  const MicroParameters parameters(in.base, in.unknowns);
  const CalibrationOptions o = calibration_options(f);
  const std::vector<std::uint64_t> held_out_seeds = held_out_seed_list(f);
  require_out_folder(f);

  // Under mpirun each rank simulates its share of every batch with its share of the threads.
  tbb::task_arena arena(threads_per_rank(f.threads));
  CalibrationResult r = fit(f, in, parameters, o, arena);
  // The file's text is the material; the held-out check runs on the material read back from it.
  const std::string header = material_header(in);
  check_held_out(r, header, in, o, held_out_seeds, arena);
  const bool table1 = !held_out_seeds.empty() && meets_table1(in.targets, r.held_out);
  const std::string text = format_material_file(r.material, header, provenance_text(f, in, o, r, table1));
  (void)models::parse_dem_material(text, "calibrated material");                    // the file must load
  if (!f.out.empty() && job_ranks().is_root()) write_file_atomically(f.out, text);  // rank 0 writes

  const nlohmann::ordered_json j = calibration_json(f, in, r, table1, text);
  if (f.json) {
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  print_calibration(f, in, r, table1);
  return kExitOk;
}

}  // namespace

const CommandRegistration kCalibrateCommand(
    "calibrate", "fit a DEM material's micro-parameters to a rock's UCS, BTS, E and ν (Ceres)", run_calibrate, 110);

}  // namespace tbmdem::app
