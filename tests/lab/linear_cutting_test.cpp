// The linear cutting test on small coarse scenes (seconds each): the forces, their
// directions and the contact point in the frame of DESIGN.md, the rise with p,
// bonded rock against an unbonded bed.
#include "tbmdem/scenes/linear_cutting.hpp"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "common/small_cutting_scene.hpp"
#include "tbmdem/laws/contact_laws.hpp"
#include "tbmdem/models/units.hpp"

using namespace tbmdem::dem;

namespace {

using tbmdem::test::small_cutter;  // a 100 mm disc, 10 mm tip: a 3 mm-sphere block of a few hundred spheres holds a cut

LabMaterial rock(bool bonded) {
  LabMaterial m;
  if (bonded)
    m.law = make_elastic_brittle_law({76.5e9, 0.19, 33e6, 66e6}, {76.5e9, 0.19, 0.879}, {0.05});  // granite-initial
  else
    m.law = make_frictional_contact_law({76.5e9, 0.19, 0.879}, {0.05});
  m.assembly.radii = {3e-3, 0.1};
  m.local_damping = 0.7;
  return m;
}

LinearCuttingOptions scene(double penetration) {
  LinearCuttingOptions o;
  o.spacing = 0.03;
  o.penetration = penetration;
  o.speed = 10.0;
  o.margins.steady_length = 0.03;
  o.margins.side = 0.02;
  o.margins.below =
      0.03;  // small and fast; a base this close props the cut up (docs/studies/2026-12-12-cut-shortcuts/README.md)
  return o;
}

LinearCuttingResult cut(const LabMaterial& m, const LinearCuttingOptions& o) {
  tbb::task_arena arena(2);
  return run_linear_cutting_test(m, small_cutter(), o, &arena);
}

}  // namespace

// F_N pushes the cutter up, F_R resists the cut, and F_R < F_N (paper Fig. 3, DESIGN.md
// "Frame and units"); the cutter touches the rock ahead of its lowest point and
// between the surface and the cut's depth.
TEST(LinearCutting, ForcesPointAsTheFrameSaysAndTheContactIsAheadOfTheLowestPoint) {
  const LinearCuttingOptions o = scene(0.004);
  const auto r = cut(rock(true), o);
  for (const PassResult* p : {&r.pass1, &r.pass2}) {
    std::printf("F_N %.2f kN, F_R %.2f kN, F_S %.2f kN over %zu steady samples\n", p->normal.mean / 1e3,
                p->rolling.mean / 1e3, p->side.mean / 1e3, p->steady_samples);
    EXPECT_GT(p->steady_samples, 20u);
    EXPECT_GT(p->normal.mean, 0.0);
    EXPECT_GT(p->rolling.mean, 0.0);
    EXPECT_LT(p->rolling.mean, p->normal.mean);
    EXPECT_GE(p->normal.maximum, p->normal.percentile95);
    EXPECT_GE(p->normal.percentile95, p->normal.mean);
    // The mean's error: quarter-chord batches over the steady part, smaller than the spread.
    EXPECT_GE(p->normal.batches, 2u);
    EXPECT_GT(p->normal.standard_error, 0.0);
    EXPECT_LT(p->normal.standard_error, p->normal.standard_deviation);
    EXPECT_GT(p->specific_energy, 0.0);
    EXPECT_GT(p->broken_bonds_tension + p->broken_bonds_shear, 0u);
  }
  double dx = 0.0, z = 0.0, w = 0.0;
  for (const auto& s : r.history)
    if (s.pass == 1 && s.cutter_x >= r.pass1.steady_from && s.cutter_x <= r.pass1.steady_to && s.contacts > 0)
      dx += s.normal * s.contact_dx, z += s.normal * s.contact_z, w += s.normal;
  ASSERT_GT(w, 0.0);
  dx /= w;
  z /= w;
  std::printf("mean contact point: %.2f mm ahead of the lowest point, at z = %.2f mm\n", dx * 1e3, z * 1e3);
  EXPECT_GT(dx, 0.0);                    // ahead: the rock in front is what the cutter breaks
  EXPECT_LT(dx, 0.025);                  // within the contact chord √(2Rp) = 20 mm (plus a sphere)
  EXPECT_LT(z, 0.003);                   // below the top (plus a protruding sphere)
  EXPECT_GT(z, -o.penetration - 0.001);  // not below the tip
}

