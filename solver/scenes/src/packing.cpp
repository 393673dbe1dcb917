#include "tbmdem/scenes/packing.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "random.hpp"
#include "tbmdem/engine/neighbour_search.hpp"
#include "tbmdem/engine/pair_kinematics.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

void RadiusDistribution::validate() const {
  require_positive("radius mean (m)", mean);
  require_in_range("radius relative spread", relative_spread, 0.0, 0.9);
}

void RadiusField::validate() const {
  require_positive("radius field: smallest mean radius (m)", smallest);
  require_in_range("radius field: largest mean radius (m)", largest, smallest, 20.0 * smallest);
}

void PackingOptions::validate() const {
  radii.validate();
  if (!field.empty()) field.validate();
  require_in_range("porosity", porosity, 0.3, 0.9);
  require_in_range("overlap tolerance (fraction of the mean radius)", overlap_tolerance, 1e-6, 0.1);
  require_in_range("max sweeps", double(max_sweeps), 1.0, 1e8);
}

namespace {

constexpr std::size_t kBlock = 1024;
constexpr double kStartSolidFraction = 0.1;  // dilute start: few overlaps
constexpr double kGrowthPerSweep = 2e-3;     // radius growth per sweep while loose
constexpr double kGrowPressure = 1e-3;       // grow while the mean overlap / radius is below this
constexpr double kGrowMaxOverlap = 1e-2;     // ... and the largest overlap / radius too
constexpr std::size_t kJamSweeps = 1000;     // sweeps without growth: the packing is jammed
constexpr std::size_t kFinalSweeps = 2000;   // final relaxation at full size, at most
constexpr double kSkinFraction = 0.4;        // list skin, fraction of the scaled mean radius
constexpr double kMomentum = 0.8;            // heavy-ball factor of the previous displacement

template <class Body>
void for_blocks(std::size_t n, Body&& body) {
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, blocks, 1),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t b = r.begin(); b < r.end(); ++b) body(b, b * kBlock, std::min(n, (b + 1) * kBlock));
      },
      tbb::static_partitioner());
}

/// Full neighbour lists (both directions) in CSR form, within s(Ri+Rj) + skin.
struct NeighbourLists {
  std::vector<std::uint32_t> start, index;
  void build(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z,
             const std::vector<double>& radius, double scale, double skin) {
    const std::size_t n = x.size();
    const double r_max = *std::max_element(radius.begin(), radius.end());
    CellGrid grid;
    grid.build(x.data(), y.data(), z.data(), n, 2.0 * scale * r_max + skin);
    std::vector<std::uint32_t> count(n + 1, 0);
    auto visit = [&](std::size_t i, auto&& emit) {
      grid.for_each_near(grid.cell_of_particle(std::uint32_t(i)), [&](std::uint32_t j) {
        if (j == i) return;
        const double dx = x[j] - x[i], dy = y[j] - y[i], dz = z[j] - z[i];
        const double cut = scale * (radius[i] + radius[j]) + skin;
        if (dx * dx + dy * dy + dz * dz < cut * cut) emit(j);
      });
    };
    for_blocks(n, [&](std::size_t, std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) {
        std::uint32_t c = 0;
        visit(i, [&](std::uint32_t) { ++c; });
        count[i + 1] = c;
      }
    });
    for (std::size_t i = 0; i < n; ++i) count[i + 1] += count[i];
    start.swap(count);
    index.resize(start[n]);
    for_blocks(n, [&](std::size_t, std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) {
        std::size_t k = start[i];
        visit(i, [&](std::uint32_t j) { index[k++] = j; });
        std::sort(index.begin() + start[i], index.begin() + start[i + 1]);  // fixed sum order
      }
    });
  }
};

}  // namespace

