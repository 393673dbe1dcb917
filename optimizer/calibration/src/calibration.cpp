#include "tbmdem/calibration/calibration.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <tuple>

#include "tbmdem/calibration/lab_objective.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::calibration {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// One residual block of four relative residuals over all free unknowns. The
/// Jacobian's finite-difference columns are simulated in one parallel batch.
class LabCostFunction final : public ceres::CostFunction {
 public:
  LabCostFunction(LabObjective& objective, const CalibrationTargets& targets, const CalibrationOptions& options)
      : objective_(objective), targets_(targets), options_(options) {
    set_num_residuals(kPropertyCount);
    mutable_parameter_block_sizes()->push_back(int(objective.parameters().size()));
    lower_ = objective.parameters().log_lower();
    upper_ = objective.parameters().log_upper();
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const std::size_t n = objective_.parameters().size();
    const std::vector<double> x(parameters[0], parameters[0] + n);
    const bool want_jacobian = jacobians != nullptr && jacobians[0] != nullptr;
    std::vector<std::vector<double>> points{x};
    std::vector<std::size_t> differenced;  // columns by forward (or, at an upper bound, backward) difference
    std::vector<double> steps;
    if (want_jacobian)
      for (std::size_t j = 0; j < n; ++j) {
        const Unknown u = objective_.parameters().unknowns()[j].unknown;
        if (MicroParameters::is_scale(u) && options_.scale_jacobian == ScaleJacobian::Dimensional) continue;
        const double h =
            x[j] + options_.difference_step <= upper_[j] ? options_.difference_step : -options_.difference_step;
        std::vector<double> p = x;
        p[j] += h;
        points.push_back(p);
        differenced.push_back(j);
        steps.push_back(h);
      }
    const std::vector<dem::LabProperties> props = objective_.evaluate(points);
    const auto r0 = targets_.residuals(props[0]);
    for (int i = 0; i < kPropertyCount; ++i) residuals[i] = r0[i];
    for (double r : r0)
      if (!std::isfinite(r)) return false;  // Ceres shrinks the step
    if (!want_jacobian) return true;
    double* J = jacobians[0];  // row-major, kPropertyCount × n
    std::fill(J, J + kPropertyCount * n, 0.0);
    // Scale columns: r_i = w_i(a_i/t_i − 1) with a_i ∝ exp(x_j) for the properties
    // the scale moves, so ∂r_i/∂x_j = w_i·a_i/t_i; zero for the others.
    const auto a = in_key_units(props[0]), t = in_key_units(targets_.target);
    for (std::size_t j = 0; j < n; ++j) {
      const Unknown u = objective_.parameters().unknowns()[j].unknown;
      if (!MicroParameters::is_scale(u) || options_.scale_jacobian != ScaleJacobian::Dimensional) continue;
      const std::vector<Property> moved = u == Unknown::BondModulus
                                              ? std::vector<Property>{Property::YoungsModulus}
                                              : std::vector<Property>{Property::Ucs, Property::Bts};
      for (const Property p : moved) {
        const int i = int(p);
        J[i * n + j] = targets_.weights[i] * a[i] / t[i];
      }
    }
    for (std::size_t k = 0; k < differenced.size(); ++k) {
      const auto r = targets_.residuals(props[k + 1]);
      for (int i = 0; i < kPropertyCount; ++i) J[i * n + differenced[k]] = (r[i] - r0[i]) / steps[k];
    }
    return true;
  }

 private:
  LabObjective& objective_;
  const CalibrationTargets& targets_;
  const CalibrationOptions& options_;
  std::vector<double> lower_, upper_;
};

/// Progress line per iteration, and the early stop once every property is within tolerance.
class ProgressCallback final : public ceres::IterationCallback {
 public:
  ProgressCallback(LabObjective& objective, const CalibrationTargets& targets, const double* x,
                   const std::function<void(const CalibrationProgress&)>& progress)
      : objective_(objective), targets_(targets), x_(x), progress_(progress) {}

  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    // With update_state_every_iteration, x_ holds the current (best accepted) point; it is cached.
    const std::size_t n = objective_.parameters().size();
    const dem::LabProperties best = objective_.evaluate(std::vector<double>(x_, x_ + n));
    if (progress_) {
      CalibrationProgress p;
      p.iteration = s.iteration;
      p.cost = s.cost;
      p.best = best;
      p.relative_errors = targets_.relative_errors(best);
      p.simulations = objective_.simulations();
      progress_(p);
    }
    return targets_.within_tolerance(best) ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
  }

 private:
  LabObjective& objective_;
  const CalibrationTargets& targets_;
  const double* x_;
  const std::function<void(const CalibrationProgress&)>& progress_;
};

