#include "tbmdem/design/design_search.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlopt.hpp>

#include "tbmdem/models/cutting_geometry.hpp"
#include "tbmdem/models/units.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::design {

namespace units = models::units;

namespace {
/// demand/capacity − 1 given to every limit of a point the machine cannot be sized on.
constexpr double kInvalidPointViolation = 1.0;
}  // namespace

std::string design_goal_key(DesignGoal goal) { return goal == DesignGoal::MinimumSpecificEnergy ? "min-se" : "max-pr"; }

DesignGoal parse_design_goal(const std::string& text, const std::string& label) {
  if (text == "min-se") return DesignGoal::MinimumSpecificEnergy;
  if (text == "max-pr") return DesignGoal::MaximumPenetrationRate;
  throw InputError(label + " = " + text + " is not allowed: it must be min-se or max-pr.");
}

DesignCase snap_to_resolution(const DesignCase& c) {
  auto snap = [](double v) { return std::round(v / kDesignResolution) * kDesignResolution; };
  return {snap(c.spacing), snap(c.penetration)};
}

void DesignBounds::validate(const models::DiscCutter& cutter) const {
  auto corner = [&](double s, double p) {
    models::CuttingGeometry g;
    g.spacing = s;
    g.penetration = p;
    g.validate(cutter, "spacing bound [mm]", "penetration bound [mm]");
  };
  corner(spacing_min, penetration_min);
  corner(spacing_max, penetration_max);
  if (!(spacing_min < spacing_max))
    throw InputError("spacing bounds [" + format_number(units::to_mm(spacing_min)) + ", " +
                     format_number(units::to_mm(spacing_max)) +
                     "] mm are not allowed: the minimum must be below the maximum.");
  if (!(penetration_min < penetration_max))
    throw InputError("penetration bounds [" + format_number(units::to_mm(penetration_min)) + ", " +
                     format_number(units::to_mm(penetration_max)) +
                     "] mm are not allowed: the minimum must be below the maximum.");
}

DesignPoint assess(const DesignProblem& problem, const Evaluation& e) {
  models::CuttingGeometry g;
  g.spacing = e.at.spacing;
  g.penetration = e.at.penetration;
  models::CutterLoads loads;
  loads.normal = e.normal;
  loads.rolling = e.rolling;
  loads.side = e.side;
  DesignPoint d;
  d.evaluation = e;
  try {
    loads.validate("normal force F_N", "rolling force F_R", "side force F_S");
  } catch (const InputError& error) {
    // Noisy DEM means can leave the physical range; the point is infeasible, not an error.
    d.invalid = error.what();
    d.objective = e.specific_energy;
    d.worst_constraint = kInvalidPointViolation;
    return d;
  }
  d.sizing = models::size_tbm(problem.machine, problem.cutter, g, loads, problem.layout);
  d.objective = problem.goal == DesignGoal::MinimumSpecificEnergy ? e.specific_energy : -d.sizing.penetration_rate;
  d.worst_constraint = -1.0;
  for (const auto& c : d.sizing.limits) d.worst_constraint = std::max(d.worst_constraint, c.ratio() - 1.0);
  return d;
}

namespace {

/// Objective in report units for NLopt's tolerances: kWh/m³, or −m/h.
double scaled_objective(const DesignProblem& problem, const DesignPoint& d) {
  return problem.goal == DesignGoal::MinimumSpecificEnergy ? units::to_kWh_per_m3(d.objective)
                                                           : units::to_m_per_h(d.objective);
}

std::string nlopt_result_text(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "stop value reached";
    case nlopt::FTOL_REACHED:
      return "objective tolerance reached";
    case nlopt::XTOL_REACHED:
      return "step tolerance reached";
    case nlopt::MAXEVAL_REACHED:
      return "evaluation budget used";
    case nlopt::MAXTIME_REACHED:
      return "time budget used";
    default:
      return "stopped (code " + std::to_string(int(r)) + ")";
  }
}

std::string limit_sentence(const models::LimitCheck& c) {
  struct U {
    const char* unit;
    double (*f)(double);
  };
  U u{"", units::identity};
  switch (c.limit) {
    case models::SizingLimit::CutterLoad:
    case models::SizingLimit::Thrust:
      u = {"kN", units::to_kN};
      break;
    case models::SizingLimit::Torque:
      u = {"kN·m", units::to_kNm};
      break;
    case models::SizingLimit::InstalledPower:
      u = {"kW", units::to_kW};
      break;
    case models::SizingLimit::RimSpeed:
      u = {"m/min", units::to_m_per_min};
      break;
    case models::SizingLimit::MachineSpeed:
      u = {"rpm", units::to_rpm};
      break;
  }
  return std::string(models::sizing_limit_key(c.limit)) + " (" + format_number(std::round(u.f(c.demand) * 10) / 10) +
         " " + u.unit + " against " + format_number(std::round(u.f(c.capacity) * 10) / 10) + " " + u.unit + ")";
}

