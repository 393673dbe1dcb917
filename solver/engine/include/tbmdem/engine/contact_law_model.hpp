#pragma once
// Turns an inlined kernel (contact_kernel.hpp) into a ContactLaw: the pair loop
// lives here once, vectorized, for every law.
//
// Every entry point that runs a kernel is [[gnu::flatten]]: all it calls is inlined,
// whatever file instantiates it. GCC fuses a·b + c into one multiply-add where it sees
// both after inlining, so a kernel inlined in part (how far depends on the rest of the
// file it is compiled in) rounds otherwise: the same respond(), its source unchanged,
// had 10 fused operations compiled beside every law and 26 in its own law's file, and
// every pinned result (tests/golden) moved. Flattened, a law's results depend on its
// source only.

#include <algorithm>
#include <string>
#include <utility>

#include "tbmdem/engine/contact_law.hpp"
#include "tbmdem/engine/pair_geometry.hpp"
#include "tbmdem/engine/pair_list.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

template <class Kernel>
class ContactLawModel final : public ContactLaw {
 public:
  ContactLawModel(std::string name, Kernel kernel) : name_(std::move(name)), kernel_(std::move(kernel)) {}

  std::string name() const override { return name_; }
  void validate(const std::string& prefix) const override { kernel_.validate(prefix); }
  RunIdentity identity() const override {
    RunIdentity id;
    id.add("law", name_);
    kernel_.describe(id);
    return id;
  }
  bool can_bond() const override { return Kernel::kCanBond; }
  bool carries_moments() const override { return Kernel::kCarriesMoment; }
  PairStiffness stiffness(double r, double length, bool bonded) const override {
    return kernel_.stiffness(r, length, bonded);
  }
  double damping_ratio() const override { return kernel_.damping.ratio; }
  const Kernel& kernel() const { return kernel_; }

  /// The step runs the one force pass whether or not the energy is measured (two
  /// instantiations could round differently, and where a run() call ends would
  /// change the trajectory); the stored energy is then summed from the new state.
  PassSums particle_pairs(const ParticleArrays& particles, PairList& pairs, std::size_t begin, std::size_t end,
                          const StepContext& context) const override {
    PassSums sums = pass(particles, pairs, begin, end, context.dt);
    if (context.measure_energy) sums.elastic_energy = stored_energy(particles, pairs, begin, end);
    return sums;
  }

  [[gnu::flatten]] PairResponse respond(const PairInput& in, bool bonded, double rest_length, double ut[3],
                                        double rotation[4], double dt) const override {
    const PairConstants k = kernel_.constants(in.contact_radius, in.radius_sum, rest_length, bonded, in.mass_eff);
    PairResponse r;
    kernel_.template respond<true>(in, k, bonded ? 1 : 0, rest_length, ut[0], ut[1], ut[2], rotation[0], rotation[1],
                                   rotation[2], rotation[3], dt, r);
    return r;
  }

  /// Elastic energy stored in pairs [begin, end) in their present state, J.
  [[gnu::flatten]] double stored_energy(const ParticleArrays& particles, const PairList& pairs, std::size_t begin,
                                        std::size_t end) const override {
    const ParticleView pv(particles);
    const bool moments = Kernel::kCarriesMoment;
    double energy = 0.0;
    for (std::size_t p = begin; p < end; ++p) {
      const PairInput in = sphere_pair_input(pv, pairs.i[p], pairs.j[p]);
      energy += kernel_.stored_energy(in, pairs.stiffness[p], pairs.bonded[p], pairs.rest_length[p], pairs.utx[p],
                                      pairs.uty[p], pairs.utz[p], moments ? pairs.twist[p] : 0.0,
                                      moments ? pairs.bendx[p] : 0.0, moments ? pairs.bendy[p] : 0.0,
                                      moments ? pairs.bendz[p] : 0.0);
    }
    return energy;
  }