// Energy balance of the cutter. Its spin is prescribed (ω = v/R about +y), so the power
// it puts into the rock is F_R·v − T_y·ω = (F_R − T_y/R)·v at every step; each force
// sample is the mean over its steps, which advance the cutter v·Δt each, so
// Σ (F_R − T_y/R)·v·Δt·n over a pass's samples is the cutter's work of the pass, to
// rounding. F_R alone misses the spin's share.
TEST(LinearCutting, EquivalentRollingForceTimesTravelIsTheCuttersWork) {
  const LinearCuttingOptions o = scene(0.004);
  const auto r = cut(rock(true), o);
  const double R = 0.5 * small_cutter().diameter;
  const double travel_per_sample = o.speed * r.time_step * double(o.sample_every);
  for (int pass : {1, 2}) {
    double equivalent_work = 0.0, rolling_work = 0.0;
    for (const auto& s : r.history)
      if (s.pass == pass) {
        equivalent_work += (s.rolling - s.spin_torque / R) * travel_per_sample;
        rolling_work += s.rolling * travel_per_sample;
      }
    const PassResult& p = pass == 1 ? r.pass1 : r.pass2;
    std::printf(
        "pass %d: cutter work %.3f J, (F_R - T/R)·x %.3f J, F_R·x %.3f J; steady F_R %.3f kN, "
        "F_R - T/R %.3f kN\n",
        pass, p.cutter_work, equivalent_work, rolling_work, p.rolling.mean / 1e3, p.rolling_equivalent.mean / 1e3);
    ASSERT_GT(p.cutter_work, 0.0);
    EXPECT_NEAR(equivalent_work / p.cutter_work, 1.0, 1e-6) << pass;
    EXPECT_GT(std::abs(rolling_work - p.cutter_work), 1e-3 * p.cutter_work) << "the spin does work too";
  }
}

// Deeper cuts need more force (paper Figs. 17–18). One packing of this small, fast scene
// scatters by ±50 % (seeds 1-4 at p 2 mm: F_N 5.5-14.9 kN; the ratio p 5 / p 2 per packing
// 1.15-2.4), so the rise is taken on three packings' means.
TEST(LinearCutting, MeanForcesRiseWithPenetration) {
  double shallow_fn = 0.0, shallow_fr = 0.0, deep_fn = 0.0, deep_fr = 0.0;
  for (std::uint64_t seed : {1, 2, 3}) {
    LinearCuttingOptions shallow = scene(0.002), deep = scene(0.005);
    shallow.second_pass = deep.second_pass = false;
    shallow.seed = deep.seed = seed;
    const auto a = cut(rock(true), shallow);
    const auto b = cut(rock(true), deep);
    std::printf("seed %llu: p = 2 mm: F_N %.2f F_R %.2f kN; p = 5 mm: F_N %.2f F_R %.2f kN\n",
                static_cast<unsigned long long>(seed), a.pass1.normal.mean / 1e3, a.pass1.rolling.mean / 1e3,
                b.pass1.normal.mean / 1e3, b.pass1.rolling.mean / 1e3);
    shallow_fn += a.pass1.normal.mean, shallow_fr += a.pass1.rolling.mean;
    deep_fn += b.pass1.normal.mean, deep_fr += b.pass1.rolling.mean;
  }
  EXPECT_GT(deep_fn, 1.2 * shallow_fn);
  EXPECT_GT(deep_fr, 1.2 * shallow_fr);
}

// A bed of the same spheres without bonds (sand) is far easier to cut than rock.
TEST(LinearCutting, UnbondedBedNeedsMuchLessForceThanBondedRock) {
  LinearCuttingOptions o = scene(0.004);
  o.second_pass = false;
  const auto bonded = cut(rock(true), o);
  const auto loose = cut(rock(false), o);
  std::printf("bonded F_N %.2f kN, F_R %.2f kN; unbonded F_N %.2f kN, F_R %.2f kN\n", bonded.pass1.normal.mean / 1e3,
              bonded.pass1.rolling.mean / 1e3, loose.pass1.normal.mean / 1e3, loose.pass1.rolling.mean / 1e3);
  EXPECT_EQ(loose.bonds, 0u);
  EXPECT_LT(loose.pass1.normal.mean, 0.3 * bonded.pass1.normal.mean);
  EXPECT_LT(loose.pass1.rolling.mean, 0.3 * bonded.pass1.rolling.mean);
}

