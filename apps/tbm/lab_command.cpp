// tbm lab: the virtual rock laboratory — UCS, Brazilian and triaxial tests on bonded
// DEM specimens of a material file. `tbm lab all` runs the UCS and Brazilian tests.

#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <boost/program_options.hpp>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "command.hpp"
#include "command_line.hpp"
#include "model_inputs.hpp"
#include "tbmdem/models/atomic_write.hpp"
#include "tbmdem/models/data_files.hpp"
#include "tbmdem/models/preset_files.hpp"
#include "tbmdem/scenes/brazilian_disc.hpp"
#include "tbmdem/scenes/material.hpp"
#include "tbmdem/scenes/triaxial_compression.hpp"
#include "tbmdem/scenes/uniaxial_compression.hpp"

namespace tbmdem::app {

namespace po = boost::program_options;
using namespace tbmdem::dem;

namespace {

struct LabFlags {
  std::string material = kDefaultDemMaterial;
  double particles_across = 10.0;
  std::uint64_t seed = 1;
  double strain_rate = PlatenLoadingOptions{}.strain_rate;
  double confining_mpa = TriaxialTestOptions{}.confining_stress / 1e6;
  int threads = tbb::info::default_concurrency();
  std::string curve_file, cracks_file;
  bool json = false;
};

nlohmann::ordered_json crack_list(const std::vector<BrokenBond>& bonds) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& b : bonds)
    list.push_back(
        {b.position.x(), b.position.y(), b.position.z(), b.mode == BreakMode::Tension ? "tension" : "shear", b.step});
  return list;
}

std::string cracks_csv(const std::vector<BrokenBond>& bonds) {
  std::ostringstream out;
  out << std::setprecision(9) << "x_m,y_m,z_m,mode,step,time_s,sphere_a,sphere_b\n";
  for (const auto& b : bonds)
    out << b.position.x() << ',' << b.position.y() << ',' << b.position.z() << ','
        << (b.mode == BreakMode::Tension ? "tension" : "shear") << ',' << b.step << ',' << b.time << ',' << b.sphere_a
        << ',' << b.sphere_b << '\n';
  return out.str();
}

/// "out.csv" for one test, "out-ucs.csv" / "out-brazilian.csv" when both run.
std::string file_for(const std::string& file, const std::string& test, bool both) {
  if (file.empty() || !both) return file;
  const std::filesystem::path p(file);
  return (p.parent_path() / (p.stem().string() + "-" + test + p.extension().string())).string();
}

/// A law's own damage counts, at the peak and at the end ({} for laws without them).
void add_damage(nlohmann::ordered_json& j, const std::vector<DamageCount>& at_peak,
                const std::vector<DamageCount>& at_end) {
  if (at_end.empty()) return;
  nlohmann::ordered_json peak = nlohmann::ordered_json::object(), end = nlohmann::ordered_json::object();
  for (const auto& c : at_peak) peak[c.name] = c.count;
  for (const auto& c : at_end) end[c.name] = c.count;
  j["damage_at_peak"] = peak;
  j["damage_at_end"] = end;
}