std::size_t sizing_limit_count(const DesignProblem& problem) {
  // The number of limits the sizing checks (one constraint each), at the widest
  // spacing (the fewest tracks: make_cutterhead_layout refuses too few).
  models::CuttingGeometry g;
  g.spacing = problem.bounds.spacing_max;
  g.penetration = problem.bounds.penetration_min;
  models::CutterLoads l{1e3, 1e3, 0.0};
  return models::size_tbm(problem.machine, problem.cutter, g, l, problem.layout).limits.size();
}

/// NLopt's view of the problem: x = (S, p) in mm; evaluations memoised by x, so the
/// objective and the constraints at one x cost one evaluation.
class SearchSpace {
 public:
  using Evaluate = std::function<Evaluation(const DesignCase&)>;
  /// `snap`: evaluate at (S, p) rounded to kDesignResolution (the expensive local
  /// stage); the cheap global stage evaluates exactly where NLopt asks, which its
  /// convergence onto a constraint needs.
  SearchSpace(const DesignProblem& problem, Evaluate evaluate, bool snap)
      : problem_(problem), evaluate_(std::move(evaluate)), snap_(snap) {}

  const DesignPoint& at(const DesignCase& requested) {
    const DesignCase c = snap_ ? snap_to_resolution(requested) : requested;
    const auto key = std::make_pair(c.spacing, c.penetration);
    auto it = memo_.find(key);
    if (it == memo_.end()) {
      it = memo_.emplace(key, assess(problem_, evaluate_(c))).first;
      order_.push_back(it->second);
    }
    return it->second;
  }
  void add(const DesignPoint& d) {
    const auto key = std::make_pair(d.evaluation.at.spacing, d.evaluation.at.penetration);
    if (memo_.emplace(key, d).second) order_.push_back(d);
  }
  const DesignPoint& at_mm(const double* x) { return at({units::from_mm(x[0]), units::from_mm(x[1])}); }

  void attach(nlopt::opt& opt) {
    const DesignBounds& b = problem_.bounds;
    opt.set_lower_bounds(std::vector<double>{units::to_mm(b.spacing_min), units::to_mm(b.penetration_min)});
    opt.set_upper_bounds(std::vector<double>{units::to_mm(b.spacing_max), units::to_mm(b.penetration_max)});
    opt.set_min_objective(
        [](unsigned, const double* x, double*, void* data) {
          auto* self = static_cast<SearchSpace*>(data);
          ++self->calls_;
          return scaled_objective(self->problem_, self->at_mm(x));
        },
        this);
    const std::size_t m = sizing_limit_count(problem_);
    opt.add_inequality_mconstraint(
        [](unsigned count, double* result, unsigned, const double* x, double*, void* data) {
          const DesignPoint& d = static_cast<SearchSpace*>(data)->at_mm(x);
          for (unsigned i = 0; i < count; ++i)
            result[i] = d.invalid.empty() ? d.sizing.limits.at(i).ratio() - 1.0 : kInvalidPointViolation;
        },
        this, std::vector<double>(m, 0.0));
  }

  int calls() const { return calls_; }
  const std::vector<DesignPoint>& evaluated() const { return order_; }
  std::optional<DesignPoint> best_feasible() const {
    std::optional<DesignPoint> best;
    for (const auto& d : order_)
      if (d.feasible() && (!best || d.objective < best->objective)) best = d;
    return best;
  }
  const DesignPoint* least_violating() const {
    const DesignPoint* w = nullptr;
    for (const auto& d : order_)
      if (!w || d.worst_constraint < w->worst_constraint) w = &d;
    return w;
  }

 private:
  const DesignProblem& problem_;
  Evaluate evaluate_;
  std::map<std::pair<double, double>, DesignPoint> memo_;
  std::vector<DesignPoint> order_;
  bool snap_ = false;
  int calls_ = 0;
};

nlopt::result run(nlopt::opt& opt, std::vector<double>& x) {
  double f = 0.0;
  try {
    return opt.optimize(x, f);
  } catch (const nlopt::roundoff_limited&) {
    return nlopt::ROUNDOFF_LIMITED;  // the best point so far stands
  }
}

}  // namespace