// A killed run resumes to bitwise the same result: the cut is stopped
// once in each pass (CuttingCheckpointing::stop_after_step writes the checkpoint
// and returns, as a kill after a checkpoint would leave it), resumed each time from
// the file, and ends with the same engine state, history and statistics as the
// run that was never stopped. Sleeping is on, so resting spheres and pairs resume too.
TEST(LinearCutting, ResumedRunEqualsUninterruptedBitwise) {
  const LinearCuttingOptions o = scene(0.004);
  const auto whole = cut(rock(true), o);
  ASSERT_FALSE(whole.interrupted);
  ASSERT_EQ(whole.checkpoints_written, 0u);

  const auto file =
      std::filesystem::temp_directory_path() / ("tbmdem_cut_resume_" + std::to_string(::getpid()) + ".chk");
  std::filesystem::remove(file);
  LinearCuttingOptions k = o;
  k.checkpoint.file = file;
  k.checkpoint.every_seconds = 1e9;  // only the forced stops write
  k.checkpoint.resume = true;        // no file yet: starts fresh
  k.checkpoint.stop_after_step = whole.pass1.steps / 2;
  const auto first = cut(rock(true), k);
  EXPECT_TRUE(first.interrupted);
  EXPECT_FALSE(first.resumed);
  EXPECT_EQ(first.checkpoints_written, 1u);
  ASSERT_TRUE(std::filesystem::exists(file));

  k.checkpoint.stop_after_step = whole.pass1.steps + whole.pass2.steps / 2;
  const auto second = cut(rock(true), k);
  EXPECT_TRUE(second.resumed);
  EXPECT_TRUE(second.interrupted);
  EXPECT_GT(second.history.size(), first.history.size());

  k.checkpoint.stop_after_step = 0;
  const auto last = cut(rock(true), k);
  std::filesystem::remove(file);
  EXPECT_TRUE(last.resumed);
  EXPECT_FALSE(last.interrupted);
  std::printf("stops at steps %zu and %zu of %zu; state hash %016llx / %016llx\n", whole.pass1.steps / 2,
              whole.pass1.steps + whole.pass2.steps / 2, whole.steps, (unsigned long long)whole.state_hash,
              (unsigned long long)last.state_hash);
  EXPECT_EQ(last.state_hash, whole.state_hash);
  EXPECT_EQ(last.steps, whole.steps);
  // The CPU time travels in the checkpoint: each resumed run counts what ran before it
  // (the last one alone ran half a pass, the second a whole one).
  EXPECT_GT(first.cpu_seconds, 0.0);
  EXPECT_GT(second.cpu_seconds, first.cpu_seconds);
  EXPECT_GT(last.cpu_seconds, second.cpu_seconds);
  ASSERT_EQ(last.broken_bonds.size(), whole.broken_bonds.size());
  for (std::size_t i = 0; i < whole.broken_bonds.size(); ++i) {
    EXPECT_EQ(last.broken_bonds[i].step, whole.broken_bonds[i].step) << "broken bond " << i;
    EXPECT_EQ(last.broken_bonds[i].sphere_a, whole.broken_bonds[i].sphere_a) << "broken bond " << i;
    EXPECT_EQ(last.broken_bonds[i].position, whole.broken_bonds[i].position) << "broken bond " << i;
  }
  ASSERT_EQ(last.history.size(), whole.history.size());
  for (std::size_t i = 0; i < whole.history.size(); ++i) {
    EXPECT_EQ(last.history[i].normal, whole.history[i].normal) << "sample " << i;
    EXPECT_EQ(last.history[i].rolling, whole.history[i].rolling) << "sample " << i;
    EXPECT_EQ(last.history[i].side, whole.history[i].side) << "sample " << i;
  }
  for (auto [a, b] : {std::pair{&last.pass1, &whole.pass1}, std::pair{&last.pass2, &whole.pass2}}) {
    EXPECT_EQ(a->normal.mean, b->normal.mean);
    EXPECT_EQ(a->rolling.mean, b->rolling.mean);
    EXPECT_EQ(a->side.mean, b->side.mean);
    EXPECT_EQ(a->normal.maximum, b->normal.maximum);
    EXPECT_EQ(a->steps, b->steps);
    EXPECT_EQ(a->broken_bonds_tension, b->broken_bonds_tension);
    EXPECT_EQ(a->broken_bonds_shear, b->broken_bonds_shear);
    EXPECT_EQ(a->detached_particles, b->detached_particles);
    EXPECT_EQ(a->excavated_volume, b->excavated_volume);
    EXPECT_EQ(a->cutter_work, b->cutter_work);
  }
}

// A checkpoint of another scene is refused with a sentence, not silently resumed.
TEST(LinearCutting, CheckpointOfAnotherSceneIsRefused) {
  LinearCuttingOptions k = scene(0.004);
  k.second_pass = false;
  const auto file =
      std::filesystem::temp_directory_path() / ("tbmdem_cut_other_" + std::to_string(::getpid()) + ".chk");
  std::filesystem::remove(file);
  k.checkpoint.file = file;
  k.checkpoint.resume = true;
  k.checkpoint.stop_after_step = 200;
  ASSERT_TRUE(cut(rock(true), k).interrupted);
  k.penetration = 0.003;
  try {
    cut(rock(true), k);
    std::filesystem::remove(file);
    FAIL() << "a checkpoint of a 4 mm cut was resumed for a 3 mm cut";
  } catch (const tbmdem::InputError& e) {
    std::filesystem::remove(file);
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find("cut.penetration_m = 0.0040000000000000001 in the checkpoint"), std::string::npos) << what;
  }
}