nlohmann::ordered_json run_ucs(const LabMaterial& material, const LabFlags& f, tbb::task_arena& arena, bool both) {
  UniaxialTestOptions o;
  o.shape.particles_across = f.particles_across;
  o.seed = f.seed;
  o.loading.strain_rate = f.strain_rate;
  const UniaxialTestResult r = run_uniaxial_compression_test(material, o, &arena);
  nlohmann::ordered_json j;
  j["test"] = "ucs";
  j["ucs_MPa"] = r.ucs / 1e6;
  j["youngs_modulus_GPa"] = r.youngs_modulus / 1e9;
  j["poisson_ratio"] = r.poisson_ratio;
  j["peak_axial_strain"] = r.peak_strain;
  j["broken_bonds_tension"] = r.broken_tension;
  j["broken_bonds_shear"] = r.broken_shear;
  add_damage(j, r.damage_at_peak, r.damage_at_end);
  j["particles"] = r.particles;
  j["bonds"] = r.bonds;
  j["porosity"] = r.porosity;
  j["diameter_mm"] = r.diameter * 1e3;
  j["height_mm"] = r.height * 1e3;
  j["strain_rate_per_s"] = f.strain_rate;
  j["steps"] = r.steps;
  j["time_step_s"] = r.time_step;
  j["wall_seconds"] = r.wall_seconds;
  if (const std::string file = file_for(f.curve_file, "ucs", both); !file.empty()) {
    std::ostringstream csv;
    csv << std::setprecision(9)
        << "axial_strain,lateral_strain,axial_stress_MPa,platen_strain,broken_bonds_tension,broken_bonds_shear\n";
    for (const auto& p : r.curve)
      csv << p.axial_strain << ',' << p.lateral_strain << ',' << p.axial_stress / 1e6 << ',' << p.platen_strain << ','
          << p.broken_tension << ',' << p.broken_shear << '\n';
    write_file_atomically(file, csv.str());
    j["curve_file"] = file;
  }
  if (const std::string file = file_for(f.cracks_file, "ucs", both); !file.empty()) {
    write_file_atomically(file, cracks_csv(r.broken_bonds));
    j["cracks_file"] = file;
  }
  return j;
}

nlohmann::ordered_json run_brazilian(const LabMaterial& material, const LabFlags& f, tbb::task_arena& arena,
                                     bool both) {
  BrazilianTestOptions o;
  o.shape.particles_across = f.particles_across;
  o.seed = f.seed;
  o.loading.strain_rate = f.strain_rate;
  const BrazilianTestResult r = run_brazilian_test(material, o, &arena);
  nlohmann::ordered_json j;
  j["test"] = "brazilian";
  j["bts_MPa"] = r.bts / 1e6;
  j["peak_load_kN"] = r.peak_load / 1e3;
  j["first_crack_offset"] = r.first_crack_offset;
  j["crack_starts_in_centre"] = r.crack_starts_in_centre;
  j["jaw_breaks_before_centre"] = r.jaw_breaks_before_centre;
  j["centre_crack_load_fraction"] = r.centre_crack_load_fraction;
  j["splits_from_centre"] = r.splits_from_centre;
  j["first_cracks"] = crack_list(std::vector<BrokenBond>(
      r.broken_bonds.begin(), r.broken_bonds.begin() + std::min<std::size_t>(o.first_cracks, r.broken_bonds.size())));
  j["broken_bonds_tension"] = r.broken_tension;
  j["broken_bonds_shear"] = r.broken_shear;
  add_damage(j, r.damage_at_peak, r.damage_at_end);
  j["particles"] = r.particles;
  j["bonds"] = r.bonds;
  j["porosity"] = r.porosity;
  j["diameter_mm"] = r.diameter * 1e3;
  j["thickness_mm"] = r.thickness * 1e3;
  j["strain_rate_per_s"] = f.strain_rate;
  j["steps"] = r.steps;
  j["time_step_s"] = r.time_step;
  j["wall_seconds"] = r.wall_seconds;
  if (const std::string file = file_for(f.curve_file, "brazilian", both); !file.empty()) {
    std::ostringstream csv;
    csv << std::setprecision(9) << "platen_strain,load_kN,broken_bonds_tension,broken_bonds_shear\n";
    for (const auto& p : r.curve)
      csv << p.strain << ',' << p.load / 1e3 << ',' << p.broken_tension << ',' << p.broken_shear << '\n';
    write_file_atomically(file, csv.str());
    j["curve_file"] = file;
  }
  if (const std::string file = file_for(f.cracks_file, "brazilian", both); !file.empty()) {
    write_file_atomically(file, cracks_csv(r.broken_bonds));
    j["cracks_file"] = file;
  }
  return j;
}

