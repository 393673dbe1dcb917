#include "tbmdem/scenes/packing.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "random.hpp"
#include "tbmdem/engine/neighbour_search.hpp"
#include "tbmdem/engine/pair_kinematics.hpp"
#include "tbmdem/models/atomic_write.hpp"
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

/// Sphere radii (in units the growth scales) and their first places.
struct Seeds {
  std::vector<double> R, x, y, z;
};

/// Radii until the solid volume reaches the target, each at a uniform place in the container.
Seeds uniform_seeds(const Container& container, const PackingOptions& o, Random& random, double solid_target,
                    double expected) {
  const double r_mean = o.radii.mean, spread = o.radii.relative_spread;
  Seeds s;
  double solid = 0.0;
  s.R.reserve(std::size_t(expected * 1.05) + 16);
  while (solid < solid_target) {
    const double r = r_mean * (1.0 + spread * random.uniform(-1.0, 1.0));
    s.R.push_back(r);
    solid += 4.0 / 3.0 * kPi * r * r * r;
  }
  for (std::size_t i = 0; i < s.R.size(); ++i) {
    const Eigen::Vector3d c = container.sample(random);
    s.x.push_back(c.x());
    s.y.push_back(c.y());
    s.z.push_back(c.z());
  }
  return s;
}

/// Graded: rejection — a uniform point is kept with probability (r_smallest/r(x))³, so
/// the number density goes as 1/r³ and every region fills to the same solid fraction.
Seeds graded_seeds(const Container& container, const PackingOptions& o, Random& random, double solid_target) {
  const double spread = o.radii.relative_spread;
  Seeds s;
  double solid = 0.0;
  while (solid < solid_target) {
    const Eigen::Vector3d c = container.sample(random);
    const double local = o.field.mean_at(c);
    if (!(local >= o.field.smallest * (1.0 - 1e-9) && local <= o.field.largest * (1.0 + 1e-9)))
      throw InputError("the radius field gives " + format_number(local) + " m inside the container: it must stay in [" +
                       format_number(o.field.smallest) + ", " + format_number(o.field.largest) + "] m.");
    const double keep = std::pow(o.field.smallest / local, 3);
    if (random.uniform(0.0, 1.0) >= keep) continue;
    const double r = local * (1.0 + spread * random.uniform(-1.0, 1.0));
    s.R.push_back(r);
    s.x.push_back(c.x());
    s.y.push_back(c.y());
    s.z.push_back(c.z());
    solid += 4.0 / 3.0 * kPi * r * r * r;
    if (s.R.size() > std::size_t(5e7))
      throw InputError("the graded packing would hold more than 50 million spheres: coarsen its radius field.");
  }
  return s;
}

/// Overlap removal with pressure-controlled growth: Jacobi sweeps push overlapping
/// pairs apart (heavy-ball steps) while the radii grow by `scale` up to 1.
class PackingRelaxation {
 public:
  PackingRelaxation(const Container& container, Seeds seeds, double r_mean, double r_largest, double porosity)
      : container_(container),
        R_(std::move(seeds.R)),
        x_(std::move(seeds.x)),
        y_(std::move(seeds.y)),
        z_(std::move(seeds.z)),
        n_(R_.size()),
        r_mean_(r_mean),
        r_largest_(r_largest),
        scale_(std::cbrt(kStartSolidFraction / (1.0 - porosity))),
        nx_(n_),
        ny_(n_),
        nz_(n_),
        xb_(n_),
        yb_(n_),
        zb_(n_),
        ux_(n_, 0.0),
        uy_(n_, 0.0),
        uz_(n_, 0.0) {
    rebuild();
  }

  /// Sweeps until relaxed or `max_sweeps`; returns the sweeps made.
  std::size_t relax(const PackingOptions& o) {
    while (!done_ && sweeps_ < o.max_sweeps) {
      sweep();
      ++sweeps_;
      schedule(o.overlap_tolerance);
    }
    return sweeps_;
  }

