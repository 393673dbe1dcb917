// The graded packing (fine spheres where a scene needs detail, coarse ones elsewhere,
// one packing) and the cutting block built from it: the size follows the field, no
// sphere overlaps another, the solid fraction has no dip at the zone borders, bonds
// join sizes, and the block stands on its own without a cutter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "common/small_cutting_scene.hpp"
#include "tbmdem/models/preset_files.hpp"
#include "tbmdem/scenes/container.hpp"
#include "tbmdem/scenes/cutting_block.hpp"
#include "tbmdem/scenes/linear_cutting.hpp"
#include "tbmdem/scenes/material.hpp"
#include "tbmdem/scenes/packing.hpp"

namespace graded_block_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem;
using namespace tbmdem::dem;

namespace {
constexpr double kFine = 1.0e-3, kCoarse = 2.5e-3, kGradient = 0.15;  // m, m, dr/ds
constexpr double kFineUntil = 0.02;                                   // m: x below this is fine
const Eigen::Vector3d kLower(0, 0, 0), kUpper(0.07, 0.03, 0.03);

double field_at(const Eigen::Vector3d& x) {
  return std::min(kCoarse, kFine + kGradient * std::max(0.0, x.x() - kFineUntil));
}

Packing graded_box(std::uint64_t seed) {
  PackingOptions o;
  o.radii.relative_spread = 0.1;
  o.porosity = 0.4;
  o.seed = seed;
  o.field.mean_at = field_at;
  o.field.smallest = kFine;
  o.field.largest = kCoarse;
  return generate_packing(BoxContainer(kLower, kUpper), o);
}
}  // namespace

// Each sphere's radius is the field's at its place: the spread is ±10 %, and the
// relaxation moves spheres from where they were drawn (while the packing is dilute, a
// sphere travels a few diameters), so the mean |r/r(x) − 1| stays below 0.08 and 99 % of
// the spheres within 0.3; no pair overlaps; per volume the fine zone holds (2.5)³ = 15.6×
// the spheres of the coarse zone (number density ∝ 1/r³).
TEST(GradedPacking, RadiiFollowTheFieldWithoutOverlaps) {
  const Packing p = graded_box(3);
  std::size_t fine = 0, coarse = 0;
  std::vector<double> mismatch;
  for (std::size_t i = 0; i < p.size(); ++i) {
    mismatch.push_back(std::abs(p.radii[i] / field_at(p.centres[i]) - 1.0));
    fine += p.centres[i].x() < kFineUntil ? 1 : 0;
    coarse += p.centres[i].x() > kFineUntil + (kCoarse - kFine) / kGradient ? 1 : 0;
  }
  std::sort(mismatch.begin(), mismatch.end());
  double mean_mismatch = 0.0;
  for (double m : mismatch) mean_mismatch += m / double(mismatch.size());
  const double p99 = mismatch[std::size_t(0.99 * double(mismatch.size()))];
  EXPECT_LT(mean_mismatch, 0.08);
  EXPECT_LT(p99, 0.3);
  // Per volume: the fine slab is 20 mm long, the coarse one 40 mm.
  const double coarse_length = kUpper.x() - kFineUntil - (kCoarse - kFine) / kGradient;
  const double density_ratio = (double(fine) / kFineUntil) / (double(coarse) / coarse_length);
  EXPECT_NEAR(density_ratio, std::pow(kCoarse / kFine, 3), 0.25 * std::pow(kCoarse / kFine, 3));
  double closest = INFINITY;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double d = (p.centres[i] - p.centres[j]).norm();
      closest = std::min(closest, d / (p.radii[i] + p.radii[j]));
    }
  std::printf(
      "graded packing: %zu spheres (%zu fine, %zu coarse), density ratio %.1f, |r/r(x) - 1| mean %.3f, "
      "99 %% %.3f, max %.3f; closest d/(ri+rj) %.6f\n",
      p.size(), fine, coarse, density_ratio, mean_mismatch, p99, mismatch.back(), closest);
  EXPECT_GE(closest, 1.0 - 1e-12);
}

