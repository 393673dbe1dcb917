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

}  // namespace

namespace {
int run_bench(const std::vector<std::string>& args) {
  std::size_t particles = 25000, steps = 2000, warmup = 200;
  int threads = tbb::info::default_concurrency();
  std::uint64_t seed = 1;
  double bond_range = kDefaultBondRange, platen_speed = 0.4, skin_radii = 0.1, safety = 0.5;
  std::string packing_file, write_packing_file;
  bool json = false;

  po::options_description options(
      "tbm bench: builds the standard scene — a bonded random dense block of granite-like spheres\n"
      "(mean radius 2.7 mm ±10 %, the paper's 8:4:1 block proportions), bottom layer fixed, top layer\n"
      "pressed down — runs a warm-up, then times the measured steps.\n\noptions");
  options.add_options()("help,h", "show this help")("particles", po::value(&particles)->default_value(particles),
                                                    "spheres in the generated block")(
      "steps", po::value(&steps)->default_value(steps), "measured steps")(
      "warmup", po::value(&warmup)->default_value(warmup), "steps before the measurement")(
      "threads", po::value(&threads)->default_value(threads), "TBB threads")(
      "seed", po::value(&seed)->default_value(seed), "packing seed")(
      "packing", po::value(&packing_file), "read spheres from FILE ('x y z r' per line, metres, # comments)")(
      "write-packing", po::value(&write_packing_file), "write the generated packing to FILE")(
      "bond-range", po::value(&bond_range)->default_value(bond_range), "bond every pair closer than F·(r_i + r_j)")(
      "platen-speed-m-s", po::value(&platen_speed)->default_value(platen_speed),
      "downward speed of the top layer, m/s")("skin-radii", po::value(&skin_radii)->default_value(skin_radii),
                                              "Verlet skin in mean radii")(
      "safety", po::value(&safety)->default_value(safety), "time step as a fraction of the critical step")(
      "json", po::bool_switch(&json), "print one JSON object on stdout");
  po::variables_map vm;
  if (!parse_flags(args, options, vm)) return kExitOk;
  require_in_range("--threads", threads, 1, 256);
  require_in_range("--steps", double(steps), 1, 1e9);
  require_in_range("--skin-radii", skin_radii, 0.0, 2.0, false, true);

  BenchmarkSceneOptions scene_options;
  scene_options.particles = particles;
  scene_options.seed = seed;
  scene_options.packing_file = packing_file;
  scene_options.bond_range = bond_range;
  scene_options.platen_speed = platen_speed;
  scene_options.simulation.skin = skin_radii * scene_options.radii.mean;
  scene_options.simulation.safety_factor = safety;

  tbb::task_arena arena(threads);
  const auto t0 = std::chrono::steady_clock::now();
  BenchmarkScene scene;
  arena.execute([&] { scene = build_benchmark_scene(scene_options); });
  if (!write_packing_file.empty()) write_packing(scene.packing, write_packing_file);
  Simulation& sim = *scene.simulation;
  sim.run(warmup, arena);
  const double setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const RunStatistics before = sim.statistics();
  const std::size_t broken_before = sim.bond_counts().broken();

  const auto t1 = std::chrono::steady_clock::now();
  sim.run(steps, arena);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  const RunStatistics& after = sim.statistics();

  const double n = double(sim.size());
  const double pair_steps = after.interacting_pair_steps - before.interacting_pair_steps;
  const double listed_steps = after.listed_pair_steps - before.listed_pair_steps;
  const auto stage = [&](double a, double b) { return a - b; };
  const auto& sa = after.seconds;
  const auto& sb = before.seconds;
  const BondCounts bonds = sim.bond_counts();

  nlohmann::ordered_json j;
  j["particles"] = sim.size();
  j["pairs"] = pair_steps / double(steps);
  j["listed_pairs"] = listed_steps / double(steps);
  j["bonds"] = scene.bonds;
  j["broken_bonds"] = bonds.broken() - broken_before;
  j["broken_bonds_total"] = bonds.broken();
  j["broken_bonds_tension"] = bonds.broken_tension;
  j["broken_bonds_shear"] = bonds.broken_shear;
  j["steps"] = steps;
  j["warmup_steps"] = warmup;
  j["threads"] = threads;
  j["seconds"] = seconds;
  j["particle_steps_per_s"] = n * double(steps) / seconds;
  j["pair_steps_per_s"] = pair_steps / seconds;
  j["listed_pair_steps_per_s"] = listed_steps / seconds;
  j["ns_per_pair_step"] = 1e9 * seconds / pair_steps;
  j["state_hash"] = hex(sim.state_hash());
  j["stage_seconds"] = {{"neighbour", stage(sa.neighbour, sb.neighbour)},
                        {"pair_forces", stage(sa.pair_forces, sb.pair_forces)},
                        {"boundary_forces", stage(sa.boundary_forces, sb.boundary_forces)},
                        {"gather", stage(sa.gather, sb.gather)},
                        {"breakage", stage(sa.breakage, sb.breakage)},
                        {"integrate", stage(sa.integrate, sb.integrate)}};
  j["rebuilds"] = after.rebuilds - before.rebuilds;
  j["resorts"] = after.resorts - before.resorts;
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
                  {"source", packing_file.empty() ? std::string("generated") : packing_file}};
  j["setup_seconds"] = setup_seconds;

