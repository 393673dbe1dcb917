#include "tbmdem/engine/neighbour_search.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "tbmdem/engine/contact_law.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

namespace {

constexpr std::size_t kParticleBlock = 1024;

/// Runs body(begin, end) over fixed blocks of [0, n); blocks never depend on threads.
template <class Body>
void for_blocks(std::size_t n, std::size_t block, Body&& body) {
  const std::size_t blocks = (n + block - 1) / block;
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, blocks, 1),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t b = r.begin(); b < r.end(); ++b) body(b * block, std::min(n, (b + 1) * block));
      },
      tbb::simple_partitioner());
}

/// Exclusive prefix sum; returns the total.
std::uint64_t prefix_sum(std::vector<std::uint32_t>& counts_to_offsets) {
  std::uint64_t total = 0;
  for (auto& c : counts_to_offsets) {
    const std::uint32_t v = c;
    c = std::uint32_t(total);
    total += v;
  }
  return total;
}

}  // namespace

void CellGrid::build(const ParticleArrays& p, double cell_size) {
  build(p.x.data(), p.y.data(), p.z.data(), p.size(), cell_size);
}

void CellGrid::build(const double* px, const double* py, const double* pz, std::size_t n, double cell_size) {
  if (!(cell_size > 0.0) || !std::isfinite(cell_size))
    throw SimulationError("neighbour grid cell size " + format_number(cell_size) + " m is not a positive number.");
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  if (n > 0) {
    using Box = std::array<double, 6>;
    const Box init = {INFINITY, INFINITY, INFINITY, -INFINITY, -INFINITY, -INFINITY};
    const Box box = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, n, 4096), init,
        [&](const tbb::blocked_range<std::size_t>& r, Box b) {
          for (std::size_t k = r.begin(); k < r.end(); ++k) {
            b[0] = std::min(b[0], px[k]);
            b[1] = std::min(b[1], py[k]);
            b[2] = std::min(b[2], pz[k]);
            b[3] = std::max(b[3], px[k]);
            b[4] = std::max(b[4], py[k]);
            b[5] = std::max(b[5], pz[k]);
          }
          return b;
        },
        [](Box a, const Box& b) {
          for (int k = 0; k < 3; ++k) a[k] = std::min(a[k], b[k]), a[k + 3] = std::max(a[k + 3], b[k + 3]);
          return a;
        });  // min/max are exact: the result never depends on the split
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(box[k]) || !std::isfinite(box[k + 3]))
        throw SimulationError("a particle position is not finite: the simulation became unstable.");
      lo[k] = std::max(box[k], limit_lo_[k]);
      hi[k] = std::max(lo[k], std::min(box[k + 3], limit_hi_[k]));
    }
  }
  // Cubic cells of edge >= cell_size; coarsen if the box is so sparse that cells
  // would outnumber particles by far (memory stays O(N)).
  double edge = cell_size;
  auto count_cells = [&](double e, int* dims) {
    std::size_t total = 1;
    for (int k = 0; k < 3; ++k) {
      dims[k] = std::max(1, int(std::floor((hi[k] - lo[k]) / e)) + 1);
      total *= std::size_t(dims[k]);
    }
    return total;
  };
  int dims[3];
  while (count_cells(edge, dims) > 4 * n + 64) edge *= 1.25;
  edge_ = edge;
  for (int k = 0; k < 3; ++k) {
    lo_[k] = lo[k];
    n_[k] = dims[k];
  }
  // Longest axis slowest (DESIGN.md: each thread's share meets the other on a small plane).
  std::iota(axis_, axis_ + 3, 0);
  std::stable_sort(axis_, axis_ + 3, [&](int a, int b) { return hi[a] - lo[a] > hi[b] - lo[b]; });

  const std::size_t ncell = count_cells(edge, dims);
  cell_.resize(n);
  const double inv = 1.0 / edge_;
  const int a0 = axis_[0], a1 = axis_[1], a2 = axis_[2];
  const double* coord[3] = {px, py, pz};
  for_blocks(n, kParticleBlock, [&](std::size_t b, std::size_t e) {
    for (std::size_t k = b; k < e; ++k) {
      int c[3];
      // Clamped before the cast: a sphere far outside the limits (an ejected fragment) may be
      // more cells away than an int holds. The same cell as clamping after it, where it fits.
      for (int d = 0; d < 3; ++d) c[d] = int(std::clamp((coord[d][k] - lo_[d]) * inv, 0.0, double(n_[d] - 1)));
      cell_[k] = std::uint32_t((c[a0] * n_[a1] + c[a1]) * n_[a2] + c[a2]);
    }
  });
  // Counting sort, stable by slot: deterministic.
  start_.assign(ncell + 1, 0);
  for (std::size_t k = 0; k < n; ++k) ++start_[cell_[k] + 1];
  for (std::size_t c = 0; c < ncell; ++c) start_[c + 1] += start_[c];
  order_.resize(n);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < n; ++k) order_[fill[cell_[k]]++] = std::uint32_t(k);
}