StageReport global_search(const DesignProblem& problem, const Objective& cheap, const GlobalSearchOptions& options) {
  problem.bounds.validate(problem.cutter);
  problem.machine.validate("machine");
  require_in_range("direct evaluations", options.direct_evaluations, 10, 1000000);
  require_in_range("polish evaluations", options.polish_evaluations, 0, 1000000);
  (void)sizing_limit_count(problem);  // refuses a layout the bounds cannot hold, before any search
  SearchSpace space(
      problem, [&](const DesignCase& c) { return cheap.evaluate(c); }, false);

  nlopt::opt direct(nlopt::GN_ORIG_DIRECT, 2);
  space.attach(direct);
  direct.set_maxeval(options.direct_evaluations);
  const DesignBounds& b = problem.bounds;
  std::vector<double> x{units::to_mm(0.5 * (b.spacing_min + b.spacing_max)),
                        units::to_mm(0.5 * (b.penetration_min + b.penetration_max))};
  nlopt::result r = run(direct, x);

  StageReport report;
  report.fidelity = cheap.fidelity().key();
  report.algorithm = "GN_ORIG_DIRECT";
  std::optional<DesignPoint> best = space.best_feasible();
  if (best && options.polish_evaluations > 0) {
    nlopt::opt polish(nlopt::LN_COBYLA, 2);
    space.attach(polish);
    polish.set_maxeval(options.polish_evaluations);
    polish.set_xtol_rel(options.polish_tolerance);
    polish.set_initial_step(std::vector<double>{units::to_mm(b.spacing_max - b.spacing_min) / 20.0,
                                                units::to_mm(b.penetration_max - b.penetration_min) / 20.0});
    x = {units::to_mm(best->evaluation.at.spacing), units::to_mm(best->evaluation.at.penetration)};
    r = run(polish, x);
    report.algorithm += " + LN_COBYLA";
  }
  report.evaluations = space.calls();
  report.stop_reason = nlopt_result_text(r);
  report.best = space.best_feasible();
  report.evaluated = space.evaluated();
  if (!report.best) {
    const DesignPoint* w = space.least_violating();
    const auto& worst = *std::max_element(w->sizing.limits.begin(), w->sizing.limits.end(),
                                          [](const auto& a, const auto& c) { return a.ratio() < c.ratio(); });
    throw InputError("no spacing in [" + format_number(units::to_mm(b.spacing_min)) + ", " +
                     format_number(units::to_mm(b.spacing_max)) + "] mm and penetration in [" +
                     format_number(units::to_mm(b.penetration_min)) + ", " +
                     format_number(units::to_mm(b.penetration_max)) +
                     "] mm meets the cutter's and the machine's limits: the least violating point found, S = " +
                     format_number(std::round(units::to_mm(w->evaluation.at.spacing) * 100) / 100) +
                     " mm, p = " + format_number(std::round(units::to_mm(w->evaluation.at.penetration) * 100) / 100) +
                     " mm, still exceeds the " + limit_sentence(worst) + ".");
  }
  return report;
}

std::vector<DesignCase> local_stencil(const DesignBounds& b, const LocalSearchOptions& o) {
  std::vector<DesignCase> cases;
  auto add = [&](double s, double p) {
    const DesignCase c = snap_to_resolution(
        {std::clamp(s, b.spacing_min, b.spacing_max), std::clamp(p, b.penetration_min, b.penetration_max)});
    // Points closer than 1 % of a step to one already there (a bound reached by
    // round-off) are the same point.
    for (const auto& d : cases)
      if (std::abs(d.spacing - c.spacing) <= 0.01 * o.spacing_step &&
          std::abs(d.penetration - c.penetration) <= 0.01 * o.penetration_step)
        return;
    cases.push_back(c);
  };
  const DesignCase x0 = o.start;
  add(x0.spacing, x0.penetration);
  add(x0.spacing + o.spacing_step, x0.penetration);
  add(x0.spacing, x0.penetration + o.penetration_step);
  add(x0.spacing - o.spacing_step, x0.penetration);
  add(x0.spacing, x0.penetration - o.penetration_step);
  return cases;
}

StageReport local_search(const DesignProblem& problem, const Objective& objective, const EvaluationCache* cache,
                         const CaseRunner& runner, const LocalSearchOptions& options) {
  problem.bounds.validate(problem.cutter);
  require_in_range("local evaluations", options.max_evaluations, 0, 10000);
  require_positive("local spacing step (m)", options.spacing_step);
  require_positive("local penetration step (m)", options.penetration_step);
  const std::size_t simulations_before = objective.simulations();
  SearchSpace space(
      problem,
      [&](const DesignCase& c) {
        const DesignCase one[] = {c};
        return evaluate_cases(objective, one, cache, runner).front();
      },
      true);
  StageReport report;
  report.fidelity = objective.fidelity().key();
  report.algorithm = "LN_COBYLA";
  if (options.prefetch_stencil) {
    const std::vector<DesignCase> stencil = local_stencil(problem.bounds, options);
    for (const Evaluation& e : evaluate_cases(objective, stencil, cache, runner)) space.add(assess(problem, e));
    report.algorithm = "stencil" + std::string(options.max_evaluations > 0 ? " + LN_COBYLA" : "");
  }
  nlopt::result r = nlopt::SUCCESS;
  if (options.max_evaluations > 0) {
    nlopt::opt cobyla(nlopt::LN_COBYLA, 2);
    space.attach(cobyla);
    cobyla.set_maxeval(options.max_evaluations);
    cobyla.set_initial_step(
        std::vector<double>{units::to_mm(options.spacing_step), units::to_mm(options.penetration_step)});
    const DesignBounds& b = problem.bounds;
    std::vector<double> x{units::to_mm(std::clamp(options.start.spacing, b.spacing_min, b.spacing_max)),
                          units::to_mm(std::clamp(options.start.penetration, b.penetration_min, b.penetration_max))};
    r = run(cobyla, x);
  }
  report.evaluations = space.calls();
  report.simulations = objective.simulations() - simulations_before;
  report.stop_reason = options.max_evaluations > 0 ? nlopt_result_text(r) : "stencil only";
  report.best = space.best_feasible();
  report.evaluated = space.evaluated();
  return report;
}

}  // namespace tbmdem::design