  if (json) {
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  std::cout << std::left;
  auto row = [](const std::string& name, const std::string& value, const std::string& unit = "") {
    std::cout << "  " << std::setw(26) << name << std::setw(18) << value << unit << "\n";
  };
  auto num = [](double v, int precision = 4) {
    std::ostringstream s;
    s << std::setprecision(precision) << v;
    return s.str();
  };
  std::cout << "tbm bench: bonded block, " << threads << " thread(s)\n";
  row("particles", std::to_string(sim.size()));
  row("bonds (coordination)", std::to_string(scene.bonds) + " (" + num(scene.coordination, 3) + ")");
  row("interacting pairs", num(pair_steps / double(steps), 6), "mean per step");
  row("listed pairs", num(listed_steps / double(steps), 6), "mean per step");
  row("steps", std::to_string(steps), "after " + std::to_string(warmup) + " warm-up");
  row("wall time", num(seconds), "s");
  row("particle-steps/s", num(n * double(steps) / seconds), "");
  row("pair-steps/s", num(pair_steps / seconds), "");
  row("time per pair-step", num(1e9 * seconds / pair_steps), "ns");
  row("broken bonds",
      std::to_string(bonds.broken() - broken_before) + " measured, " + std::to_string(bonds.broken()) + " total");
  row("time step", num(sim.time_step()), "s (critical " + num(sim.critical_time_step()) + " s)");
  row("neighbour rebuilds", std::to_string(after.rebuilds - before.rebuilds));
  row("memory", num(double(sim.memory_bytes()) / n), "bytes per particle");
  row("state hash", hex(sim.state_hash()));
  std::cout << "  stage seconds: neighbour " << num(stage(sa.neighbour, sb.neighbour), 3) << ", pair forces "
            << num(stage(sa.pair_forces, sb.pair_forces), 3) << ", boundaries "
            << num(stage(sa.boundary_forces, sb.boundary_forces), 3) << ", gather "
            << num(stage(sa.gather, sb.gather), 3) << ", breakage " << num(stage(sa.breakage, sb.breakage), 3)
            << ", integrate " << num(stage(sa.integrate, sb.integrate), 3) << "\n";
  std::cout << "  packing: " << num(scene.packing.seconds, 3) << " s, porosity " << num(scene.packing.porosity, 4)
            << ", " << scene.packing.sweeps << " sweeps\n";
  return kExitOk;
}
}  // namespace

const CommandRegistration kBenchCommand(
    "bench", "engine benchmark: a bonded block pressed by a platen; particle- and pair-steps per second", run_bench,
    900);

}  // namespace tbmdem::app
