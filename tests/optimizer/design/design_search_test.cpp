// The design search on the CFM objective: the NLopt optimum against a fine
// brute-force search of the same constrained problem, the constraints, refusals.
#include "tbmdem/design/design_search.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "models/model_fixtures.hpp"
#include "tbmdem/design/objective.hpp"
#include "tbmdem/models/units.hpp"

using namespace tbmdem::design;
namespace units = tbmdem::models::units;
namespace fixtures = tbmdem::models::testing;

namespace {

DesignInputs paper_inputs() {
  DesignInputs in;
  in.rock = fixtures::granite();
  in.cutter = fixtures::cutter_17in();
  return in;
}

DesignProblem paper_problem(DesignGoal goal = DesignGoal::MinimumSpecificEnergy) {
  DesignProblem p;
  p.machine = fixtures::machine_8m();
  p.cutter = fixtures::cutter_17in();
  p.goal = goal;
  return p;
}

struct BruteForce {
  DesignPoint best;
  double spacing_step, penetration_step;
};

/// Every point of a fine grid over the bounds; the best feasible one.
BruteForce brute_force(const DesignProblem& problem, const DesignInputs& inputs, int ns, int np) {
  const DesignBounds& b = problem.bounds;
  BruteForce r{{}, (b.spacing_max - b.spacing_min) / (ns - 1), (b.penetration_max - b.penetration_min) / (np - 1)};
  bool found = false;
  for (int i = 0; i < ns; ++i)
    for (int k = 0; k < np; ++k) {
      const DesignCase c{b.spacing_min + i * r.spacing_step, b.penetration_min + k * r.penetration_step};
      const DesignPoint d = assess(problem, cfm_evaluation(inputs, c));
      if (d.feasible() && (!found || d.objective < r.best.objective)) r.best = d, found = true;
    }
  EXPECT_TRUE(found);
  return r;
}

void expect_matches_brute_force(const DesignProblem& problem, double load_scale = 1.0, bool same_place = true) {
  const DesignInputs inputs = paper_inputs();
  DesignProblem pr = problem;
  pr.cutter.rated_load *= load_scale;
  const Objective cfm(inputs, Fidelity::cfm());
  const StageReport r = global_search(pr, cfm);
  ASSERT_TRUE(r.best);
  const BruteForce bf = brute_force(pr, inputs, 171, 81);  // 1 mm and 0.1 mm steps
  const DesignCase& o = r.best->evaluation.at;
  std::printf("optimizer S %.3f mm p %.4f mm obj %.6g (%d evaluations); grid S %.3f mm p %.4f mm obj %.6g\n",
              units::to_mm(o.spacing), units::to_mm(o.penetration), r.best->objective, r.evaluations,
              units::to_mm(bf.best.evaluation.at.spacing), units::to_mm(bf.best.evaluation.at.penetration),
              bf.best.objective);
  if (same_place) {
    EXPECT_NEAR(o.spacing, bf.best.evaluation.at.spacing, bf.spacing_step);
    EXPECT_NEAR(o.penetration, bf.best.evaluation.at.penetration, bf.penetration_step);
  }
  // The continuous optimum is at least as good as the best grid point.
  EXPECT_LE(r.best->objective, bf.best.objective + 1e-9 * std::abs(bf.best.objective));
  EXPECT_TRUE(r.best->feasible());
  for (const auto& c : r.best->sizing.limits) EXPECT_TRUE(c.satisfied()) << tbmdem::models::sizing_limit_key(c.limit);
  EXPECT_LE(r.best->evaluation.normal, pr.cutter.rated_load * (1.0 + 1e-9));
}

}  // namespace

// The paper's case: the CFM's SE falls with S and p, so the optimum is where the
// cutter's rated load stops it; NLopt finds it to within one step of a 1 mm x 0.1 mm grid.
TEST(DesignSearch, MinimumSpecificEnergyMatchesAFineBruteForceSearch) { expect_matches_brute_force(paper_problem()); }

TEST(DesignSearch, MaximumPenetrationRateMatchesAFineBruteForceSearch) {
  expect_matches_brute_force(paper_problem(DesignGoal::MaximumPenetrationRate));
}

// A weaker bearing moves the optimum but never past the rating.
TEST(DesignSearch, AnOptimumNeverExceedsTheCutterRating) {
  for (double scale : {0.75, 0.9, 1.2}) expect_matches_brute_force(paper_problem(), scale);
}

// A thrust limit 10 % below the thrust of the free optimum binds: the new optimum
// sits on that nonlinear constraint, and matches the brute-force search.
TEST(DesignSearch, TheMachineThrustIsANonlinearConstraint) {
  {  // max-pr: with the minimum-SE goal the rating already binds at the smallest thrust
    DesignProblem p = paper_problem(DesignGoal::MaximumPenetrationRate);
    const Objective cfm(paper_inputs(), Fidelity::cfm());
    p.machine.max_thrust = 0.9 * global_search(p, cfm).best->sizing.thrust;
    const StageReport r = global_search(p, cfm);
    ASSERT_TRUE(r.best);
    const double thrust_ratio = r.best->sizing.check(tbmdem::models::SizingLimit::Thrust).ratio();
    EXPECT_LE(thrust_ratio, 1.0);
    EXPECT_GT(thrust_ratio, 0.97);  // active: the optimum presses against it
    // N_c steps with S, so the thrust-feasible set comes in slivers a 1 mm grid can
    // miss: the optimizer must do at least as well as the grid, not land beside it.
    expect_matches_brute_force(p, 1.0, false);
  }
}