// No gaps at the zone borders: the solid fraction of slabs across the grading, away from
// the walls (measured exactly, by whether points of a fine lattice lie in a sphere), has
// no dip where the sizes change: the transition's slabs are at least as dense as the
// fine zone less 0.03 (a seam between two packings would show a layer of voids), and no
// slab is below 0.55; the bonds a 1.05 bond range makes per sphere (the coordination)
// do not dip either; and spheres of different sizes bond to each other.
TEST(GradedPacking, SolidFractionAndCoordinationHaveNoDipAtTheZoneBorders) {
  const Packing p = graded_box(4);
  const double wall = 2.0 * kCoarse;  // leave out the layers along the walls
  constexpr int kSlabs = 6;
  const double x0 = wall, x1 = kUpper.x() - wall, slab = (x1 - x0) / kSlabs;
  // Spheres sorted by x, for the point test.
  std::vector<std::size_t> by_x(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) by_x[i] = i;
  std::sort(by_x.begin(), by_x.end(),
            [&](std::size_t a, std::size_t b) { return p.centres[a].x() < p.centres[b].x(); });
  auto solid_at = [&](const Eigen::Vector3d& point) {
    auto it = std::lower_bound(by_x.begin(), by_x.end(), point.x() - kCoarse * 1.2,
                               [&](std::size_t i, double x) { return p.centres[i].x() < x; });
    for (; it != by_x.end() && p.centres[*it].x() <= point.x() + kCoarse * 1.2; ++it)
      if ((p.centres[*it] - point).squaredNorm() < p.radii[*it] * p.radii[*it]) return true;
    return false;
  };
  constexpr int kPoints = 24;  // per axis and slab
  double fraction[kSlabs] = {}, bonds[kSlabs] = {}, count[kSlabs] = {};
  std::size_t cross_size_bonds = 0;
  for (int k = 0; k < kSlabs; ++k) {
    std::size_t inside = 0, total = 0;
    for (int a = 0; a < kPoints; ++a)
      for (int b = 0; b < kPoints; ++b)
        for (int c = 0; c < kPoints; ++c) {
          const Eigen::Vector3d point(x0 + (k + (a + 0.5) / kPoints) * slab,
                                      wall + (b + 0.5) / kPoints * (kUpper.y() - 2.0 * wall),
                                      wall + (c + 0.5) / kPoints * (kUpper.z() - 2.0 * wall));
          inside += solid_at(point) ? 1 : 0;
          ++total;
        }
    fraction[k] = double(inside) / double(total);
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector3d& c = p.centres[i];
    if (c.y() < wall || c.y() > kUpper.y() - wall || c.z() < wall || c.z() > kUpper.z() - wall) continue;
    if (c.x() < x0 || c.x() >= x1) continue;
    const int k = std::min(kSlabs - 1, int((c.x() - x0) / slab));
    count[k] += 1.0;
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (j == i || (p.centres[j] - c).norm() >= 1.05 * (p.radii[i] + p.radii[j])) continue;
      bonds[k] += 1.0;
      cross_size_bonds += std::max(p.radii[i], p.radii[j]) > 1.3 * std::min(p.radii[i], p.radii[j]) ? 1 : 0;
    }
  }
  double c_lo = 1e9, c_hi = 0.0, lowest = 1.0;
  for (int k = 0; k < kSlabs; ++k) {
    const double coordination = bonds[k] / count[k];
    std::printf("slab %d (x %.1f-%.1f mm): %4.0f spheres, solid fraction %.3f, coordination %.2f\n", k,
                1e3 * (x0 + k * slab), 1e3 * (x0 + (k + 1) * slab), count[k], fraction[k], coordination);
    c_lo = std::min(c_lo, coordination), c_hi = std::max(c_hi, coordination);
    lowest = std::min(lowest, fraction[k]);
  }
  // Slab 0 is wholly fine; slabs 1-2 hold the transition (x 20-30 mm).
  EXPECT_GT(fraction[1], fraction[0] - 0.03);
  EXPECT_GT(fraction[2], fraction[0] - 0.03);
  EXPECT_GT(lowest, 0.55);
  EXPECT_LT(c_hi - c_lo, 0.2 * c_hi);
  EXPECT_GT(cross_size_bonds, 20u);  // spheres of different sizes do bond to each other
}

namespace {
/// The small scene of the cutting tests (a 100 mm disc, S 30, p 4).
models::DiscCutter small_disc() { return tbmdem::test::small_cutter(); }

/// Long enough for a hundred elastic waves across the block (~20 µs each) and for a loose
/// sphere to show: free fall reaches 20 mm/s in 2 ms.
constexpr double kAtRestSeconds = 0.002;

LabMaterial shipped_material(const std::string& name) {
  return make_lab_material(
      models::load_dem_material(std::filesystem::path(TBMDEM_SOURCE_DIR) / "data" / "materials" / (name + ".toml")));
}

LinearCuttingOptions small_cut() {
  LinearCuttingOptions o;
  o.spacing = 0.03;
  o.penetration = 0.004;
  o.speed = 0.6;
  o.margins.steady_length = 0.02;
  o.margins.side = 0.01;
  o.margins.below = 0.012;
  o.sleeping = false;  // every sphere integrated: nothing at rest is hidden by sleep
  o.local_damping = 0.0;
  return o;
}
}  // namespace