namespace {

/// Merges particle i's sorted candidates with its old pairs [b, b_end) of `pairs`: old
/// state is kept; old bonded pairs that are no longer candidates stay; old unbonded ones
/// beyond the cutoff (not touching, so carrying no state) go. emit(j, old_index or -1).
template <class Emit>
void merge_with_old_pairs(const ParticleArrays& p, const PairList& pairs, std::uint32_t i, std::size_t b,
                          std::size_t b_end, const std::vector<std::uint32_t>& cand, Emit&& emit) {
  const std::uint8_t removed = std::uint8_t(Motion::Removed);
  std::size_t a = 0;
  while (a < cand.size() || b < b_end) {
    if (b < b_end && (a == cand.size() || pairs.j[b] < cand[a])) {
      // Old bonded (and held) pairs stay however far apart, unless a sphere was removed.
      if (pairs.bonded[b] && p.motion[i] != removed && p.motion[pairs.j[b]] != removed)
        emit(pairs.j[b], std::int64_t(b));
      ++b;
    } else if (b < b_end && pairs.j[b] == cand[a]) {
      emit(cand[a], std::int64_t(b));
      ++a;
      ++b;
    } else {
      emit(cand[a], std::int64_t(-1));
      ++a;
    }
  }
}

}  // namespace

std::size_t NeighbourSearch::rebuild_pairs(const ParticleArrays& p, PairList& pairs, double skin) {
  const std::size_t n = p.size();
  const double r_max = n ? *std::max_element(p.radius.begin(), p.radius.end()) : 0.0;
  grid_.build(p, 2.0 * r_max + skin);

  // Where each particle's old pairs start (old list is sorted by i, then j).
  std::vector<std::uint32_t> old_start(n + 1, 0);
  for (std::size_t q = 0; q < pairs.size(); ++q) ++old_start[pairs.i[q] + 1];
  for (std::size_t k = 0; k < n; ++k) old_start[k + 1] += old_start[k];

  // Candidates j > i of particle i, sorted.
  const std::uint8_t removed = std::uint8_t(Motion::Removed);
  auto candidates = [&](std::uint32_t i, std::vector<std::uint32_t>& out) {
    out.clear();
    if (p.motion[i] == removed) return;
    const double xi = p.x[i], yi = p.y[i], zi = p.z[i], ri = p.radius[i];
    grid_.for_each_near(grid_.cell_of_particle(i), [&](std::uint32_t j) {
      if (j <= i || p.motion[j] == removed) return;
      const double dx = p.x[j] - xi, dy = p.y[j] - yi, dz = p.z[j] - zi;
      const double cut = ri + p.radius[j] + skin;
      if (dx * dx + dy * dy + dz * dz < cut * cut) out.push_back(j);
    });
    std::sort(out.begin(), out.end());
  };
  auto merge = [&](std::uint32_t i, const std::vector<std::uint32_t>& cand, auto&& emit) {
    merge_with_old_pairs(p, pairs, i, old_start[i], old_start[i + 1], cand, emit);
  };

  std::size_t bonds_dropped = 0;  // bonds of removed spheres leave with them
  for (std::size_t q = 0; q < pairs.size(); ++q)
    bonds_dropped += pairs.bonded[q] == kBonded && (p.motion[pairs.i[q]] == removed || p.motion[pairs.j[q]] == removed);
  std::vector<std::uint32_t> count(n, 0);
  for_blocks(n, kParticleBlock, [&](std::size_t b, std::size_t e) {
    std::vector<std::uint32_t> cand;
    for (std::size_t i = b; i < e; ++i) {
      candidates(std::uint32_t(i), cand);
      std::uint32_t c = 0;
      merge(std::uint32_t(i), cand, [&](std::uint32_t, std::int64_t) { ++c; });
      count[i] = c;
    }
  });
  const std::uint64_t total = prefix_sum(count);  // count now holds offsets
  if (total >= (std::uint64_t(1) << 31))
    throw SimulationError("the pair list would hold " + std::to_string(total) +
                          " pairs, more than the engine's 2^31 limit.");

  PairList rebuilt;
  rebuilt.copy_layout(pairs);
  rebuilt.resize_state(total);
  for_blocks(n, kParticleBlock, [&](std::size_t b, std::size_t e) {
    std::vector<std::uint32_t> cand;
    for (std::size_t i = b; i < e; ++i) {
      candidates(std::uint32_t(i), cand);
      std::size_t q = count[i];
      merge(std::uint32_t(i), cand, [&](std::uint32_t j, std::int64_t old) {
        rebuilt.i[q] = std::uint32_t(i);
        rebuilt.j[q] = j;
        rebuilt.copy_state(q, pairs, old);
        ++q;
      });
    }
  });
  // Peak memory: the old list plus the new state only. The per-step arrays are
  // recomputed anyway, so the new list reuses the old one's storage for them.
  rebuilt.take_results(pairs);
  std::swap(pairs, rebuilt);
  rebuilt = PairList();  // frees the old state before the results and slots grow
  pairs.slot = std::vector<std::uint32_t>();
  pairs.resize_results(total);
  build_gather_slots(n, pairs);
  return bonds_dropped;
}