/// The factors on E_c and σ_b that put `measured` on the targets by the scalings
/// E ∝ E_c, strengths ∝ σ_b: E_t/E, and exp of the w²-weighted least-squares
/// compromise of ln(UCS_t/UCS) and ln(BTS_t/BTS). 1 for a property of weight 0.
std::pair<double, double> scale_factors(const CalibrationTargets& targets, const dem::LabProperties& measured) {
  const double we = targets.weights[int(Property::YoungsModulus)];
  const double wu = targets.weights[int(Property::Ucs)], wb = targets.weights[int(Property::Bts)];
  const double modulus = we > 0.0 ? targets.target.youngs_modulus / measured.youngs_modulus : 1.0;
  const double strength = wu * wu + wb * wb > 0.0 ? std::exp((wu * wu * std::log(targets.target.ucs / measured.ucs) +
                                                              wb * wb * std::log(targets.target.bts / measured.bts)) /
                                                             (wu * wu + wb * wb))
                                                  : 1.0;
  return {modulus, strength};
}

/// Step 1: the start measured once, E_c and σ_b rescaled (clamped to the bounds).
std::vector<double> dimensional_start(const MicroParameters& mp, const CalibrationTargets& targets,
                                      const dem::LabProperties& measured) {
  std::vector<double> x = mp.log_values();
  const auto lo = mp.log_lower(), hi = mp.log_upper();
  const auto [modulus, strength] = scale_factors(targets, measured);
  for (std::size_t j = 0; j < x.size(); ++j) {
    const Unknown u = mp.unknowns()[j].unknown;
    if (u == Unknown::BondModulus) x[j] += std::log(modulus);
    if (u == Unknown::TensileStrength) x[j] += std::log(strength);
    x[j] = std::clamp(x[j], lo[j], hi[j]);
  }
  return x;
}

dem::LabProperties mean_properties(const std::vector<dem::LabProperties>& v) {
  dem::LabProperties m;
  for (const auto& p : v) {
    m.ucs += p.ucs / double(v.size());
    m.bts += p.bts / double(v.size());
    m.youngs_modulus += p.youngs_modulus / double(v.size());
    m.poisson_ratio += p.poisson_ratio / double(v.size());
  }
  return m;
}

}  // namespace

void CalibrationOptions::validate() const {
  require_in_range("particles across", lab.particles_across, 6.0, 100.0);
  require_in_range("strain rate (1/s)", lab.strain_rate, 0.0, 100.0, false);
  require_in_range("max iterations", max_iterations, 0, 1000);
  require_in_range("difference step (ln)", difference_step, 1e-4, 0.5);
  require_in_range("function tolerance", function_tolerance, 0.0, 1.0, false);
  require_in_range("parameter tolerance", parameter_tolerance, 0.0, 1.0, false);
  for (const auto s : scale_seeds)
    if (s == lab.seed)
      throw InputError("scale seed " + std::to_string(s) + " is not allowed: it is the calibration seed itself.");
  for (const auto s : held_out_seeds) {
    if (s == lab.seed)
      throw InputError("held-out seed " + std::to_string(s) +
                       " is not allowed: it is the calibration seed, and a held-out seed must differ from it.");
    if (std::find(scale_seeds.begin(), scale_seeds.end(), s) != scale_seeds.end())
      throw InputError("held-out seed " + std::to_string(s) +
                       " is not allowed: it is a scale-correction seed, and a held-out seed must be unseen.");
  }
}

HeldOutStatistics held_out_statistics(const CalibrationTargets& targets, std::vector<std::uint64_t> seeds,
                                      std::vector<dem::LabProperties> per_seed) {
  HeldOutStatistics h;
  h.seeds = std::move(seeds);
  h.per_seed = std::move(per_seed);
  const auto t = in_key_units(targets.target);
  const std::size_t n = h.per_seed.size();
  for (int i = 0; i < kPropertyCount; ++i) {
    std::vector<double> v;
    for (const auto& p : h.per_seed) v.push_back(in_key_unit(p, Property(i)));
    if (v.empty()) continue;
    h.mean[i] = std::accumulate(v.begin(), v.end(), 0.0) / double(n);
    double ss = 0.0;
    for (double x : v) ss += (x - h.mean[i]) * (x - h.mean[i]);
    h.spread[i] = n > 1 ? std::sqrt(ss / double(n - 1)) : 0.0;
    h.min[i] = *std::min_element(v.begin(), v.end());
    h.max[i] = *std::max_element(v.begin(), v.end());
    h.relative_error[i] = h.mean[i] / t[i] - 1.0;
  }
  return h;
}