/// The triaxial check: an unconfined and a confined prism of the same packing, and the
/// Mohr–Coulomb envelope through their peaks.
nlohmann::ordered_json run_triaxial(const LabMaterial& material, const LabFlags& f, tbb::task_arena& arena) {
  TriaxialTestOptions o;
  o.shape.particles_across = f.particles_across;
  o.seed = f.seed;
  o.strain_rate = f.strain_rate;
  o.confining_stress = f.confining_mpa * 1e6;
  require_in_range("--confining-mpa", f.confining_mpa, 0.1, 500.0);
  TriaxialTestOptions unconfined_options = o;
  unconfined_options.confining_stress = 0.0;
  const TriaxialTestResult unconfined = run_triaxial_test(material, unconfined_options, &arena);
  const TriaxialTestResult confined = run_triaxial_test(material, o, &arena);
  if (!f.curve_file.empty()) {
    for (const auto* test : {&unconfined, &confined}) {
      std::ostringstream csv;
      csv << std::setprecision(9)
          << "axial_strain,volumetric_strain,axial_stress_MPa,lateral_stress_MPa,broken_bonds_tension,"
             "broken_bonds_shear\n";
      for (const auto& p : test->curve)
        csv << p.axial_strain << ',' << p.volumetric_strain << ',' << p.axial_stress / 1e6 << ','
            << p.lateral_stress / 1e6 << ',' << p.broken_tension << ',' << p.broken_shear << '\n';
      write_file_atomically(file_for(f.curve_file, test == &confined ? "confined" : "unconfined", true), csv.str());
    }
  }
  const MohrCoulombEnvelope envelope =
      mohr_coulomb_through(unconfined.peak_axial_stress, confined.peak_axial_stress, confined.lateral_stress_at_peak);
  nlohmann::ordered_json j;
  j["test"] = "triaxial";
  j["confining_MPa"] = f.confining_mpa;
  j["unconfined_peak_MPa"] = unconfined.peak_axial_stress / 1e6;
  j["confined_peak_MPa"] = confined.peak_axial_stress / 1e6;
  j["lateral_stress_at_peak_MPa"] = confined.lateral_stress_at_peak / 1e6;
  j["friction_angle_deg"] = envelope.friction_angle * 180.0 / kPi;
  j["cohesion_MPa"] = envelope.cohesion / 1e6;
  j["passive_ratio"] = envelope.passive_ratio;
  j["unconfined_modulus_GPa"] = unconfined.deviatoric_modulus / 1e9;
  j["confined_modulus_GPa"] = confined.deviatoric_modulus / 1e9;
  j["unconfined_peak_strain"] = unconfined.peak_strain;
  j["confined_peak_strain"] = confined.peak_strain;
  j["broken_bonds_tension"] = unconfined.broken_tension + confined.broken_tension;
  j["broken_bonds_shear"] = unconfined.broken_shear + confined.broken_shear;
  j["particles"] = confined.particles;
  j["bonds"] = confined.bonds;
  j["porosity"] = confined.porosity;
  j["side_mm"] = confined.side * 1e3;
  j["height_mm"] = confined.height * 1e3;
  j["strain_rate_per_s"] = f.strain_rate;
  j["consolidation_steps"] = confined.consolidation_steps;
  j["steps"] = unconfined.steps + confined.steps;
  j["time_step_s"] = confined.time_step;
  j["wall_seconds"] = unconfined.wall_seconds + confined.wall_seconds;
  if (!f.curve_file.empty()) {
    j["unconfined_curve_file"] = file_for(f.curve_file, "unconfined", true);
    j["confined_curve_file"] = file_for(f.curve_file, "confined", true);
  }
  return j;
}