Packing generate_packing(const Container& container, const PackingOptions& o) {
  o.validate();
  const auto t0 = std::chrono::steady_clock::now();
  Random random(o.seed);
  const double volume = container.volume();
  const bool graded = !o.field.empty();
  // The yardstick of overlaps, skins and growth: the mean radius, or a graded
  // packing's smallest (its tolerances then hold for its finest spheres).
  const double r_mean = graded ? o.field.smallest : o.radii.mean, spread = o.radii.relative_spread;
  const double r_largest = (graded ? o.field.largest : r_mean) * (1.0 + spread);
  const Eigen::Vector3d extent = container.upper() - container.lower();
  if (extent.minCoeff() < 4.0 * (graded ? o.field.smallest * (1.0 + spread) : r_largest))
    throw InputError("the " + container.describe() + " is too small for spheres of mean radius " +
                     format_number(r_mean) + " m: every side must be at least 2 sphere diameters.");
  const double solid_target = (1.0 - o.porosity) * volume;
  const double expected = solid_target / (4.0 / 3.0 * kPi * r_mean * r_mean * r_mean);  // an upper bound if graded
  if (!graded && expected > 5e7)
    throw InputError("the packing would hold about " + format_number(std::round(expected)) +
                     " spheres: at most 50 million are allowed.");

  // Radii (and, graded, their places) until the solid volume reaches the target.
  std::vector<double> R, x, y, z;
  double solid = 0.0;
  if (!graded) {
    R.reserve(std::size_t(expected * 1.05) + 16);
    while (solid < solid_target) {
      const double r = r_mean * (1.0 + spread * random.uniform(-1.0, 1.0));
      R.push_back(r);
      solid += 4.0 / 3.0 * kPi * r * r * r;
    }
    for (std::size_t i = 0; i < R.size(); ++i) {
      const Eigen::Vector3d c = container.sample(random);
      x.push_back(c.x());
      y.push_back(c.y());
      z.push_back(c.z());
    }
  } else {
    // Rejection: a uniform point is kept with probability (r_smallest/r(x))³, so the
    // number density goes as 1/r³ and every region fills to the same solid fraction.
    while (solid < solid_target) {
      const Eigen::Vector3d c = container.sample(random);
      const double local = o.field.mean_at(c);
      if (!(local >= o.field.smallest * (1.0 - 1e-9) && local <= o.field.largest * (1.0 + 1e-9)))
        throw InputError("the radius field gives " + format_number(local) +
                         " m inside the container: it must stay in [" + format_number(o.field.smallest) + ", " +
                         format_number(o.field.largest) + "] m.");
      const double keep = std::pow(o.field.smallest / local, 3);
      if (random.uniform(0.0, 1.0) >= keep) continue;
      const double r = local * (1.0 + spread * random.uniform(-1.0, 1.0));
      R.push_back(r);
      x.push_back(c.x());
      y.push_back(c.y());
      z.push_back(c.z());
      solid += 4.0 / 3.0 * kPi * r * r * r;
      if (R.size() > std::size_t(5e7))
        throw InputError("the graded packing would hold more than 50 million spheres: coarsen its radius field.");
    }
  }
  const std::size_t n = R.size();
  std::vector<double> nx(n), ny(n), nz(n), xb(n), yb(n), zb(n), ux(n, 0.0), uy(n, 0.0), uz(n, 0.0);

  double scale = std::cbrt(kStartSolidFraction / (1.0 - o.porosity));
  NeighbourLists lists;
  double built_scale = 0.0, skin = 0.0;
  std::size_t sweeps = 0, stall = 0;
  bool jammed = false, done = false;
  std::vector<double> block_overlap, block_disp, block_sum;
  std::vector<std::size_t> block_count;

  auto rebuild = [&] {
    skin = kSkinFraction * scale * r_mean;
    lists.build(x, y, z, R, scale, skin);
    built_scale = scale;
    xb = x;
    yb = y;
    zb = z;
  };
  rebuild();

  while (!done && sweeps < o.max_sweeps) {
    // One Jacobi sweep: push every overlapping pair apart by half the overlap.
    const std::size_t blocks = (n + kBlock - 1) / kBlock;
    block_overlap.assign(blocks, 0.0);
    block_disp.assign(blocks, 0.0);
    block_sum.assign(blocks, 0.0);
    block_count.assign(blocks, 0);
    for_blocks(n, [&](std::size_t blk, std::size_t b, std::size_t e) {
      double worst = 0.0, disp = 0.0, sum = 0.0;
      std::size_t count = 0;
      for (std::size_t i = b; i < e; ++i) {
        double px = 0.0, py = 0.0, pz = 0.0, own_worst = 0.0, own_sum = 0.0, own_count = 0.0;
        const double xi = x[i], yi = y[i], zi = z[i], Ri = R[i];
#pragma omp simd reduction(+ : px, py, pz, own_sum, own_count) reduction(max : own_worst)
        for (std::uint32_t k = lists.start[i]; k < lists.start[i + 1]; ++k) {
          const std::uint32_t j = lists.index[k];
          const double dx = xi - x[j], dy = yi - y[j], dz = zi - z[j];
          const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
          const double overlap = std::max(scale * (Ri + R[j]) - d, 0.0);
          own_worst = std::max(own_worst, overlap);
          own_sum += overlap;
          own_count += overlap > 0.0 ? 1.0 : 0.0;
          const double f = 0.5 * overlap / std::max(d, 1e-300);
          px += f * dx;
          py += f * dy;
          pz += f * dz;
        }
        worst = std::max(worst, own_worst);
        sum += own_sum;
        count += std::size_t(own_count);
        const double r = scale * R[i];
        const Eigen::Vector3d c(x[i], y[i], z[i]);
        worst = std::max(worst, container.protrusion(c, r));
        // Heavy-ball step: the push plus a fraction of the last move (momentum lets
        // crowds of spheres rearrange collectively instead of diffusing apart).
        const double mx = px + kMomentum * ux[i], my = py + kMomentum * uy[i], mz = pz + kMomentum * uz[i];
        const Eigen::Vector3d moved = container.confine(Eigen::Vector3d(x[i] + mx, y[i] + my, z[i] + mz), r);
        ux[i] = moved.x() - x[i];
        uy[i] = moved.y() - y[i];
        uz[i] = moved.z() - z[i];
        nx[i] = moved.x();
        ny[i] = moved.y();
        nz[i] = moved.z();
        const double ex = moved.x() - xb[i], ey = moved.y() - yb[i], ez = moved.z() - zb[i];
        disp = std::max(disp, ex * ex + ey * ey + ez * ez);
      }
      block_overlap[blk] = worst;
      block_disp[blk] = disp;
      block_sum[blk] = sum;
      block_count[blk] = count;
    });
    x.swap(nx);
    y.swap(ny);
    z.swap(nz);
    ++sweeps;
    const double worst = *std::max_element(block_overlap.begin(), block_overlap.end()) / (scale * r_mean);
    const double max_disp = std::sqrt(*std::max_element(block_disp.begin(), block_disp.end()));
    double overlap_sum = 0.0;
    std::size_t overlap_count = 0;
    for (std::size_t b = 0; b < blocks; ++b) overlap_sum += block_sum[b], overlap_count += block_count[b];
    const double mean = overlap_count ? overlap_sum / double(overlap_count) / (scale * r_mean) : 0.0;

    if (scale >= 1.0 || jammed) {
      // Final relaxation; a jammed packing keeps small overlaps, which the final fit removes.
      if (worst < o.overlap_tolerance || ++stall > kFinalSweeps) done = true;
    } else if (mean < kGrowPressure && worst < kGrowMaxOverlap) {
      // Pressure-controlled growth: grow while the packing is loose.
      scale = std::min(1.0, scale * (1.0 + kGrowthPerSweep));
      stall = 0;
    } else if (++stall > kJamSweeps) {
      jammed = true;
      stall = 0;
    }
    if (std::getenv("TBMDEM_PACKING_TRACE") && sweeps % 50 == 0)
      std::fprintf(stderr, "sweep %zu scale %.5f growth %d worst %.3e mean %.3e n %zu stall %zu\n", sweeps, scale,
                   int(jammed), worst, mean, overlap_count, stall);
    if (2.0 * max_disp + (scale - built_scale) * 2.0 * r_largest > skin) rebuild();
  }

  // Scale radii so that no pair overlaps: the packing carries no locked-in stress.
  rebuild();
  double fit = 1.0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = lists.start[i]; k < lists.start[i + 1]; ++k) {
      const std::uint32_t j = lists.index[k];
      const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
      fit = std::min(fit, std::sqrt(dx * dx + dy * dy + dz * dz) / (scale * (R[i] + R[j])));
    }
  Packing packing;
  packing.centres.resize(n);
  packing.radii.resize(n);
  double solid_final = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = scale * fit * R[i];
    packing.radii[i] = r;
    packing.centres[i] = container.confine(Eigen::Vector3d(x[i], y[i], z[i]), r);
    solid_final += 4.0 / 3.0 * kPi * r * r * r;
  }
  packing.container_volume = volume;
  packing.porosity = 1.0 - solid_final / volume;
  packing.target_porosity = o.porosity;
  packing.sweeps = sweeps;
  packing.container = container.describe();
  packing.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return packing;
}