namespace {

/// Levenberg–Marquardt on the relative residuals from `x`, which it moves to the fit;
/// fills the result's Ceres reports, termination and iteration count.
void solve_with_ceres(LabObjective& objective, const CalibrationTargets& targets, const CalibrationOptions& options,
                      const std::function<void(const CalibrationProgress&)>& progress, std::vector<double>& x,
                      CalibrationResult& result) {
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  problem.AddResidualBlock(new LabCostFunction(objective, targets, options), nullptr, x.data());
  // No Ceres bounds: with bounds its trust region adds a projected line search that
  // asks for the gradient (a full finite-difference Jacobian) at trial points. The
  // bounds hold anyway: MicroParameters::material clamps every unknown to them.
  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = options.function_tolerance;
  so.parameter_tolerance = options.parameter_tolerance;
  so.gradient_tolerance = 1e-10;
  so.num_threads = 1;  // the simulations are the parallel part (the arena)
  so.minimizer_progress_to_stdout = false;
  so.logging_type = ceres::SILENT;
  so.update_state_every_iteration = true;
  ProgressCallback callback(objective, targets, x.data(), progress);
  so.callbacks.push_back(&callback);
  std::string error;
  if (!so.IsValid(&error)) throw InputError("calibration options are not valid: " + error + ".");
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  result.ceres_full_report = summary.FullReport();
  result.ceres_brief_report = summary.BriefReport();
  result.termination = summary.message;
  result.iterations = int(summary.iterations.size()) - 1;  // iteration 0 is the start
}

/// Step 4: the fit saw one packing; the pure scales E_c and σ_b are corrected with the
/// mean over it and the scale seeds (ν and the ratios are left as fitted).
void correct_scales(const CalibrationTargets& targets, const CalibrationOptions& options, bool fitted,
                    std::vector<dem::LabProperties> measured, CalibrationResult& result) {
  ScaleCorrection& c = result.scale_correction;
  c.seeds = options.scale_seeds;
  if (fitted) measured.insert(measured.begin(), result.achieved);
  c.mean_before = mean_properties(measured);
  std::tie(c.bond_modulus_factor, c.tensile_strength_factor) = scale_factors(targets, c.mean_before);
  result.material.bond_youngs_modulus *= c.bond_modulus_factor;
  result.material.bond_tensile_strength *= c.tensile_strength_factor;
  result.material.bond_shear_strength *= c.tensile_strength_factor;
}

}  // namespace

CalibrationResult calibrate(const MicroParameters& parameters, const CalibrationTargets& targets,
                            const CalibrationOptions& options, tbb::task_arena& arena,
                            const std::function<void(const CalibrationProgress&)>& progress,
                            const distributed::RankGroup* ranks) {
  targets.validate();
  options.validate();
  const auto t0 = Clock::now();
  LabObjective objective(parameters, options.lab, arena, ranks);
  CalibrationResult result;
  std::vector<double> x = parameters.log_values();
  result.start = objective.evaluate(x);
  if (options.dimensional_start) x = dimensional_start(parameters, targets, result.start);
  if (options.max_iterations > 0) {
    solve_with_ceres(objective, targets, options, progress, x, result);
  } else {
    result.ceres_full_report = result.ceres_brief_report =
        "Ceres not run (max iterations 0): dimensional-analysis start only.";
    result.termination = "max iterations 0";
  }
  result.material = parameters.material(x);
  std::vector<std::uint64_t> batch = options.scale_seeds;  // seeds measured side by side
  const bool fitted = options.max_iterations > 0;          // then x is in the objective's cache
  if (!fitted) batch.insert(batch.begin(), options.lab.seed);
  std::vector<dem::LabProperties> measured = batch.empty()
                                                 ? std::vector<dem::LabProperties>{}
                                                 : measure_on_seeds(result.material, options.lab, batch, arena, ranks);
  result.achieved = fitted ? objective.evaluate(x) : measured.front();
  result.relative_error = targets.relative_errors(result.achieved);
  result.within_tolerance = targets.within_tolerance(result.achieved);
  result.simulations = objective.simulations() + measured.size();
  result.cache_hits = objective.cache_hits();
  if (!options.scale_seeds.empty()) correct_scales(targets, options, fitted, std::move(measured), result);
  result.wall_seconds = seconds_since(t0);
  if (!options.held_out_seeds.empty()) {
    const auto t1 = Clock::now();
    result.held_out =
        held_out_statistics(targets, options.held_out_seeds,
                            measure_on_seeds(result.material, options.lab, options.held_out_seeds, arena, ranks));
    result.held_out_wall_seconds = seconds_since(t1);
  }
  return result;
}

}  // namespace tbmdem::calibration
