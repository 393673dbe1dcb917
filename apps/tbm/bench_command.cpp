// tbm bench: the engine's benchmark (DESIGN.md "What makes it fast here").

#include <sys/resource.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <boost/program_options.hpp>
#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "command.hpp"
#include "command_line.hpp"
#include "tbmdem/models/validation.hpp"
#include "tbmdem/scenes/benchmark_scene.hpp"

namespace tbmdem::app {

namespace po = boost::program_options;
using namespace tbmdem::dem;

namespace {

std::string hex(std::uint64_t v) {
  char buffer[19];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(v));
  return buffer;
}

double peak_rss_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) * 1024.0;
}

struct BenchFlags {
  std::size_t particles = 25000, steps = 2000, warmup = 200;
  int threads = tbb::info::default_concurrency();
  std::uint64_t seed = 1;
  double bond_range = kDefaultBondRange, platen_speed = 0.4, skin_radii = 0.1, safety = 0.5;
  std::string packing_file, write_packing_file;
  bool json = false;
};

po::options_description bench_options(BenchFlags& f) {
  po::options_description options(
      "tbm bench: builds the standard scene — a bonded random dense block of granite-like spheres\n"
      "(mean radius 2.7 mm ±10 %, the paper's 8:4:1 block proportions), bottom layer fixed, top layer\n"
      "pressed down — runs a warm-up, then times the measured steps.\n\noptions");
  // clang-format off
  options.add_options()
      ("help,h", "show this help")
      ("particles", po::value(&f.particles)->default_value(f.particles), "spheres in the generated block")
      ("steps", po::value(&f.steps)->default_value(f.steps), "measured steps")
      ("warmup", po::value(&f.warmup)->default_value(f.warmup), "steps before the measurement")
      ("threads", po::value(&f.threads)->default_value(f.threads), "TBB threads")
      ("seed", po::value(&f.seed)->default_value(f.seed), "packing seed")
      ("packing", po::value(&f.packing_file), "read spheres from FILE ('x y z r' per line, metres, # comments)")
      ("write-packing", po::value(&f.write_packing_file), "write the generated packing to FILE")
      ("bond-range", po::value(&f.bond_range)->default_value(f.bond_range), "bond every pair closer than F·(r_i + r_j)")
      ("platen-speed-m-s", number_flag(&f.platen_speed),
       "downward speed of the top layer, m/s")
      ("skin-radii", number_flag(&f.skin_radii), "Verlet skin in mean radii")
      ("safety", po::value(&f.safety)->default_value(f.safety), "time step as a fraction of the critical step")
      ("json", po::bool_switch(&f.json), "print one JSON object on stdout");
  // clang-format on
  return options;
}

BenchmarkSceneOptions bench_scene_options(const BenchFlags& f) {
  BenchmarkSceneOptions o;
  o.particles = f.particles;
  o.seed = f.seed;
  o.packing_file = f.packing_file;
  o.bond_range = f.bond_range;
  o.platen_speed = f.platen_speed;
  o.simulation.skin = f.skin_radii * o.radii.mean;
  o.simulation.safety_factor = f.safety;
  return o;
}

/// The measured steps: the engine's counters before and after them, and their wall time.
struct BenchMeasurement {
  RunStatistics before, after;
  std::size_t broken_before = 0;
  double setup_seconds = 0.0;  ///< building the scene and the warm-up, s
  double seconds = 0.0;        ///< the measured steps, s
  double pair_steps = 0.0, listed_steps = 0.0;
};

/// Builds the scene (timed with the warm-up), then times the measured steps.
BenchMeasurement run_benchmark(const BenchFlags& f, BenchmarkScene& scene, tbb::task_arena& arena) {
  BenchMeasurement m;
  const auto t0 = std::chrono::steady_clock::now();
  arena.execute([&] { scene = build_benchmark_scene(bench_scene_options(f)); });
  if (!f.write_packing_file.empty()) write_packing(scene.packing, f.write_packing_file);
  Simulation& sim = *scene.simulation;
  sim.run(f.warmup, arena);
  m.setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  m.before = sim.statistics();
  m.broken_before = sim.bond_counts().broken();

  const auto t1 = std::chrono::steady_clock::now();
  sim.run(f.steps, arena);
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  m.after = sim.statistics();
  m.pair_steps = m.after.interacting_pair_steps - m.before.interacting_pair_steps;
  m.listed_steps = m.after.listed_pair_steps - m.before.listed_pair_steps;
  return m;
}

