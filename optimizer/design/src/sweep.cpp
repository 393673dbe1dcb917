#include "tbmdem/design/sweep.hpp"

#include "tbmdem/models/cutting_geometry.hpp"
#include "tbmdem/models/units.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::design {

namespace units = models::units;

SweepGrid SweepGrid::paper() {
  SweepGrid g;
  for (double s : {30.0, 40.0, 50.0, 60.0, 80.0, 100.0, 120.0, 150.0, 175.0, 200.0})
    g.spacings.push_back(units::from_mm(s));
  for (double p : {4.0, 6.0, 8.0, 10.0, 12.0}) g.penetrations.push_back(units::from_mm(p));
  return g;
}

std::vector<double> SweepGrid::even(double min, double max, int count, const std::string& label) {
  require_in_range(label + " count", count, 1, 1000);
  if (count > 1 && !(min < max))
    throw InputError(label + " range [" + format_number(units::to_mm(min)) + ", " + format_number(units::to_mm(max)) +
                     "] mm is not allowed: the minimum must be below the maximum.");
  std::vector<double> v;
  for (int i = 0; i < count; ++i) v.push_back(count == 1 ? min : min + (max - min) * i / (count - 1));
  return v;
}

void SweepGrid::validate(const models::DiscCutter& cutter) const {
  if (spacings.empty() || penetrations.empty())
    throw InputError("sweep grid is not allowed: it needs at least one spacing and one penetration.");
  auto increasing = [](const std::vector<double>& v, const char* what) {
    for (std::size_t i = 1; i < v.size(); ++i)
      if (!(v[i] > v[i - 1]))
        throw InputError(std::string("sweep ") + what + " " + format_number(units::to_mm(v[i])) +
                         " mm is not allowed: the values must increase.");
  };
  increasing(spacings, "spacing");
  increasing(penetrations, "penetration");
  for (double s : {spacings.front(), spacings.back()})
    for (double p : {penetrations.front(), penetrations.back()}) {
      models::CuttingGeometry g;
      g.spacing = s;
      g.penetration = p;
      g.validate(cutter, "sweep spacing [mm]", "sweep penetration [mm]");
    }
}

std::vector<DesignCase> SweepGrid::cases() const {
  std::vector<DesignCase> c;
  for (double p : penetrations)
    for (double s : spacings) c.push_back({s, p});
  return c;
}

std::vector<SweepPoint> run_sweep(const Objective& cfm, const Objective* dem, const SweepGrid& grid,
                                  const EvaluationCache* cache, const CaseRunner& runner) {
  grid.validate(cfm.inputs().cutter);
  const std::vector<DesignCase> cases = grid.cases();
  const std::vector<Evaluation> c = evaluate_cases(cfm, cases, nullptr, runner);
  std::vector<Evaluation> d;
  if (dem) d = evaluate_cases(*dem, cases, cache, runner);
  std::vector<SweepPoint> points(cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    points[i].at = cases[i];
    points[i].cfm = c[i];
    if (dem) points[i].dem = d[i];
  }
  return points;
}

}  // namespace tbmdem::design