  [[gnu::flatten]] void update_constants(const ParticleArrays& particles, PairList& pairs, std::size_t begin,
                                         std::size_t end) const override {
    const auto& r = particles.radius;
    const auto& m = particles.mass;
    for (std::size_t p = begin; p < end; ++p) {
      const std::uint32_t i = pairs.i[p], j = pairs.j[p];
      const PairConstants k = kernel_.constants(std::min(r[i], r[j]), r[i] + r[j], pairs.rest_length[p],
                                                pairs.bonded[p] != 0, m[i] * m[j] / (m[i] + m[j]));
      pairs.stiffness[p] = k.normal_stiffness;
      pairs.damping[p] = k.damping_coefficient;
    }
  }

  /// Per-thread scratch for one block of pairs' geometry (96 KiB, stays in L2).
  struct GeometryScratch {
    alignas(64) double nx[kPairBlock], ny[kPairBlock], nz[kPairBlock];
    alignas(64) double distance[kPairBlock], radius_sum[kPairBlock], contact_radius[kPairBlock];
    alignas(64) double rvx[kPairBlock], rvy[kPairBlock], rvz[kPairBlock];
    alignas(64) double rwx[kPairBlock], rwy[kPairBlock], rwz[kPairBlock];  // laws with moments only

    /// Gathers the geometry of the n pairs (I[q], J[q]) into the scratch (indexed loads).
    [[gnu::always_inline]] void gather(const ParticleView& pv, const std::uint32_t* __restrict I,
                                       const std::uint32_t* __restrict J, std::size_t n) {
#pragma omp simd
      for (std::size_t q = 0; q < n; ++q) {
        const PairInput in = sphere_pair_input(pv, I[q], J[q]);
        nx[q] = in.nx;
        ny[q] = in.ny;
        nz[q] = in.nz;
        distance[q] = in.distance;
        radius_sum[q] = in.radius_sum;
        contact_radius[q] = in.contact_radius;
        rvx[q] = in.rvx;
        rvy[q] = in.rvy;
        rvz[q] = in.rvz;
        if constexpr (Kernel::kCarriesMoment) {
          rwx[q] = in.rwx;
          rwy[q] = in.rwy;
          rwz[q] = in.rwz;
        }
      }
    }
    /// Pair q's geometry as the kernel reads it (its effective mass only the constants use).
    [[gnu::always_inline]] PairInput input(std::size_t q) const {
      PairInput in;
      in.nx = nx[q];
      in.ny = ny[q];
      in.nz = nz[q];
      in.distance = distance[q];
      in.radius_sum = radius_sum[q];
      in.contact_radius = contact_radius[q];
      in.rvx = rvx[q];
      in.rvy = rvy[q];
      in.rvz = rvz[q];
      in.mass_eff = 0.0;
      in.rwx = Kernel::kCarriesMoment ? rwx[q] : 0.0;
      in.rwy = Kernel::kCarriesMoment ? rwy[q] : 0.0;
      in.rwz = Kernel::kCarriesMoment ? rwz[q] : 0.0;
      return in;
    }
  };