nlohmann::ordered_json bench_json(const BenchFlags& f, const BenchmarkScene& scene, const BenchMeasurement& m) {
  const Simulation& sim = *scene.simulation;
  const double n = double(sim.size());
  const auto& sa = m.after.seconds;
  const auto& sb = m.before.seconds;
  const BondCounts bonds = sim.bond_counts();
  nlohmann::ordered_json j;
  j["particles"] = sim.size();
  j["pairs"] = m.pair_steps / double(f.steps);
  j["listed_pairs"] = m.listed_steps / double(f.steps);
  j["bonds"] = scene.bonds;
  j["broken_bonds"] = bonds.broken() - m.broken_before;
  j["broken_bonds_total"] = bonds.broken();
  j["broken_bonds_tension"] = bonds.broken_tension;
  j["broken_bonds_shear"] = bonds.broken_shear;
  j["steps"] = f.steps;
  j["warmup_steps"] = f.warmup;
  j["threads"] = f.threads;
  j["seconds"] = m.seconds;
  j["particle_steps_per_s"] = n * double(f.steps) / m.seconds;
  j["pair_steps_per_s"] = m.pair_steps / m.seconds;
  j["listed_pair_steps_per_s"] = m.listed_steps / m.seconds;
  j["ns_per_pair_step"] = 1e9 * m.seconds / m.pair_steps;
  j["state_hash"] = hex(sim.state_hash());
  j["stage_seconds"] = {{"neighbour", sa.neighbour - sb.neighbour},
                        {"pair_forces", sa.pair_forces - sb.pair_forces},
                        {"boundary_forces", sa.boundary_forces - sb.boundary_forces},
                        {"gather", sa.gather - sb.gather},
                        {"breakage", sa.breakage - sb.breakage},
                        {"integrate", sa.integrate - sb.integrate}};
  j["rebuilds"] = m.after.rebuilds - m.before.rebuilds;
  j["resorts"] = m.after.resorts - m.before.resorts;
  j["time_step_s"] = sim.time_step();
  j["critical_time_step_s"] = sim.critical_time_step();
  j["skin_m"] = sim.skin();
  j["slots_per_particle"] = sim.pairs().slots_per_particle;
  j["memory_bytes"] = sim.memory_bytes();
  j["bytes_per_particle"] = double(sim.memory_bytes()) / n;
  j["peak_rss_bytes"] = peak_rss_bytes();
  j["packing"] = {{"seconds", scene.packing.seconds},
                  {"porosity", scene.packing.porosity},
                  {"sweeps", scene.packing.sweeps},
                  {"coordination_number", scene.coordination},
                  {"block_m", {scene.block_size[0], scene.block_size[1], scene.block_size[2]}},
                  {"source", f.packing_file.empty() ? std::string("generated") : f.packing_file}};
  j["setup_seconds"] = m.setup_seconds;
  return j;
}

void print_bench(const BenchFlags& f, const BenchmarkScene& scene, const BenchMeasurement& m) {
  const Simulation& sim = *scene.simulation;
  const double n = double(sim.size());
  const auto& sa = m.after.seconds;
  const auto& sb = m.before.seconds;
  const BondCounts bonds = sim.bond_counts();
  std::cout << std::left;
  auto row = [](const std::string& name, const std::string& value, const std::string& unit = "") {
    std::cout << "  " << std::setw(26) << name << std::setw(18) << value << unit << "\n";
  };
  auto num = [](double v, int precision = 4) {
    std::ostringstream s;
    s << std::setprecision(precision) << v;
    return s.str();
  };
  std::cout << "tbm bench: bonded block, " << f.threads << " thread(s)\n";
  row("particles", std::to_string(sim.size()));
  row("bonds (coordination)", std::to_string(scene.bonds) + " (" + num(scene.coordination, 3) + ")");
  row("interacting pairs", num(m.pair_steps / double(f.steps), 6), "mean per step");
  row("listed pairs", num(m.listed_steps / double(f.steps), 6), "mean per step");
  row("steps", std::to_string(f.steps), "after " + std::to_string(f.warmup) + " warm-up");
  row("wall time", num(m.seconds), "s");
  row("particle-steps/s", num(n * double(f.steps) / m.seconds), "");
  row("pair-steps/s", num(m.pair_steps / m.seconds), "");
  row("time per pair-step", num(1e9 * m.seconds / m.pair_steps), "ns");
  row("broken bonds",
      std::to_string(bonds.broken() - m.broken_before) + " measured, " + std::to_string(bonds.broken()) + " total");
  row("time step", num(sim.time_step()), "s (critical " + num(sim.critical_time_step()) + " s)");
  row("neighbour rebuilds", std::to_string(m.after.rebuilds - m.before.rebuilds));
  row("memory", num(double(sim.memory_bytes()) / n), "bytes per particle");
  row("state hash", hex(sim.state_hash()));
  std::cout << "  stage seconds: neighbour " << num(sa.neighbour - sb.neighbour, 3) << ", pair forces "
            << num(sa.pair_forces - sb.pair_forces, 3) << ", boundaries "
            << num(sa.boundary_forces - sb.boundary_forces, 3) << ", gather " << num(sa.gather - sb.gather, 3)
            << ", breakage " << num(sa.breakage - sb.breakage, 3) << ", integrate "
            << num(sa.integrate - sb.integrate, 3) << "\n";
  std::cout << "  packing: " << num(scene.packing.seconds, 3) << " s, porosity " << num(scene.packing.porosity, 4)
            << ", " << scene.packing.sweeps << " sweeps\n";
}

int run_bench(const std::vector<std::string>& args) {
  BenchFlags f;
  const po::options_description options = bench_options(f);
  po::variables_map vm;
  if (!parse_flags(args, options, vm)) return kExitOk;
  require_in_range("--threads", f.threads, 1, 256);
  require_in_range("--steps", double(f.steps), 1, 1e9);
  require_in_range("--warmup", double(f.warmup), 0, 1e9);
  require_in_range("--skin-radii", f.skin_radii, 0.0, 2.0, false, true);

  tbb::task_arena arena(f.threads);
  BenchmarkScene scene;
  const BenchMeasurement m = run_benchmark(f, scene, arena);
  if (f.json) {
    std::cout << bench_json(f, scene, m).dump(2) << "\n";
    return kExitOk;
  }
  print_bench(f, scene, m);
  return kExitOk;
}

}  // namespace

const CommandRegistration kBenchCommand(
    "bench", "engine benchmark: a bonded block pressed by a platen; particle- and pair-steps per second", run_bench,
    900);

}  // namespace tbmdem::app