void print_table(const nlohmann::ordered_json& j) {
  auto row = [](const std::string& name, const nlohmann::ordered_json& v, const std::string& unit) {
    std::ostringstream value;
    if (v.is_number_float())
      value << std::setprecision(4) << v.get<double>();
    else
      value << v;
    std::cout << "  " << std::left << std::setw(26) << name << std::setw(14) << value.str() << unit << "\n";
  };
  if (j["test"] == "triaxial") {
    std::cout << "Triaxial check (square prisms, " << j["particles"] << " spheres, " << std::setprecision(3)
              << j["wall_seconds"].get<double>() << " s)\n";
    row("unconfined peak", j["unconfined_peak_MPa"], "MPa");
    row("confined peak", j["confined_peak_MPa"], "MPa");
    row("lateral stress at peak", j["lateral_stress_at_peak_MPa"], "MPa");
    row("friction angle", j["friction_angle_deg"], "deg (Mohr-Coulomb through both peaks)");
    row("cohesion", j["cohesion_MPa"], "MPa");
    row("deviatoric modulus", j["confined_modulus_GPa"], "GPa (confined)");
    row("broken bonds (tension)", j["broken_bonds_tension"], "");
    row("broken bonds (shear)", j["broken_bonds_shear"], "");
    return;
  }
  const bool both = j.contains("ucs");
  for (const auto* part : {"ucs", "brazilian"}) {
    if (both ? !j.contains(part) : j["test"] != part) continue;
    const auto& r = both ? j[part] : j;
    std::cout << (std::string(part) == "ucs" ? "UCS test" : "Brazilian test") << " (" << r["particles"] << " spheres, "
              << r["bonds"] << " bonds, " << std::setprecision(3) << r["wall_seconds"].get<double>() << " s)\n";
    if (r["test"] == "ucs") {
      row("UCS", r["ucs_MPa"], "MPa");
      row("Young's modulus (50 %)", r["youngs_modulus_GPa"], "GPa");
      row("Poisson's ratio (50 %)", r["poisson_ratio"], "");
      row("peak axial strain", r["peak_axial_strain"], "");
    } else {
      row("BTS", r["bts_MPa"], "MPa");
      row("peak load", r["peak_load_kN"], "kN");
      row("first cracks from centre", r["first_crack_offset"], "of the radius");
      row("crack starts in centre", r["crack_starts_in_centre"], "");
      row("jaw breaks before centre", r["jaw_breaks_before_centre"], "");
      row("first central break at", r["centre_crack_load_fraction"], "of the peak load");
      row("splits from the centre", r["splits_from_centre"], "(jaw crushing before it <= 1 % of bonds)");
    }
    row("broken bonds (tension)", r["broken_bonds_tension"], "");
    row("broken bonds (shear)", r["broken_bonds_shear"], "");
    if (r.contains("damage_at_peak"))
      for (const auto& [name, count] : r["damage_at_end"].items())
        row(name, count, "(" + std::to_string(r["damage_at_peak"].value(name, 0)) + " at the peak)");
  }
  if (j.contains("ucs_to_bts")) row("UCS/BTS", j["ucs_to_bts"], "");
}

po::options_description lab_options(LabFlags& f) {
  po::options_description options(
      "tbm lab ucs|brazilian|triaxial|all: virtual rock tests on bonded DEM specimens of a material.\n"
      "UCS: cylinder H/D = 2 between flat, frictionless platens; E and ν at 50 % of the peak (ISRM).\n"
      "Brazilian: disc t/D = 0.5 between ISRM curved jaws; BTS = 2F/(πDt); the first cracks must start near\n"
      "the centre. Triaxial: square prisms H/W = 2 in a cell of servo-controlled rigid walls, unconfined and\n"
      "at --confining-mpa; the Mohr-Coulomb friction angle and cohesion through both peaks. all: UCS and\n"
      "Brazilian. Specimen diameter (side) in mean particle diameters.\n\noptions");
  // clang-format off
  options.add_options()
      ("material", po::value(&f.material)->default_value(f.material), "material file or preset name (data/materials)")
      ("particles-across", po::value(&f.particles_across)->default_value(f.particles_across),
       "specimen diameter in mean particle diameters (at least 6)")
      ("seed", po::value(&f.seed)->default_value(f.seed), "packing seed")
      ("strain-rate", po::value(&f.strain_rate)->default_value(f.strain_rate), "platen strain rate, 1/s")
      ("confining-mpa", po::value(&f.confining_mpa)->default_value(f.confining_mpa),
       "triaxial: confining stress, MPa (0.1 to 500)")
      ("threads", po::value(&f.threads)->default_value(f.threads), "TBB threads")
      ("curve", po::value(&f.curve_file), "write the stress–strain (load–displacement) curve as CSV to FILE")
      ("cracks", po::value(&f.cracks_file), "write every broken bond (position, mode, step) as CSV to FILE")
      ("json", po::bool_switch(&f.json), "print one JSON object on stdout")
      ("help,h", "show this help");
  // clang-format on
  return options;
}

