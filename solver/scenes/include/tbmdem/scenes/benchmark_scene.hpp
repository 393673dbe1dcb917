#pragma once
// The engine's standard benchmark scene (tbm bench): a bonded, dense random block
// of granite-like spheres with the paper's block proportions (0.4 × 0.2 × 0.05 m,
// 8:4:1), its bottom layer fixed and its top layer pressed down as a platen, fast
// enough that bonds start to break within the measured steps.

#include <cstdint>
#include <memory>
#include <string>

#include "tbmdem/engine/contact_law.hpp"
#include "tbmdem/engine/simulation.hpp"
#include "tbmdem/scenes/packing.hpp"

namespace tbmdem::dem {

/// Default bond range: pairs closer than this × (r_i + r_j) are bonded.
inline constexpr double kDefaultBondRange = 1.05;

/// Granite-like micro-parameters for the benchmark (not a calibrated material):
/// E_c = 60 GPa, k_t/k_n = 0.3, σ_b = 40 MPa, τ_b = 80 MPa, μ = 0.879 (paper
/// Table 1), contact damping 0.05 of critical.
ContactLawPtr benchmark_granite_law();
inline constexpr double kGraniteDensity = 2650.0;  ///< kg/m³ (paper Table 1)

struct BenchmarkSceneOptions {
  std::size_t particles = 25000;  ///< spheres wanted (the block is sized for them)
  RadiusDistribution radii{2.7e-3, 0.1};
  double porosity = 0.40;
  std::uint64_t seed = 1;
  double bond_range = kDefaultBondRange;
  std::string packing_file;   ///< if set, spheres come from this "x y z r" file instead
  double platen_speed = 0.4;  ///< m/s, downward speed of the top layer (bonds start to break after ~1,000 steps)
  SimulationOptions simulation{};
  ContactLawPtr law;  ///< the spheres' law; null: benchmark_granite_law()
  void validate() const;
};

struct BenchmarkScene {
  std::unique_ptr<Simulation> simulation;
  Packing packing;
  std::size_t bonds = 0;
  std::size_t top_layer = 0, bottom_layer = 0;
  double coordination = 0.0;  ///< bonds per sphere × 2
  double block_size[3] = {0, 0, 0};
};

BenchmarkScene build_benchmark_scene(const BenchmarkSceneOptions& options);

}  // namespace tbmdem::dem