  /// Scales radii so that no pair overlaps (the packing carries no locked-in stress) and
  /// confines the spheres to the container.
  Packing fitted() {
    rebuild();
    double fit = 1.0;
    for (std::size_t i = 0; i < n_; ++i)
      for (std::uint32_t k = lists_.start[i]; k < lists_.start[i + 1]; ++k) {
        const std::uint32_t j = lists_.index[k];
        const double dx = x_[i] - x_[j], dy = y_[i] - y_[j], dz = z_[i] - z_[j];
        fit = std::min(fit, std::sqrt(dx * dx + dy * dy + dz * dz) / (scale_ * (R_[i] + R_[j])));
      }
    Packing packing;
    packing.centres.resize(n_);
    packing.radii.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      const double r = scale_ * fit * R_[i];
      packing.radii[i] = r;
      packing.centres[i] = container_.confine(Eigen::Vector3d(x_[i], y_[i], z_[i]), r);
    }
    return packing;
  }

 private:
  void rebuild() {
    skin_ = kSkinFraction * scale_ * r_mean_;
    lists_.build(x_, y_, z_, R_, scale_, skin_);
    built_scale_ = scale_;
    xb_ = x_;
    yb_ = y_;
    zb_ = z_;
  }

  /// One Jacobi sweep: push every overlapping pair apart by half the overlap.
  void sweep() {
    const std::size_t blocks = (n_ + kBlock - 1) / kBlock;
    block_overlap_.assign(blocks, 0.0);
    block_disp_.assign(blocks, 0.0);
    block_sum_.assign(blocks, 0.0);
    block_count_.assign(blocks, 0);
    const auto& x = x_;
    const auto& y = y_;
    const auto& z = z_;
    const auto& R = R_;
    const auto& lists = lists_;
    const auto& container = container_;
    const double scale = scale_;
    for_blocks(n_, [&](std::size_t blk, std::size_t b, std::size_t e) {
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
        const double mx = px + kMomentum * ux_[i], my = py + kMomentum * uy_[i], mz = pz + kMomentum * uz_[i];
        const Eigen::Vector3d moved = container.confine(Eigen::Vector3d(x[i] + mx, y[i] + my, z[i] + mz), r);
        ux_[i] = moved.x() - x[i];
        uy_[i] = moved.y() - y[i];
        uz_[i] = moved.z() - z[i];
        nx_[i] = moved.x();
        ny_[i] = moved.y();
        nz_[i] = moved.z();
        const double ex = moved.x() - xb_[i], ey = moved.y() - yb_[i], ez = moved.z() - zb_[i];
        disp = std::max(disp, ex * ex + ey * ey + ez * ez);
      }
      block_overlap_[blk] = worst;
      block_disp_[blk] = disp;
      block_sum_[blk] = sum;
      block_count_[blk] = count;
    });
    x_.swap(nx_);
    y_.swap(ny_);
    z_.swap(nz_);
  }

  /// After a sweep: grow, declare the packing jammed, or end, and rebuild the lists when
  /// a sphere may have crossed the skin.
  void schedule(double overlap_tolerance) {
    const std::size_t blocks = block_overlap_.size();
    const double worst = *std::max_element(block_overlap_.begin(), block_overlap_.end()) / (scale_ * r_mean_);
    const double max_disp = std::sqrt(*std::max_element(block_disp_.begin(), block_disp_.end()));
    double overlap_sum = 0.0;
    std::size_t overlap_count = 0;
    for (std::size_t b = 0; b < blocks; ++b) overlap_sum += block_sum_[b], overlap_count += block_count_[b];
    const double mean = overlap_count ? overlap_sum / double(overlap_count) / (scale_ * r_mean_) : 0.0;

    if (scale_ >= 1.0 || jammed_) {
      // Final relaxation; a jammed packing keeps small overlaps, which the final fit removes.
      if (worst < overlap_tolerance || ++stall_ > kFinalSweeps) done_ = true;
    } else if (mean < kGrowPressure && worst < kGrowMaxOverlap) {
      // Pressure-controlled growth: grow while the packing is loose.
      scale_ = std::min(1.0, scale_ * (1.0 + kGrowthPerSweep));
      stall_ = 0;
    } else if (++stall_ > kJamSweeps) {
      jammed_ = true;
      stall_ = 0;
    }
    if (std::getenv("TBMDEM_PACKING_TRACE") && sweeps_ % 50 == 0)
      std::fprintf(stderr, "sweep %zu scale %.5f growth %d worst %.3e mean %.3e n %zu stall %zu\n", sweeps_, scale_,
                   int(jammed_), worst, mean, overlap_count, stall_);
    if (2.0 * max_disp + (scale_ - built_scale_) * 2.0 * r_largest_ > skin_) rebuild();
  }

  const Container& container_;
  std::vector<double> R_, x_, y_, z_;
  std::size_t n_;
  double r_mean_, r_largest_;
  double scale_;
  std::vector<double> nx_, ny_, nz_, xb_, yb_, zb_, ux_, uy_, uz_;
  NeighbourLists lists_;
  double built_scale_ = 0.0, skin_ = 0.0;
  std::size_t sweeps_ = 0, stall_ = 0;
  bool jammed_ = false, done_ = false;
  std::vector<double> block_overlap_, block_disp_, block_sum_;
  std::vector<std::size_t> block_count_;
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

  Seeds seeds = graded ? graded_seeds(container, o, random, solid_target)
                       : uniform_seeds(container, o, random, solid_target, expected);
  PackingRelaxation relaxation(container, std::move(seeds), r_mean, r_largest, o.porosity);
  const std::size_t sweeps = relaxation.relax(o);
  Packing packing = relaxation.fitted();
  double solid_final = 0.0;
  for (const double r : packing.radii) solid_final += 4.0 / 3.0 * kPi * r * r * r;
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
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw InputError("packing file " + path + " is not a regular file (a folder, a device or a pipe): it must be a " +
                     "text file of 'x y z r' lines.");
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
    // A rock specimen or block: centres within a kilometre, spheres of a micrometre to a metre.
    for (int k = 0; k < 3; ++k)
      require_in_range("packing file " + path + " line " + std::to_string(number) + " coordinate (m)", v[k], -1e3, 1e3);
    require_in_range("packing file " + path + " line " + std::to_string(number) + " radius (m)", v[3], 1e-6, 1.0);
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
  if (!(packing.porosity > 0.0))
    throw InputError("packing file " + path + ": its spheres' volume is " + format_number(solid) +
                     " m^3, more than their bounding box's " + format_number(packing.container_volume) +
                     " m^3: they overlap (or coincide), which no packing does.");
  packing.target_porosity = packing.porosity;
  packing.container = "bounding box of " + path;
  return packing;
}

void write_packing(const Packing& packing, const std::string& path) {
  std::ostringstream out;
  out << "# tbmdem packing: " << packing.size() << " spheres, " << packing.container << ", porosity "
      << packing.porosity << "\n# x y z r (m)\n";
  out << std::setprecision(17);
  for (std::size_t i = 0; i < packing.size(); ++i)
    out << packing.centres[i].x() << ' ' << packing.centres[i].y() << ' ' << packing.centres[i].z() << ' '
        << packing.radii[i] << '\n';
  write_file_atomically(path, out.str());
}

}  // namespace tbmdem::dem