void build_gather_slots(std::size_t n, PairList& pairs) {
  const std::size_t np = pairs.size();
  std::vector<std::uint32_t> as_j(n, 0), as_i(n, 0);
  for (std::size_t q = 0; q < np; ++q) {
    ++as_i[pairs.i[q]];
    ++as_j[pairs.j[q]];
  }
  std::uint32_t k_max = 1;
  for (std::size_t k = 0; k < n; ++k) k_max = std::max(k_max, as_i[k] + as_j[k]);
  pairs.slots_per_particle = k_max;
  const std::uint32_t pad = std::uint32_t(np) << 1;  // the zero entry at index np
  pairs.slot.assign(n * std::size_t(k_max), pad);
  std::vector<std::uint32_t> fill(n, 0);
  // Slot order per particle: pairs where it is j (by i), then pairs where it is i (by j).
  for (std::size_t q = 0; q < np; ++q) {
    const std::uint32_t j = pairs.j[q];
    pairs.slot[std::size_t(j) * k_max + fill[j]++] = (std::uint32_t(q) << 1) | 1u;
  }
  for (std::size_t q = 0; q < np; ++q) {
    const std::uint32_t i = pairs.i[q];
    pairs.slot[std::size_t(i) * k_max + fill[i]++] = std::uint32_t(q) << 1;
  }
  pairs.group_slots.assign((n + kGatherGroup - 1) / kGatherGroup, 0);
  for (std::size_t k = 0; k < n; ++k)
    pairs.group_slots[k / kGatherGroup] = std::max(pairs.group_slots[k / kGatherGroup], fill[k]);
}