TEST(DesignSearch, InfeasibleBoundsGiveOneSentenceNamingTheLimit) {
  DesignProblem p = paper_problem();
  p.cutter.rated_load = units::from_kN(80.0);  // below F_N anywhere in the box
  const Objective cfm(paper_inputs(), Fidelity::cfm());
  const std::string message = fixtures::input_error([&] { global_search(p, cfm); });
  EXPECT_TRUE(fixtures::one_sentence(message)) << message;
  EXPECT_NE(message.find("no spacing in [30, 200] mm and penetration in [4, 12] mm"), std::string::npos) << message;
  EXPECT_NE(message.find("cutter_load"), std::string::npos) << message;
}

TEST(DesignSearch, BadBoundsAreRefused) {
  DesignProblem p = paper_problem();
  const Objective cfm(paper_inputs(), Fidelity::cfm());
  p.bounds.spacing_min = 0.1, p.bounds.spacing_max = 0.05;
  EXPECT_NE(fixtures::input_error([&] { global_search(p, cfm); }).find("spacing bounds"), std::string::npos);
  p = paper_problem();
  p.bounds.penetration_max = 0.09;  // beyond R/4 = 54 mm
  EXPECT_NE(fixtures::input_error([&] { global_search(p, cfm); }).find("penetration bound"), std::string::npos);
  p = paper_problem();
  p.bounds.spacing_min = 0.010;  // narrower than the 19 mm tip
  EXPECT_NE(fixtures::input_error([&] { global_search(p, cfm); }).find("spacing bound"), std::string::npos);
}

// The local stage (here on the CFM, run through the batch layer) starts from an
// infeasible corner and returns only a feasible point.
TEST(DesignSearch, TheLocalStageReturnsOnlyFeasiblePoints) {
  const DesignProblem p = paper_problem();
  const Objective cfm(paper_inputs(), Fidelity::cfm());
  LocalSearchOptions o;
  o.start = {0.2, 0.012};
  o.spacing_step = 0.02, o.penetration_step = 0.002, o.max_evaluations = 40;
  const StageReport r = local_search(p, cfm, nullptr, local_runner(1), o);
  ASSERT_TRUE(r.best);
  EXPECT_TRUE(r.best->feasible());
  EXPECT_FALSE(r.evaluated.front().feasible());  // the start violated the rating
  EXPECT_EQ(r.simulations, 0u);
  // The stencil at the upper corner: x0, S − ΔS, p − Δp (the + steps clamp onto x0).
  EXPECT_EQ(local_stencil(p.bounds, o).size(), 3u);
}

TEST(DesignObjective, TheKeyChangesWithEveryInputAndNotOtherwise) {
  DesignInputs in = paper_inputs();
  in.material.name = "m";
  const Objective a(in, Fidelity::cfm());
  const CanonicalCase c1 = a.canonical({0.08, 0.006});
  EXPECT_EQ(c1.key, a.canonical({0.08, 0.006}).key);
  EXPECT_EQ(c1.key.size(), 16u);
  EXPECT_NE(c1.key, a.canonical({0.08, 0.0061}).key);
  DesignInputs in2 = in;
  in2.rock.ucs *= 1.01;
  EXPECT_NE(c1.key, Objective(in2, Fidelity::cfm()).canonical({0.08, 0.006}).key);
  DesignInputs in3 = in;
  in3.csm.psi = 0.1;
  EXPECT_NE(c1.key, Objective(in3, Fidelity::cfm()).canonical({0.08, 0.006}).key);
  EXPECT_NE(c1.input_json.find(code_version()), std::string::npos);
}

TEST(DesignObjective, FidelityNamesAreParsedOrRefused) {
  EXPECT_EQ(parse_fidelity("cfm").key(), "cfm");
  EXPECT_EQ(parse_fidelity("dem-paper").key(), "dem-paper");
  EXPECT_EQ(parse_fidelity("dem", "fine").key(), "dem-fine");
  const std::string m = fixtures::input_error([] { parse_fidelity("dem-huge"); });
  EXPECT_NE(m.find("--fidelity = dem-huge"), std::string::npos) << m;
  EXPECT_NE(fixtures::input_error([] { parse_fidelity("fem"); }).find("cfm, dem"), std::string::npos);
}

TEST(DesignBatch, ThreadsAreSharedWithoutOversubscription) {
  EXPECT_EQ(batch_shape(1, 2).concurrent, 1);
  EXPECT_EQ(batch_shape(1, 2).threads_per_case, 2);
  EXPECT_EQ(batch_shape(5, 2).concurrent, 2);
  EXPECT_EQ(batch_shape(5, 2).threads_per_case, 1);
  EXPECT_EQ(batch_shape(2, 8).threads_per_case, 4);
  EXPECT_EQ(batch_shape(3, 8).concurrent * batch_shape(3, 8).threads_per_case, 6);
}

// COBYLA steps in mm and the stencil in m reach the same point up to round-off; the
// search evaluates both at one snapped point, so the cut is not run twice.
TEST(DesignSearch, PointsThatDifferByRoundOffAreOnePoint) {
  const double s_mm = 187.44209739343341, p_mm = 4.0;
  const DesignCase from_metres{s_mm / 1000.0 - 0.020, p_mm / 1000.0 + 0.002};
  const DesignCase from_mm{(s_mm - 20.0) / 1000.0, (p_mm + 2.0) / 1000.0};
  ASSERT_NE(from_metres.spacing, from_mm.spacing);  // they do differ before snapping
  const DesignCase a = snap_to_resolution(from_metres), b = snap_to_resolution(from_mm);
  EXPECT_EQ(a.spacing, b.spacing);
  EXPECT_EQ(a.penetration, b.penetration);
  EXPECT_NEAR(a.spacing, from_mm.spacing, kDesignResolution);
}