double coordination_number(const Packing& packing, double range_factor) {
  const std::size_t n = packing.size();
  if (n == 0) return 0.0;
  std::vector<double> x(n), y(n), z(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = packing.centres[i].x();
    y[i] = packing.centres[i].y();
    z[i] = packing.centres[i].z();
  }
  const double r_max = *std::max_element(packing.radii.begin(), packing.radii.end());
  NeighbourLists lists;
  lists.build(x, y, z, packing.radii, range_factor, 1e-12 * r_max);
  return double(lists.index.size()) / double(n);
}

std::vector<SphereSpec> make_spheres(const Packing& packing, double density) {
  require_positive("density (kg/m3)", density);
  std::vector<SphereSpec> spheres(packing.size());
  for (std::size_t i = 0; i < packing.size(); ++i) {
    spheres[i].position = packing.centres[i];
    spheres[i].radius = packing.radii[i];
    spheres[i].density = density;
  }
  return spheres;
}

Packing read_packing(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("packing file " + path + " cannot be opened: it must exist and be readable.");
  Packing packing;
  std::string line;
  std::size_t number = 0;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
  while (std::getline(in, line)) {
    ++number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream fields(line);
    double v[4];
    int got = 0;
    while (got < 4 && fields >> v[got]) ++got;
    std::string extra;
    if (got == 0 && !(fields.clear(), fields >> extra)) continue;  // blank or comment
    if (got != 4 || (fields >> extra))
      throw InputError("packing file " + path + " line " + std::to_string(number) +
                       " is not 'x y z r' (four numbers in metres).");
    for (int k = 0; k < 3; ++k)
      require_finite("packing file " + path + " line " + std::to_string(number) + " coordinate", v[k]);
    require_positive("packing file " + path + " line " + std::to_string(number) + " radius (m)", v[3]);
    packing.centres.emplace_back(v[0], v[1], v[2]);
    packing.radii.push_back(v[3]);
    lo = lo.cwiseMin(packing.centres.back() - Eigen::Vector3d::Constant(v[3]));
    hi = hi.cwiseMax(packing.centres.back() + Eigen::Vector3d::Constant(v[3]));
  }
  if (packing.centres.empty()) throw InputError("packing file " + path + " holds no spheres: it needs at least one.");
  double solid = 0.0;
  for (double r : packing.radii) solid += 4.0 / 3.0 * kPi * r * r * r;
  packing.container_volume = (hi - lo).prod();
  packing.porosity = 1.0 - solid / packing.container_volume;  // of the bounding box
  packing.target_porosity = packing.porosity;
  packing.container = "bounding box of " + path;
  return packing;
}

void write_packing(const Packing& packing, const std::string& path) {
  const std::string temporary = path + ".partial";
  {
    std::ofstream out(temporary);
    if (!out) throw InputError("packing file " + path + " cannot be written.");
    out << "# tbmdem packing: " << packing.size() << " spheres, " << packing.container << ", porosity "
        << packing.porosity << "\n# x y z r (m)\n";
    out << std::setprecision(17);
    for (std::size_t i = 0; i < packing.size(); ++i)
      out << packing.centres[i].x() << ' ' << packing.centres[i].y() << ' ' << packing.centres[i].z() << ' '
          << packing.radii[i] << '\n';
    if (!out) throw InputError("packing file " + path + " could not be written completely.");
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
    throw InputError("packing file " + path + " could not be moved into place.");
}

}  // namespace tbmdem::dem
