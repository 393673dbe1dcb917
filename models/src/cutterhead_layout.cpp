#include "tbmdem/models/cutterhead_layout.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <complex>
#include <string>

#include "tbmdem/models/validation.hpp"

namespace tbmdem::models {

namespace {

using Complex = std::complex<double>;

/// π(3 − √5): successive pairs never line up, so the spiral fills the head evenly.
const double kGoldenAngle = units::kPi * (3.0 - std::sqrt(5.0));
inline constexpr int kMinAutomaticGaugeCutters = 4;
inline constexpr int kMaxAutomaticGaugeCutters = 12;
inline constexpr double kMetresPerAutomaticGaugeCutter = 1.0;

double wrap_angle(double angle) {
  double a = std::fmod(angle, 2.0 * units::kPi);
  if (a < 0.0) a += 2.0 * units::kPi;
  return a;
}

/// Imbalance of equal normal loads F_N = 1 over the cutters placed so far: the
/// first moment Σ r cos α e^{iθ} (overturning moment) and the in-plane force
/// Σ sin α e^{iθ} of the tilted gauge cutters (F_R and F_S of opposed pairs cancel).
struct Imbalance {
  Complex moment = 0.0;  // m
  Complex force = 0.0;   // 1

  void add(const CutterPosition& c, double angle) {
    const Complex e = std::polar(1.0, angle);
    moment += c.radius * std::cos(c.tilt) * e;
    force += std::sin(c.tilt) * e;
  }
  /// One number to minimize: the moment as a force at the rim, and the force.
  double cost(double rim) const { return std::norm(moment / rim) + std::norm(force); }
};

}  // namespace

std::string_view cutter_role_key(CutterRole role) {
  switch (role) {
    case CutterRole::Centre:
      return "centre";
    case CutterRole::Face:
      return "face";
    case CutterRole::Gauge:
      return "gauge";
  }
  return "face";
}

int automatic_gauge_cutters(double diameter) {
  const double n = std::round(diameter / kMetresPerAutomaticGaugeCutter);
  return int(std::clamp(n, double(kMinAutomaticGaugeCutters), double(kMaxAutomaticGaugeCutters)));
}

void LayoutOptions::validate() const {
  require_in_range("centre_cutters (centre cutter count)", centre_cutters, 0, kMaxCentreCutters);
  if (gauge_cutters)
    require_in_range("gauge_cutters (gauge cutter count)", *gauge_cutters, kMinGaugeCutters, kMaxGaugeCutters);
  require_in_range("gauge_spacing_ratio (ratio of successive gauge spacings)", gauge_spacing_ratio,
                   kMinGaugeSpacingRatio, kMaxGaugeSpacingRatio);
  require_in_range("max_gauge_tilt_deg (tilt of the outermost gauge cutter)", units::to_deg(max_gauge_tilt), 0.0,
                   kMaxGaugeTiltDeg);
}

std::size_t CutterheadLayout::count(CutterRole role) const {
  return std::size_t(std::count_if(cutters.begin(), cutters.end(), [&](const auto& c) { return c.role == role; }));
}

double CutterheadLayout::sum_of_radii() const {
  double sum = 0.0;
  for (const auto& c : cutters) sum += c.radius;
  return sum;
}

namespace {

/// The face tracks r_k = k·S inside the gauge zone of width W = S·Σ q^j.
struct TrackPlan {
  long tracks = 0;     ///< face and centre tracks
  double scale = 0.0;  ///< λ: the gauge spacings S·q^j scaled to reach the rim exactly
};

TrackPlan plan_tracks(double diameter, double S, int gauge, double q, const LayoutOptions& options) {
  const double rim = 0.5 * diameter;
  double gauge_sum = 0.0, power = 1.0;
  for (int j = 1; j <= gauge; ++j) gauge_sum += (power *= q);
  auto tracks_for = [&](double s) {
    const double w = s * gauge_sum;
    long k = std::lround((rim - w) / s);
    // Keep the first gauge spacing at least half its nominal value.
    if (k >= 1 && (rim - double(k) * s) < 0.5 * w) --k;
    return k;
  };
  const double width = S * gauge_sum;
  const long tracks = tracks_for(S);
  const long needed = std::max(1, options.centre_cutters);
  if (tracks < needed) {
    double largest_mm = std::floor(units::to_mm(S));
    while (largest_mm > 1.0 && tracks_for(units::from_mm(largest_mm)) < needed) largest_mm -= 1.0;
    throw InputError("spacing_mm (cutter spacing) = " + format_number(units::to_mm(S)) + " is not allowed for a " +
                     format_number(diameter) + " m head with " + std::to_string(options.centre_cutters) +
                     " centre and " + std::to_string(gauge) + " gauge cutters: it must be at most " +
                     format_number(largest_mm) + " mm, so that at least " + std::to_string(needed) +
                     " track(s) fit inside the gauge zone.");
  }
  return {tracks, (rim - double(tracks) * S) / width};
}

/// Radii and roles: centre and face cutters on r_k = k·S, gauge cutters at spacings
/// λ·S·q^j out to the rim.
std::vector<CutterPosition> place_cutters(double rim, double S, int gauge, double q, const TrackPlan& plan,
                                          const LayoutOptions& options) {
  std::vector<CutterPosition> cutters;
  for (long k = 1; k <= plan.tracks; ++k) {
    CutterPosition c;
    c.role = k <= options.centre_cutters ? CutterRole::Centre : CutterRole::Face;
    c.radius = double(k) * S;
    cutters.push_back(c);
  }
  double r = double(plan.tracks) * S, power = 1.0;
  for (int j = 1; j <= gauge; ++j) {
    CutterPosition c;
    c.role = CutterRole::Gauge;
    r += plan.scale * S * (power *= q);
    c.radius = j == gauge ? rim : r;  // the last cuts the gauge exactly
    cutters.push_back(c);
  }
  return cutters;
}

/// Cutters that share a spiral angle: an opposed pair, or a triple 120° apart.
struct SpiralGroup {
  std::size_t first, size;
  double angle;
};

/// Two-start spiral for face and gauge cutters: opposed pairs of consecutive tracks at
/// the spiral's angles; an odd count of face (or gauge) cutters has one triple 120°
/// apart, innermost among the face cutters, outermost among the gauge cutters. The
/// members of a gauge group share one tilt, so the radial pushes of tilted gauge
/// cutters cancel.
std::vector<SpiralGroup> spiral_groups(std::vector<CutterPosition>& cutters, std::size_t first_face,
                                       std::size_t face_count, int gauge, const LayoutOptions& options) {
  std::vector<SpiralGroup> groups;
  auto add_groups = [&](std::size_t first, std::size_t count, bool triple_first) {
    if (count == 0) return;
    if (count == 1) return groups.push_back({first, 1, 0.0});
    const bool triple = count % 2 == 1;
    if (triple && triple_first) groups.push_back({first, 3, 0.0}), first += 3, count -= 3;
    for (; count >= 2 && !(triple && !triple_first && count == 3); first += 2, count -= 2)
      groups.push_back({first, 2, 0.0});
    if (count == 3) groups.push_back({first, 3, 0.0});
  };
  add_groups(first_face, face_count, true);
  const std::size_t gauge_first = first_face + face_count;
  const std::size_t gauge_groups_begin = groups.size();
  add_groups(gauge_first, std::size_t(gauge), false);
  for (std::size_t g = 0; g < groups.size(); ++g) groups[g].angle = wrap_angle(double(g + 1) * kGoldenAngle);
  for (std::size_t g = gauge_groups_begin; g < groups.size(); ++g) {
    const double outermost = double(groups[g].first + groups[g].size - gauge_first);  // gauge index 1..N_g
    for (std::size_t i = 0; i < groups[g].size; ++i)
      cutters[groups[g].first + i].tilt = options.max_gauge_tilt * outermost / double(gauge);
  }
  return groups;
}

/// Each group is turned the way that leaves the smaller imbalance, deciding from the rim
/// inward: the gauge groups' moment comes first and the many face pairs, whose turns
/// shift the moment by only about S·F_N, cancel it. The group's members take the angles
/// angle + 2π·slot/size; every assignment is tried.
void turn_groups(std::vector<CutterPosition>& cutters, const std::vector<SpiralGroup>& groups, Imbalance imbalance,
                 double rim) {
  for (auto group = groups.rbegin(); group != groups.rend(); ++group) {
    std::array<std::size_t, 3> order{0, 1, 2}, best = order;
    double best_cost = INFINITY;
    Imbalance best_imbalance;
    do {
      Imbalance trial = imbalance;
      for (std::size_t i = 0; i < group->size; ++i)
        trial.add(cutters[group->first + order[i]], group->angle + 2.0 * units::kPi * double(i) / double(group->size));
      if (trial.cost(rim) < best_cost) best_cost = trial.cost(rim), best = order, best_imbalance = trial;
    } while (std::next_permutation(order.begin(), order.begin() + std::ptrdiff_t(group->size)));
    for (std::size_t i = 0; i < group->size; ++i)
      cutters[group->first + best[i]].angle =
          wrap_angle(group->angle + 2.0 * units::kPi * double(i) / double(group->size));
    imbalance = best_imbalance;
  }
}

}  // namespace

CutterheadLayout make_cutterhead_layout(double diameter, double spacing, const LayoutOptions& options) {
  options.validate();
  require_in_range("diameter_m (cutterhead diameter)", diameter, 0.5, 25.0);
  require_positive("spacing_mm (cutter spacing)", units::to_mm(spacing));
  const double rim = 0.5 * diameter;
  const int gauge = options.gauge_cutters.value_or(automatic_gauge_cutters(diameter));
  const double q = options.gauge_spacing_ratio;
  const TrackPlan plan = plan_tracks(diameter, spacing, gauge, q, options);

  CutterheadLayout layout;
  layout.diameter = diameter;
  layout.spacing = spacing;
  auto& cutters = layout.cutters;
  cutters = place_cutters(rim, spacing, gauge, q, plan, options);

  // Angles. Centre block: Thue–Morse sides of one diameter.
  Imbalance imbalance;
  std::size_t next = 0;
  for (; next < cutters.size() && cutters[next].role == CutterRole::Centre; ++next) {
    const bool far_side = std::popcount(next) % 2 == 1;
    cutters[next].angle = far_side ? units::kPi : 0.0;
    imbalance.add(cutters[next], cutters[next].angle);
  }
  const std::size_t face_count = plan.tracks - std::min<std::size_t>(std::size_t(plan.tracks), next);
  const std::vector<SpiralGroup> groups = spiral_groups(cutters, next, face_count, gauge, options);
  turn_groups(cutters, groups, imbalance, rim);
  return layout;
}

HeadLoads head_loads(std::span<const CutterPosition> cutters, std::span<const CutterLoads> loads) {
  if (cutters.size() != loads.size())
    throw InputError("loads has " + std::to_string(loads.size()) + " entries, which is not allowed: it must have " +
                     std::to_string(cutters.size()) + ", one per cutter.");
  HeadLoads h;
  for (std::size_t k = 0; k < cutters.size(); ++k) {
    const auto& c = cutters[k];
    const auto& f = loads[k];
    const Eigen::Vector3d radial(std::cos(c.angle), std::sin(c.angle), 0.0);
    const Eigen::Vector3d rolling(-std::sin(c.angle), std::cos(c.angle), 0.0);
    const Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    const double ca = std::cos(c.tilt), sa = std::sin(c.tilt);
    const Eigen::Vector3d force =
        f.normal * (-ca * axis - sa * radial) - f.rolling * rolling + f.side * (ca * radial - sa * axis);
    const Eigen::Vector3d moment = (c.radius * radial).cross(force);
    h.in_plane_force += force.head<2>();
    h.axial_force -= force.z();
    h.overturning_moment += moment.head<2>();
    h.torque -= moment.z();
  }
  return h;
}

HeadLoads head_loads(std::span<const CutterPosition> cutters, const CutterLoads& loads) {
  const std::vector<CutterLoads> each(cutters.size(), loads);
  return head_loads(cutters, std::span<const CutterLoads>(each));
}

}  // namespace tbmdem::models