namespace {
/// Writes the checkpoint of a short single-pass cut of `m` to `file` (stopped at step 200).
LinearCuttingOptions checkpointed_cut(const LabMaterial& m, const std::filesystem::path& file) {
  LinearCuttingOptions k = scene(0.004);
  k.second_pass = false;
  std::filesystem::remove(file);
  k.checkpoint.file = file;
  k.checkpoint.resume = true;
  k.checkpoint.stop_after_step = 200;
  EXPECT_TRUE(cut(m, k).interrupted);
  return k;
}

/// The refusal of resuming `k` with `m`, or "" when it resumed.
std::string refusal(const LabMaterial& m, LinearCuttingOptions k) {
  try {
    cut(m, k);
  } catch (const tbmdem::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

// A checkpoint made with another rock is refused, naming the micro-parameter that
// differs: only the bond strength or only the friction changed is another cut.
TEST(LinearCutting, CheckpointOfAnotherMaterialIsRefusedByName) {
  const auto file = std::filesystem::temp_directory_path() / ("tbmdem_cut_rock_" + std::to_string(::getpid()) + ".chk");
  const LinearCuttingOptions k = checkpointed_cut(rock(true), file);
  LabMaterial weaker = rock(true);
  weaker.law = make_elastic_brittle_law({76.5e9, 0.19, 30e6, 66e6}, {76.5e9, 0.19, 0.879}, {0.05});
  EXPECT_NE(refusal(weaker, k).find("material.tensile_strength_Pa = 33000000 in the checkpoint, 30000000 now"),
            std::string::npos)
      << refusal(weaker, k);
  LabMaterial smoother = rock(true);
  smoother.law = make_elastic_brittle_law({76.5e9, 0.19, 33e6, 66e6}, {76.5e9, 0.19, 0.5}, {0.05});
  EXPECT_NE(refusal(smoother, k).find("material.friction = 0.879"), std::string::npos) << refusal(smoother, k);
  // Another disc (its tip only) and another option (the cutter's friction only).
  auto blunter = small_cutter();
  blunter.tip_width *= 1.1;
  try {
    tbb::task_arena arena(2);
    run_linear_cutting_test(rock(true), blunter, k, &arena);
    ADD_FAILURE() << "a checkpoint of another disc was resumed";
  } catch (const tbmdem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cutter.tip_width_mm"), std::string::npos) << e.what();
  }
  LinearCuttingOptions other = k;
  other.cutter_friction = 0.2;
  EXPECT_NE(refusal(rock(true), other).find("cut.cutter_friction = 0.29999999999999999 in the checkpoint"),
            std::string::npos)
      << refusal(rock(true), other);
  std::filesystem::remove(file);
}

// Every byte of a cut's checkpoint is covered: a flipped bit anywhere (the force
// history and the cut's state at its end included), a byte appended or one cut off is
// refused with a sentence, and the intact file still resumes.
TEST(LinearCutting, DamagedCheckpointIsRefusedWhereverTheDamageIs) {
  const auto file = std::filesystem::temp_directory_path() / ("tbmdem_cut_bits_" + std::to_string(::getpid()) + ".chk");
  const LinearCuttingOptions k = checkpointed_cut(rock(true), file);
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  ASSERT_GT(bytes.size(), 4000u);
  const auto write = [&](const std::string& b) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(b.data(), std::streamsize(b.size()));
  };
  // The last 2,000 bytes (the cut's own state and history) in steps, and the very last byte.
  std::vector<std::size_t> positions;
  for (std::size_t back : {2000u, 1500u, 1000u, 500u, 9u}) positions.push_back(bytes.size() - back);
  positions.push_back(bytes.size() - 1);
  positions.push_back(20);                                                                   // the header
  for (std::size_t quarter : {1u, 2u, 3u}) positions.push_back(bytes.size() * quarter / 4);  // the engine's state
  for (std::size_t at : positions) {
    std::string damaged = bytes;
    damaged[at] = char(damaged[at] ^ 0x10);
    write(damaged);
    const std::string why = refusal(rock(true), k);
    EXPECT_NE(why.find("cannot be resumed"), std::string::npos)
        << "byte " << at << " of " << bytes.size() << ": " << why;
  }
  write(bytes + std::string(140, 'x'));
  EXPECT_NE(refusal(rock(true), k).find("goes on beyond"), std::string::npos) << refusal(rock(true), k);
  write(bytes.substr(0, bytes.size() - 1));
  EXPECT_NE(refusal(rock(true), k).find("truncated"), std::string::npos) << refusal(rock(true), k);
  write(bytes);
  LinearCuttingOptions rest = k;
  rest.checkpoint.stop_after_step = 0;
  EXPECT_EQ(refusal(rock(true), rest), "");
  std::filesystem::remove(file);
}