void NeighbourSearch::resort(ParticleArrays& p, PairList& pairs, BoundaryPairList& bp, double skin,
                             const ContactLaw& law) {
  const std::size_t n = p.size();
  const double r_max = n ? *std::max_element(p.radius.begin(), p.radius.end()) : 0.0;
  grid_.build(p, 2.0 * r_max + skin);
  const std::vector<std::uint32_t> order = grid_.order();  // new slot k holds old slot order[k]
  std::vector<std::uint32_t> new_slot(n);
  for (std::size_t k = 0; k < n; ++k) new_slot[order[k]] = std::uint32_t(k);
  p.permute(order);

  // Remap pairs; keep i < j (swapping flips the sign of u_t: it is j relative to i).
  const std::size_t np = pairs.size();
  std::vector<std::uint64_t> key(np);
  for (std::size_t q = 0; q < np; ++q) {
    std::uint32_t a = new_slot[pairs.i[q]], b = new_slot[pairs.j[q]];
    if (a > b) {
      std::swap(a, b);
      pairs.utx[q] = -pairs.utx[q];
      pairs.uty[q] = -pairs.uty[q];
      pairs.utz[q] = -pairs.utz[q];
      if (pairs.rotational) {  // bending flips with the pair; twist about n does not (n flips too)
        pairs.bendx[q] = -pairs.bendx[q];
        pairs.bendy[q] = -pairs.bendy[q];
        pairs.bendz[q] = -pairs.bendz[q];
      }
      law.swap_sides(pairs, q);
    }
    pairs.i[q] = a;
    pairs.j[q] = b;
    key[q] = (std::uint64_t(a) << 32) | b;
  }
  std::vector<std::uint32_t> by_key(np);
  std::iota(by_key.begin(), by_key.end(), 0u);
  std::sort(by_key.begin(), by_key.end(), [&](std::uint32_t u, std::uint32_t v) { return key[u] < key[v]; });
  auto reorder = [&](auto& v) {
    std::remove_reference_t<decltype(v)> out(v.size());
    for (std::size_t q = 0; q < np; ++q) out[q] = v[by_key[q]];
    for (std::size_t q = np; q < v.size(); ++q) out[q] = v[q];
    v.swap(out);
  };
  reorder(pairs.i);
  reorder(pairs.j);
  reorder(pairs.bonded);
  reorder(pairs.fresh);
  for (auto* v : pairs.state_arrays()) reorder(*v);
  auto reorder_strided = [&](auto& v, std::size_t stride) {
    std::remove_reference_t<decltype(v)> out(v.size());
    for (std::size_t q = 0; q < np; ++q)
      std::copy_n(v.begin() + by_key[q] * stride, stride, out.begin() + q * stride);
    v.swap(out);
  };
  reorder_strided(pairs.law_state, pairs.law_doubles);
  reorder_strided(pairs.law_flags, pairs.law_bytes);

  // Boundary pairs: remap and keep them sorted by (particle, boundary).
  const std::size_t nb = bp.size();
  std::vector<std::uint64_t> bkey(nb);
  for (std::size_t q = 0; q < nb; ++q) {
    bp.particle[q] = new_slot[bp.particle[q]];
    bkey[q] = (std::uint64_t(bp.particle[q]) << 16) | bp.boundary[q];
  }
  std::vector<std::uint32_t> bord(nb);
  std::iota(bord.begin(), bord.end(), 0u);
  std::sort(bord.begin(), bord.end(), [&](std::uint32_t u, std::uint32_t v) { return bkey[u] < bkey[v]; });
  BoundaryPairList sorted;
  sorted.resize(nb);
  for (std::size_t q = 0; q < nb; ++q) {
    const std::uint32_t s = bord[q];
    sorted.particle[q] = bp.particle[s];
    sorted.boundary[q] = bp.boundary[s];
    sorted.utx[q] = bp.utx[s];
    sorted.uty[q] = bp.uty[s];
    sorted.utz[q] = bp.utz[s];
  }
  std::swap(bp, sorted);
}

void NeighbourSearch::rebuild_boundary_pairs(const ParticleArrays& p,
                                             const std::vector<std::unique_ptr<Boundary>>& boundaries,
                                             BoundaryPairList& list, double skin) {
  const std::size_t n = p.size();
  const std::size_t nb = boundaries.size();
  std::vector<std::uint32_t> old_start(n + 1, 0);
  for (std::size_t q = 0; q < list.size(); ++q) ++old_start[list.particle[q] + 1];
  for (std::size_t k = 0; k < n; ++k) old_start[k + 1] += old_start[k];

  auto visit = [&](std::size_t i, auto&& emit) {
    const Eigen::Vector3d c(p.x[i], p.y[i], p.z[i]);
    std::size_t o = old_start[i];
    for (std::size_t b = 0; b < nb; ++b) {
      while (o < old_start[i + 1] && list.boundary[o] < b) ++o;
      if (p.motion[i] == std::uint8_t(Motion::Removed) || !boundaries[b]->may_touch(c, p.radius[i], skin)) continue;
      const bool kept = o < old_start[i + 1] && list.boundary[o] == b;
      emit(b, kept ? std::int64_t(o) : std::int64_t(-1));
    }
  };
  std::vector<std::uint32_t> count(n, 0);
  for_blocks(n, kParticleBlock, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      std::uint32_t c = 0;
      visit(i, [&](std::size_t, std::int64_t) { ++c; });
      count[i] = c;
    }
  });
  const std::uint64_t total = prefix_sum(count);
  BoundaryPairList fresh;
  fresh.resize(total);
  for_blocks(n, kParticleBlock, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      std::size_t q = count[i];
      visit(i, [&](std::size_t bi, std::int64_t old) {
        fresh.particle[q] = std::uint32_t(i);
        fresh.boundary[q] = std::uint16_t(bi);
        fresh.utx[q] = old >= 0 ? list.utx[old] : 0.0;
        fresh.uty[q] = old >= 0 ? list.uty[old] : 0.0;
        fresh.utz[q] = old >= 0 ? list.utz[old] : 0.0;
        ++q;
      });
    }
  });
  std::swap(list, fresh);
  for (auto& b : boundaries) b->mark_neighbour_build();
}

}  // namespace tbmdem::dem