// The graded cutting block: fine spheres (p/1.5 across: 1.33 mm radius) fill the band, coarse
// ones (the material's 2.7 mm) the rest, the graded ones between; every fine
// sphere lies in or near the band (drifting at most to where the field doubles); the base is
// fixed and no sphere is loose.
TEST(GradedBlock, FineSpheresFillTheCuttingBandAndCoarsenAwayFromIt) {
  const LabMaterial material = shipped_material("granite-paper");
  const models::DiscCutter disc = small_disc();
  LinearCuttingOptions o = small_cut();
  o.graded.enabled = true;
  o.graded.penetration_diameters = 1.5;  // fine radius 1.33 mm
  o.margins.side = 0.02;                 // room for the radius to reach the coarse one
  o.margins.below = 0.025;
  const CuttingBlock block = make_cutting_block(material, disc, o);
  const CuttingBlockGeometry& g = block.geometry;
  std::printf("graded block %.0f x %.0f x %.0f mm: %zu fine, %zu graded, %zu coarse, %zu loose left out\n",
              1e3 * g.length, 1e3 * g.width, 1e3 * g.depth, block.zones.fine, block.zones.graded, block.zones.coarse,
              block.loose_removed);
  EXPECT_NEAR(block.zones.fine_radius, 0.004 / 3.0, 1e-12);
  EXPECT_NEAR(block.zones.coarse_radius, 2.7e-3, 1e-12);
  EXPECT_GT(block.zones.fine, 1000u);
  EXPECT_GT(block.zones.graded, 100u);
  EXPECT_GT(block.zones.coarse, 20u);
  std::size_t fixed = 0, stray_fine = 0;
  for (const auto& s : block.spheres) {
    fixed += s.motion == Motion::Fixed ? 1 : 0;
    if (s.radius < 1.1 * 0.004 / 3.0) {
      const double dy = std::max({0.0, g.band_y_low - s.position.y(), s.position.y() - g.band_y_high});
      const double dz = std::max(0.0, -g.band_depth - s.position.z());
      // Drift from where it was drawn, at most to where the field is twice the fine radius.
      stray_fine += std::hypot(dy, dz) > block.zones.fine_radius / o.graded.gradient ? 1 : 0;
    }
    EXPECT_LE(s.position.z(), 0.0);
  }
  EXPECT_GT(fixed, 10u);
  EXPECT_EQ(stray_fine, 0u);
}

// A block stands on its own: carved, bonded and left without a cutter under gravity with
// the cut's contact damping and no local damping, every shipped material's block breaks
// no bond, ejects no sphere and comes to rest (the loose grains are left out; a
// pre-stressed packing would burst). 2 ms here: a hundred wave transits across the block;
// `tbm cut --at-rest` runs the whole duration of a cut.
TEST(BlockAtRest, EveryShippedMaterialStandsWithoutLocalDamping) {
  for (const auto& entry :
       std::filesystem::directory_iterator(std::filesystem::path(TBMDEM_SOURCE_DIR) / "data" / "materials")) {
    if (entry.path().extension() != ".toml") continue;
    const std::string name = entry.path().stem().string();
    const LabMaterial material = shipped_material(name);
    LinearCuttingOptions o = small_cut();
    const BlockAtRest r = run_block_at_rest(material, small_disc(), o, kAtRestSeconds);
    std::printf(
        "%-30s %5zu spheres %6zu bonds: %zu broken, %llu ejected, max speed %.2e m/s after %.3f s "
        "(at %.1f %.1f %.1f mm, %u bonds)\n",
        name.c_str(), r.spheres, r.bonds, r.broken_bonds, static_cast<unsigned long long>(r.ejected), r.max_speed,
        r.simulated_seconds, 1e3 * r.fastest_position.x(), 1e3 * r.fastest_position.y(), 1e3 * r.fastest_position.z(),
        r.fastest_bonds);
    EXPECT_GT(r.bonds, r.spheres) << name;
    EXPECT_EQ(r.broken_bonds, 0u) << name;
    EXPECT_EQ(r.ejected, 0u) << name;
    EXPECT_LT(r.max_speed, 2e-3) << name;  // nothing falls: free fall would reach 0.02 m/s in 2 ms
  }
}

// The graded block too (fine and coarse spheres bonded across sizes; the cut's full
// duration at the small scene's speed would be ~0.5 s: here 2 ms).
TEST(BlockAtRest, AGradedBlockStandsWithoutLocalDamping) {
  const LabMaterial material = shipped_material("granite-coarse-parallel-bond");
  LinearCuttingOptions o = small_cut();
  o.graded.enabled = true;
  o.graded.penetration_diameters = 1.0;  // fine radius 2 mm, coarse 4 mm: a small scene
  const BlockAtRest r = run_block_at_rest(material, small_disc(), o, kAtRestSeconds);
  std::printf("graded parallel-bond block: %zu spheres, %zu bonds: %zu broken, %llu ejected, max speed %.2e m/s\n",
              r.spheres, r.bonds, r.broken_bonds, static_cast<unsigned long long>(r.ejected), r.max_speed);
  EXPECT_EQ(r.broken_bonds, 0u);
  EXPECT_EQ(r.ejected, 0u);
  EXPECT_LT(r.max_speed, 2e-3);
}

}  // namespace graded_block_test