 private:
  /// The force pass over pairs [begin, end), block by block. Two loops per block: the
  /// first gathers each pair's geometry into contiguous scratch (indexed loads), the
  /// second runs the law on contiguous data only. Splitting keeps each loop's working set
  /// in registers, so both vectorize well.
  [[gnu::flatten]] PassSums pass(const ParticleArrays& particles, PairList& pairs, std::size_t begin, std::size_t end,
                                 double dt) const {
    const ParticleView pv(particles);
    const std::uint8_t* __restrict bonded = pairs.bonded.data();
    std::uint8_t* __restrict fresh = pairs.fresh.data();
    const double* __restrict rest = pairs.rest_length.data();
    const double* __restrict stiffness = pairs.stiffness.data();
    const double* __restrict damping_coefficient = pairs.damping.data();
    double* __restrict ux = pairs.utx.data();
    double* __restrict uy = pairs.uty.data();
    double* __restrict uz = pairs.utz.data();
    double* __restrict fx = pairs.fx.data();
    double* __restrict fy = pairs.fy.data();
    double* __restrict fz = pairs.fz.data();
    double* __restrict sx = pairs.sx.data();
    double* __restrict sy = pairs.sy.data();
    double* __restrict sz = pairs.sz.data();
    // Rotation state and moments: only laws that carry moments have them.
    constexpr bool kMoments = Kernel::kCarriesMoment;
    double* __restrict twist = kMoments ? pairs.twist.data() : nullptr;
    double* __restrict bx = kMoments ? pairs.bendx.data() : nullptr;
    double* __restrict by = kMoments ? pairs.bendy.data() : nullptr;
    double* __restrict bz = kMoments ? pairs.bendz.data() : nullptr;
    double* __restrict mx = kMoments ? pairs.mx.data() : nullptr;
    double* __restrict my = kMoments ? pairs.my.data() : nullptr;
    double* __restrict mz = kMoments ? pairs.mz.data() : nullptr;
    std::uint8_t* __restrict broke = pairs.broke.data();
    const Kernel kernel = kernel_;
    PassSums sums;
    thread_local GeometryScratch g;
    const std::size_t count = end - begin;
    for (std::size_t base = 0; base < count; base += kPairBlock) {
      const std::size_t n = std::min(kPairBlock, count - base);
      const std::size_t first = begin + base;
      g.gather(pv, pairs.i.data() + first, pairs.j.data() + first, n);
      double damping = 0.0, slip = 0.0, breaks = 0.0, interacting = 0.0;  // counts in doubles: see PassSums::add
#pragma omp simd reduction(+ : damping, slip, breaks, interacting)
      for (std::size_t q = 0; q < n; ++q) {
        const std::size_t p = first + q;
        const PairInput in = g.input(q);
        double u0 = ux[p], u1 = uy[p], u2 = uz[p];
        double t0 = kMoments ? twist[p] : 0.0, b0 = kMoments ? bx[p] : 0.0;
        double b1 = kMoments ? by[p] : 0.0, b2 = kMoments ? bz[p] : 0.0;
        PairResponse r;
        const PairConstants k{stiffness[p], damping_coefficient[p]};
        // A bond created at these positions has no tangential increment yet.
        const double increment_dt = fresh[p] ? 0.0 : dt;
        fresh[p] = 0;
        kernel.template respond<false>(in, k, bonded[p], rest[p], u0, u1, u2, t0, b0, b1, b2, increment_dt, r);
        ux[p] = u0;
        uy[p] = u1;
        uz[p] = u2;
        if constexpr (kMoments) {
          twist[p] = t0;
          bx[p] = b0;
          by[p] = b1;
          bz[p] = b2;
          mx[p] = r.mx;
          my[p] = r.my;
          mz[p] = r.mz;
        }
        fx[p] = r.fx;
        fy[p] = r.fy;
        fz[p] = r.fz;
        // torque on i = a_i n × F_t = r_i·S, on j = r_j·S, with S = d/(r_i+r_j)·(n × F_t)
        const double lever = in.distance / in.radius_sum;
        sx[p] = lever * (in.ny * r.ftz - in.nz * r.fty);
        sy[p] = lever * (in.nz * r.ftx - in.nx * r.ftz);
        sz[p] = lever * (in.nx * r.fty - in.ny * r.ftx);
        broke[p] = r.broke;
        damping += r.damping_power * dt;
        slip += r.slip_energy;
        breaks += r.broke != 0 ? 1.0 : 0.0;
        interacting += (bonded[p] != 0 || in.distance < in.radius_sum) ? 1.0 : 0.0;
      }
      sums.add(damping, slip, breaks, interacting);
    }
    return sums;
  }

  std::string name_;
  Kernel kernel_;
};

}  // namespace tbmdem::dem
