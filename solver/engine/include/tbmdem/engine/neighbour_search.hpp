#pragma once
// Neighbour search: a uniform cell grid plus a Verlet skin. Pairs are every sphere
// pair closer than r_i + r_j + skin, plus every pair still bonded however far;
// the list is rebuilt only when some sphere moved more than skin/2 (the Simulation
// decides). Rebuilding keeps the state (bonded, L0, u_t) of surviving pairs.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "tbmdem/engine/boundary.hpp"
#include "tbmdem/engine/pair_list.hpp"
#include "tbmdem/engine/particles.hpp"

namespace tbmdem::dem {

/// Cells over the spheres' bounding box, numbered with the longest axis slowest,
/// so that a contiguous range of particles sorted by cell is a slab along it.
class CellGrid {
 public:
  /// Bins the particles into cubic cells of edge at least `cell_size` (m).
  void build(const ParticleArrays& particles, double cell_size);
  /// The same for bare centre arrays of n points.
  void build(const double* x, const double* y, const double* z, std::size_t n, double cell_size);
  /// Limits the grid to a box (points outside are binned in its edge cells), so a
  /// few spheres flung far away do not stretch the grid over empty space.
  void limit_to(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper) {
    limit_lo_ = lower;
    limit_hi_ = upper;
  }

  std::size_t cells() const { return start_.size() - 1; }
  /// Particle slots in cell order (stable within a cell).
  const std::vector<std::uint32_t>& order() const { return order_; }
  std::uint32_t cell_of_particle(std::uint32_t slot) const { return cell_[slot]; }
  /// Calls f(slot) for every particle in the 27 cells around cell c.
  template <class F>
  void for_each_near(std::uint32_t c, F&& f) const;

 private:
  Eigen::Vector3d limit_lo_ = Eigen::Vector3d::Constant(-INFINITY), limit_hi_ = Eigen::Vector3d::Constant(INFINITY);
  double lo_[3] = {0, 0, 0};
  double edge_ = 1.0;
  int n_[3] = {1, 1, 1};     // cells per axis
  int axis_[3] = {0, 1, 2};  // axes from slowest to fastest
  std::vector<std::uint32_t> start_, order_, cell_;
};

template <class F>
void CellGrid::for_each_near(std::uint32_t c, F&& f) const {
  const int n0 = n_[axis_[0]], n1 = n_[axis_[1]], n2 = n_[axis_[2]];
  const int c0 = int(c) / (n1 * n2), c1 = (int(c) / n2) % n1, c2 = int(c) % n2;
  for (int a = std::max(c0 - 1, 0); a <= std::min(c0 + 1, n0 - 1); ++a)
    for (int b = std::max(c1 - 1, 0); b <= std::min(c1 + 1, n1 - 1); ++b) {
      // the fastest axis is contiguous: one run of cells
      const int first = (a * n1 + b) * n2 + std::max(c2 - 1, 0);
      const int last = (a * n1 + b) * n2 + std::min(c2 + 1, n2 - 1);
      for (std::uint32_t k = start_[first]; k < start_[last + 1]; ++k) f(order_[k]);
    }
}

/// Builds and maintains the pair lists.
class ContactLaw;

class NeighbourSearch {
 public:
  /// Rebuilds `pairs` for the current positions with the given skin (m). Pairs of
  /// removed spheres are dropped; returns how many of them were bonded.
  std::size_t rebuild_pairs(const ParticleArrays& particles, PairList& pairs, double skin);
  /// Reorders particles along the grid (longest axis slowest), remaps the pair
  /// list (swapping i, j where needed, which flips u_t and bending, and the law's own
  /// state through ContactLaw::swap_sides) and the boundary pairs.
  void resort(ParticleArrays& particles, PairList& pairs, BoundaryPairList& boundary_pairs, double skin,
              const ContactLaw& law);
  /// Rebuilds sphere–boundary pairs within r + skin, keeping their u_t.
  void rebuild_boundary_pairs(const ParticleArrays& particles, const std::vector<std::unique_ptr<Boundary>>& boundaries,
                              BoundaryPairList& list, double skin);

  const CellGrid& grid() const { return grid_; }
  /// See CellGrid::limit_to.
  void limit_grid_to(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper) { grid_.limit_to(lower, upper); }

 private:
  CellGrid grid_;
};

/// Fills pairs.slot from pairs.i/j (see PairList).
void build_gather_slots(std::size_t particle_count, PairList& pairs);

}  // namespace tbmdem::dem