/// Runs `test` and adds its results to `j`: one test's keys at the top level; for
/// `all`, each test's object, and the four properties with the totals on top.
void run_tests(const std::string& test, const LabMaterial& material, const LabFlags& f, tbb::task_arena& arena,
               nlohmann::ordered_json& j) {
  if (test != "all") {
    const auto r = test == "ucs"        ? run_ucs(material, f, arena, false)
                   : test == "triaxial" ? run_triaxial(material, f, arena)
                                        : run_brazilian(material, f, arena, false);
    for (const auto& [key, value] : r.items()) j[key] = value;
    return;
  }
  j["test"] = "all";
  j["ucs"] = run_ucs(material, f, arena, true);
  j["brazilian"] = run_brazilian(material, f, arena, true);
  const auto u = j["ucs"];  // copies: adding keys to j may move its members
  const auto b = j["brazilian"];
  j["ucs_MPa"] = u["ucs_MPa"];
  j["bts_MPa"] = b["bts_MPa"];
  j["youngs_modulus_GPa"] = u["youngs_modulus_GPa"];
  j["poisson_ratio"] = u["poisson_ratio"];
  j["ucs_to_bts"] = u["ucs_MPa"].get<double>() / b["bts_MPa"].get<double>();
  for (const auto* key : {"broken_bonds_tension", "broken_bonds_shear", "particles"})
    j[key] = u[key].get<std::size_t>() + b[key].get<std::size_t>();
  j["wall_seconds"] = u["wall_seconds"].get<double>() + b["wall_seconds"].get<double>();
}

int run_lab(const std::vector<std::string>& args) {
  const std::string usage = "usage: tbm lab ucs|brazilian|triaxial|all --material F [options]";
  if (args.empty() || (args[0] != "ucs" && args[0] != "brazilian" && args[0] != "triaxial" && args[0] != "all" &&
                       args[0] != "--help" && args[0] != "-h"))
    throw InputError("tbm lab needs the test as its first word, '" + (args.empty() ? std::string() : args[0]) +
                     "' is not one: it must be ucs, brazilian, triaxial or all (" + usage + ").");
  LabFlags f;
  const po::options_description options = lab_options(f);
  po::variables_map vm;
  if (!parse_flags(std::vector<std::string>(args.begin() + 1, args.end()), options, vm) || args[0][0] == '-') {
    if (args[0][0] == '-') std::cout << options << "\n";
    return kExitOk;
  }
  require_in_range("--threads", f.threads, 1, 256);
  const std::string test = args[0];
  if (test != "triaxial" && !vm["confining-mpa"].defaulted())
    throw InputError("--confining-mpa is the triaxial test's confinement: it takes no part in tbm lab " + test + ".");
  const auto file = models::resolve_preset_file(f.material, models::PresetKind::Material);
  const models::DemMaterial dem = models::load_dem_material(file);
  const LabMaterial material = make_lab_material(dem);

  tbb::task_arena arena(f.threads);
  nlohmann::ordered_json j;
  j["material"] = dem.name;
  j["material_file"] = models::data_relative_name(file);
  j["particles_across"] = f.particles_across;
  j["seed"] = f.seed;
  j["threads"] = f.threads;
  run_tests(test, material, f, arena, j);
  if (f.json) {
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  std::cout << "tbm lab " << test << ": material " << dem.name << " (" << file.string() << "), " << f.particles_across
            << " particles across, seed " << f.seed << ", " << f.threads << " thread(s)\n";
  print_table(j);
  return kExitOk;
}

}  // namespace

const CommandRegistration kLabCommand("lab", "virtual rock laboratory: UCS and Brazilian tests of a DEM material",
                                      run_lab, 100);

}  // namespace tbmdem::app
