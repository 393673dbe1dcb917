// The disc cutter as a rigid boundary (DESIGN.md "Disc cutter"): the exact
// sphere–profile distance against a brute-force distance to a finely sampled
// profile built independently here, closed-form distances, the conservative
// may_touch filter, input validation, and the cutter in the engine (the reaction
// it measures and the rolling spin's sign). SI units throughout.
#include "tbmdem/models/disc_cutter.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "tbmdem/models/validation.hpp"
#include "tbmdem/tools/disc_cutter_profile.hpp"
#include "tbmdem/tools/disc_cutter_tool.hpp"
#include "test_scenes.hpp"

namespace disc_cutter_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;
using namespace tbmdem::dem::test;
using tbmdem::InputError;
using Vec2 = Eigen::Vector2d;  // (ρ, ζ)

namespace {

constexpr double kDeg = kPi / 180.0;

/// The numbers a profile is made of, m and rad.
struct Shape {
  const char* label;
  double radius, tip_width, fillet, angle, hub_depth;
  DiscCutterProfile profile() const { return {radius, tip_width, fillet, angle, hub_depth}; }
};

// The 17-inch preset (data/cutters/ccs_17in_432mm.toml) and the degenerate cases.
const Shape k17Inch{"17-inch", 0.216, 0.019, 0.003, 20.0 * kDeg, 0.060};
const std::vector<Shape> kShapes{
    k17Inch,
    {"semicircular tip (r_f = T/2, alpha = 0)", 0.216, 0.019, 0.0095, 0.0, 0.060},
    {"sharp corners (r_f = 0)", 0.216, 0.019, 0.0, 20.0 * kDeg, 0.060},
    {"r_f = T/2 with flanks", 0.216, 0.019, 0.0095, 20.0 * kDeg, 0.060},
    {"plain disc (r_f = 0, alpha = 0)", 0.216, 0.019, 0.0, 0.0, 0.060},
    {"steep flanks (alpha = 60 deg)", 0.2415, 0.025, 0.005, 60.0 * kDeg, 0.030},
};

/// The profile sampled densely, built from the definition by a construction of
/// its own (the fillet centre on the corner's bisector, the tangent points as feet
/// of perpendiculars), not from DiscCutterProfile's formulas. Both halves (ζ of
/// either sign), from the axle on one side round the tip to the axle on the other.
struct SampledProfile {
  std::vector<double> rho, zeta, nrho, nzeta;            // samples and the outward normal there
  double spacing = 0.0;                                  // largest arc length between neighbouring samples, m
  double fillet = 0.0;                                   // r_f (0: no arcs)
  Vec2 corner, centre, tip_tangent, flank_tangent, hub;  // K, C, A, B, D (ζ ≥ 0)
  std::vector<Vec2> vertices;                            // sharp corners (normal fans): K if r_f = 0, D if α > 0

  void add(const Vec2& p, const Vec2& n) {
    rho.push_back(p.x());
    zeta.push_back(p.y());
    nrho.push_back(n.x());
    nzeta.push_back(n.y());
  }
  std::size_t size() const { return rho.size(); }

  /// Samples by cell of a square grid (cell ≫ spacing), for points known to be
  /// near the profile: the nearest sample is then in the 3 × 3 cells around.
  double cell = 0.0;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
  static std::int64_t key(std::int64_t i, std::int64_t j) { return i * 1000003 + j; }
  void build_index(double cell_size) {
    cell = cell_size;
    for (std::size_t k = 0; k < size(); ++k)
      cells[key(std::int64_t(std::floor(rho[k] / cell)), std::int64_t(std::floor(zeta[k] / cell)))].push_back(k);
  }
  /// Nearest sample to a point within a cell of the profile (falls back to brute force).
  std::pair<std::size_t, double> nearest_local(double r, double z) const {
    const auto i = std::int64_t(std::floor(r / cell)), j = std::int64_t(std::floor(z / cell));
    double best = std::numeric_limits<double>::infinity();
    std::size_t k_best = 0;
    for (std::int64_t di = -1; di <= 1; ++di)
      for (std::int64_t dj = -1; dj <= 1; ++dj) {
        const auto it = cells.find(key(i + di, j + dj));
        if (it == cells.end()) continue;
        for (const std::size_t k : it->second) {
          const double dr = rho[k] - r, dz = zeta[k] - z, d2 = dr * dr + dz * dz;
          if (d2 < best) {
            best = d2;
            k_best = k;
          }
        }
      }
    if (!(std::sqrt(best) < cell)) return nearest(r, z);
    return {k_best, std::sqrt(best)};
  }

  /// Index of the nearest sample and its distance, by brute force.
  std::pair<std::size_t, double> nearest(double r, double z) const {
    double best = std::numeric_limits<double>::infinity();
    std::size_t k_best = 0;
    for (std::size_t k = 0; k < rho.size(); ++k) {
      const double dr = rho[k] - r, dz = zeta[k] - z, d2 = dr * dr + dz * dz;
      if (d2 < best) {
        best = d2;
        k_best = k;
      }
    }
    return {k_best, std::sqrt(best)};
  }
};

SampledProfile sample(const Shape& s, std::size_t total) {
  SampledProfile out;
  out.fillet = s.fillet;
  const double R = s.radius;
  const Vec2 K(R, 0.5 * s.tip_width);
  const Vec2 down(0.0, -1.0);                               // from K along the tip towards the mid-plane
  const Vec2 flank(-std::cos(s.angle), std::sin(s.angle));  // from K along the flank, inwards
  // The fillet's centre lies on the bisector of the corner's interior angle β
  // (between `down` and `flank`), r_f/sin(β/2) from K.
  const double beta = std::acos(down.dot(flank));
  const Vec2 C = K + s.fillet / std::sin(0.5 * beta) * (down + flank).normalized();
  const Vec2 A(R, C.y());                                      // foot of C on the tip line
  const Vec2 B = K + (C - K).dot(flank) * flank;               // foot of C on the flank line
  const Vec2 D = K + s.hub_depth / std::cos(s.angle) * flank;  // H below the tip
  const Vec2 axle_end(0.0, D.y());
  out.corner = K;
  out.centre = C;
  out.tip_tangent = A;
  out.flank_tangent = B;
  out.hub = D;
  if (s.fillet == 0.0) out.vertices.push_back(K);
  if (s.angle > 0.0) out.vertices.push_back(D);

  const Vec2 n_tip(1, 0), n_flank = Vec2(flank.y(), -flank.x()), n_side(0, 1);
  const double a0 = std::atan2(A.y() - C.y(), A.x() - C.x()), a1 = std::atan2(B.y() - C.y(), B.x() - C.x());
  const double len_tip = A.y(), len_arc = s.fillet * (a1 - a0), len_flank = (D - B).norm(), len_side = D.x();
  const double len_half = len_tip + len_arc + len_flank + len_side;
  auto count = [&](double len) { return std::max<std::size_t>(2, std::size_t(double(total) * len / (2 * len_half))); };

  for (const double sign : {1.0, -1.0}) {
    const auto mirror = [sign](const Vec2& v) { return Vec2(v.x(), sign * v.y()); };
    const auto segment = [&](const Vec2& a, const Vec2& b, const Vec2& n) {
      const std::size_t m = count((b - a).norm());
      for (std::size_t k = 0; k < m; ++k) out.add(mirror(a + (b - a) * (double(k) / double(m - 1))), mirror(n));
      out.spacing = std::max(out.spacing, (b - a).norm() / double(m - 1));
    };
    segment(Vec2(R, 0), A, n_tip);
    if (s.fillet > 0.0) {
      const std::size_t m = count(len_arc);
      for (std::size_t k = 0; k < m; ++k) {
        const double t = a0 + (a1 - a0) * double(k) / double(m - 1);
        const Vec2 u(std::cos(t), std::sin(t));
        out.add(mirror(C + s.fillet * u), mirror(u));
      }
      out.spacing = std::max(out.spacing, len_arc / double(m - 1));
    }
    segment(B, D, n_flank);
    segment(D, axle_end, n_side);
  }
  return out;
}

/// Upper bound on (brute-force distance − true distance) for samples at most
/// `h` apart (arc length) on the profile, at true distance d. The nearest point q
/// lies within h/2 of a sample s, so |p − s|² ≤ d² + |s − q|²·(1 + |d|/r_f): the
/// last factor is the arcs' curvature (the sample lies off q's tangent by the
/// sagitta |s − q|²/2r_f), exactly 1 on straight pieces and for inside points.
double sampling_tolerance(double d, double h, double fillet) {
  const double curvature = fillet > 0.0 ? 1.0 + std::abs(d) / fillet : 1.0;
  return std::sqrt(d * d + 0.25 * h * h * curvature) - std::abs(d) + 1e-13;
}

/// Test points of the (ρ, ζ) half-plane: near every piece, on either side, at
/// every scale; scattered around the ring; far away; and the special points.
std::vector<Vec2> test_points(const Shape& s, const SampledProfile& ref, std::size_t count, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> points;
  const double zmax = s.tip_width / 2 + s.hub_depth * std::tan(s.angle);
  for (std::size_t k = 0; k < count; ++k) {
    const double kind = u(random);
    if (kind < 0.6) {  // near the surface: a random point between two samples, moved along the normal
      const std::size_t j = std::size_t(u(random) * double(ref.size() - 2));
      const double f = u(random);
      const Vec2 on = (1 - f) * Vec2(ref.rho[j], ref.zeta[j]) + f * Vec2(ref.rho[j + 1], ref.zeta[j + 1]);
      const Vec2 n =
          ((1 - f) * Vec2(ref.nrho[j], ref.nzeta[j]) + f * Vec2(ref.nrho[j + 1], ref.nzeta[j + 1])).normalized();
      const double offset = (u(random) < 0.5 ? -1.0 : 1.0) * std::pow(10.0, -8.0 + 6.5 * u(random));
      points.emplace_back(std::abs(on.x() + offset * n.x()), on.y() + offset * n.y());
    } else if (kind < 0.85) {  // around the ring, inside and out
      points.emplace_back(s.radius - s.hub_depth * 1.5 + (s.hub_depth * 1.5 + 0.03) * u(random),
                          (2 * u(random) - 1) * (zmax + 0.03));
    } else if (kind < 0.95) {  // anywhere in the cutter's box, the hub and axle included
      points.emplace_back((s.radius + 0.05) * u(random), (2 * u(random) - 1) * (zmax + 0.05));
    } else {  // far away
      points.emplace_back(2.0 * u(random), (2 * u(random) - 1) * 2.0);
    }
  }
  // Special points: the piece ends, the fillet centre, the axle, the mid-plane.
  for (const Vec2& v : {ref.corner, ref.centre, ref.tip_tangent, ref.flank_tangent, ref.hub}) {
    points.push_back(v);
    points.emplace_back(v.x(), -v.y());
  }
  for (const double z : {0.0, 0.5 * zmax, zmax, zmax + 0.01, -zmax - 0.02}) points.emplace_back(0.0, z);
  points.emplace_back(s.radius, 0.0);
  points.emplace_back(s.radius + 0.01, 0.0);
  points.emplace_back(s.radius - 0.004, 0.0);
  return points;
}

/// Distance from the 2D point q to the nearest sharp corner of the profile (∞ if none).
double to_vertex(const SampledProfile& ref, const Vec2& q) {
  double d = std::numeric_limits<double>::infinity();
  for (const Vec2& v : ref.vertices) d = std::min(d, (Vec2(q.x(), std::abs(q.y())) - v).norm());
  return d;
}

/// Runs `action`, expects an InputError, and returns its message.
std::string refusal(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected tbmdem::InputError, got: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected tbmdem::InputError, nothing was thrown";
  return {};
}

ContactLawPtr cutter_law(double youngs_modulus, double friction) {
  return make_frictional_contact_law({youngs_modulus, 0.3, friction}, {0.0});
}

}  // namespace

// (1) + (2): for every shape, the exact signed distance of DiscCutterProfile and of
// the 3D DiscCutterTool (random azimuth, an off-origin pivot) against the brute-force
// minimum over the samples of the independently built profile: 200,000 for the
// 17-inch ring (1,500 points), 100,000 for each degenerate shape (400 points).
// Tolerance: the exact distance d may not exceed the brute-force one (samples lie
// on the profile) by more than 1e-13 m of rounding, nor fall below it by more than
// sampling_tolerance(d, h, r_f) ≤ h/2 (h ≈ 2.3 µm for 200,000 samples, 4.6 µm for
// 100,000; ≈ h²/(8|d|) far from the surface). The sign is the side of the nearest sample's normal, checked where
// |d| > 4h (closer, the sampled side is ambiguous). The normal: the closest point
// is centre + d·normal (the engine's contact point), unit, and equals the sampled
// outward normal there (perpendicular to the profile) within the arc's turn over
// 2h, or lies in the fan of a sharp corner.
TEST(DiscCutterProfile, ExactDistanceMatchesBruteForceOverSampledProfile) {
  constexpr std::size_t kSamples = 200000, kFewerSamples = 100000;
  const Eigen::Vector3d pivot(0.31, -0.17, 0.25);
  std::mt19937_64 random(2024);
  std::uniform_real_distribution<double> azimuth(0.0, 2 * kPi);
  for (std::size_t si = 0; si < kShapes.size(); ++si) {
    const Shape& s = kShapes[si];
    SCOPED_TRACE(s.label);
    const DiscCutterProfile profile = s.profile();
    const DiscCutterTool tool("cutter", cutter_law(1e9, 0.5), pivot, profile);
    const std::size_t samples = si == 0 ? kSamples : kFewerSamples;
    SampledProfile ref = sample(s, samples);
    ASSERT_GE(ref.size(), samples - 20);
    ref.build_index(1e-3);
    const double h = ref.spacing;

    // The construction here and the class's agree on the fillet.
    EXPECT_NEAR(profile.fillet_centre_rho(), ref.centre.x(), 1e-15);
    EXPECT_NEAR(profile.fillet_centre_zeta(), ref.centre.y(), 1e-15);
    EXPECT_NEAR(profile.flank_start_rho(), ref.flank_tangent.x(), 1e-15);
    EXPECT_NEAR(profile.flank_start_zeta(), ref.flank_tangent.y(), 1e-15);
    EXPECT_NEAR(profile.max_half_width(), ref.hub.y(), 1e-15);

    const std::vector<Vec2> points = test_points(s, ref, si == 0 ? 1500 : 400, 100 + si);
    double worst_excess = 0.0, worst_ratio = 0.0, worst_below = 0.0, worst_normal = 0.0, worst_point = 0.0;
    std::size_t inside = 0, signs_checked = 0, ties = 0;
    for (const Vec2& p : points) {
      const ProfilePoint q = profile.closest(p.x(), p.y());
      const auto [k, brute] = ref.nearest(p.x(), p.y());
      const double excess = brute - std::abs(q.distance);
      const double tol = sampling_tolerance(q.distance, h, s.fillet);
      ASSERT_GE(excess, -1e-13) << "at (" << p.x() << ", " << p.y() << "): exact " << q.distance << " brute " << brute;
      ASSERT_LE(excess, tol) << "at (" << p.x() << ", " << p.y() << "): exact " << q.distance << " brute " << brute;
      worst_excess = std::max(worst_excess, excess);
      worst_ratio = std::max(worst_ratio, excess / tol);
      worst_below = std::min(worst_below, excess);
      if (brute > 4 * h) {
        const double side = (p.x() - ref.rho[k]) * ref.nrho[k] + (p.y() - ref.zeta[k]) * ref.nzeta[k];
        ASSERT_EQ(q.distance < 0, side < 0) << "sign at (" << p.x() << ", " << p.y() << "): " << q.distance;
        ASSERT_EQ(q.distance < 0, profile.contains(p.x(), p.y()));
        ++signs_checked;
      }
      inside += q.distance < 0 ? 1 : 0;

      // The closest point lies on the profile and its normal is the profile's.
      const Vec2 qp(q.rho, q.zeta), n(q.normal_rho, q.normal_zeta);
      ASSERT_NEAR(n.norm(), 1.0, 1e-14);
      ASSERT_NEAR((p - qp).norm(), std::abs(q.distance), 1e-13);
      const auto [kq, on_profile] = ref.nearest_local(q.rho, q.zeta);
      ASSERT_LE(on_profile, 0.5 * h + 1e-13);
      const double vertex = to_vertex(ref, qp);
      if (vertex < 1e-12) {
        // A sharp corner: the normal lies in its fan, between the two sides' normals
        // (at most the corner's turning angle from each). K: tip and flank; D: flank and side.
        const bool tip_corner = std::abs(qp.x() - s.radius) < 1e-12;
        const double fan = tip_corner ? kPi / 2 - s.angle : s.angle;
        const double zsign = qp.y() < 0 ? -1.0 : 1.0;
        const Vec2 n_flank(std::sin(s.angle), zsign * std::cos(s.angle));
        const Vec2 n_other = tip_corner ? Vec2(1.0, 0.0) : Vec2(0.0, zsign);
        ASSERT_GE(n.dot(n_flank), std::cos(fan) - 1e-12);
        ASSERT_GE(n.dot(n_other), std::cos(fan) - 1e-12);
      } else if (vertex > 2 * h) {  // (closer, the nearest sample may sit on the corner's other side)
        const double normal_error = (n - Vec2(ref.nrho[kq], ref.nzeta[kq])).norm();
        const double allowed = (s.fillet > 0 ? 2 * h / s.fillet : 0.0) + 1e-9;
        ASSERT_LE(normal_error, allowed) << "normal at (" << q.rho << ", " << q.zeta << ") is (" << n.transpose()
                                         << "), sampled (" << ref.nrho[kq] << ", " << ref.nzeta[kq] << "), for ("
                                         << p.x() << ", " << p.y() << ") at " << q.distance;
        worst_normal = std::max(worst_normal, normal_error);
      }
      if (std::abs(q.distance) > 1e-9) {  // the normal points from the point's side to the profile
        const Vec2 dir = (qp - p) / std::abs(q.distance);
        ASSERT_NEAR((q.distance > 0 ? -dir : dir).dot(n), 1.0, 1e-9);
      }

      // The same in 3D at a random azimuth about the axle (y).
      const double phi = azimuth(random);
      const Eigen::Vector3d e(std::cos(phi), 0.0, std::sin(phi));
      const Eigen::Vector3d c = pivot + p.x() * e + p.y() * Eigen::Vector3d::UnitY();
      const SurfacePoint sp = tool.closest_point(c);
      ASSERT_NEAR(sp.distance, q.distance, 1e-12);
      ASSERT_NEAR(sp.normal.norm(), 1.0, 1e-14);
      const double point_error = (c + sp.distance * sp.normal - sp.point).norm();
      worst_point = std::max(worst_point, point_error);
      ASSERT_LT(point_error, 1e-12);
      // The 3D point is the 2D one rotated to the centre's azimuth. (Where two pieces
      // are equally near, the rounding of ρ from 3D may pick the other: then the
      // point must still lie on the sampled profile.)
      const Eigen::Vector3d rq = sp.point - pivot;
      const double rho_q = std::hypot(rq.x(), rq.z());
      if (std::abs(rq.y() - q.zeta) > 1e-12 || std::abs(rho_q - q.rho) > 1e-12) {
        ASSERT_LE(ref.nearest_local(rho_q, rq.y()).second, 0.5 * h + 1e-13) << "3D point off the profile";
        ++ties;
      }
      if (p.x() > 1e-9) {
        ASSERT_NEAR(rho_q - rq.dot(e), 0.0, 1e-12) << "not in the meridian";
      }
    }
    EXPECT_GT(inside, points.size() / 10);
    EXPECT_GT(signs_checked, points.size() / 2);
    std::printf(
        "%-40s h = %.2e m: max(brute − exact) = %.2e m (%.3f of the bound), min = %.1e m, normal error "
        "%.1e, 3D point error %.1e m, %zu points (%zu inside, %zu ties)\n",
        s.label, h, worst_excess, worst_ratio, worst_below, worst_normal, worst_point, points.size(), inside, ties);
  }
}

// The closest point of a solid of revolution lies in the centre's meridian: no
// point of the 3D surface (360 azimuths × 5,000 profile samples) is nearer than
// the exact distance.
TEST(DiscCutterTool, NoSurfacePointOffTheMeridianIsCloser) {
  const DiscCutterProfile profile = k17Inch.profile();
  const DiscCutterTool tool("cutter", cutter_law(1e9, 0.5), Eigen::Vector3d::Zero(), profile);
  const SampledProfile ref = sample(k17Inch, 5000);
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 12; ++trial) {
    const Eigen::Vector3d c(0.25 * u(random), 0.04 * u(random), 0.25 * u(random));
    const SurfacePoint sp = tool.closest_point(c);
    double best = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 360; ++a) {
      const double phi = 2 * kPi * a / 360.0;
      const double ex = std::cos(phi), ez = std::sin(phi);
      for (std::size_t k = 0; k < ref.size(); ++k) {
        const double dx = ref.rho[k] * ex - c.x(), dy = ref.zeta[k] - c.y(), dz = ref.rho[k] * ez - c.z();
        best = std::min(best, dx * dx + dy * dy + dz * dz);
      }
    }
    EXPECT_GE(std::sqrt(best), std::abs(sp.distance) - 1e-12) << "centre " << c.transpose();
  }
}

// (3) Closed forms. Below the axle at gap g: distance g, normal +z (from the
// sphere up into the cutter), point pivot − R ẑ. On a flank's normal line at t:
// distance t. On a ray from the fillet centre at L: L − r_f. Beside the hub: the
// gap to the side face. On the axle; at the axle centre (inside, ζ_D deep).
TEST(DiscCutterTool, ClosedFormDistances) {
  const Shape& s = k17Inch;
  const DiscCutterProfile profile = s.profile();
  const Eigen::Vector3d pivot(0.5, 0.1, 0.216 - 0.006);  // lowest point at z = −6 mm
  const DiscCutterTool tool("cutter", cutter_law(1e9, 0.5), pivot, profile);
  const double R = s.radius;
  EXPECT_NEAR(tool.lowest_point().z(), -0.006, 1e-15);

  for (const double g : {0.002, 1e-7, 0.0, -0.001}) {
    const SurfacePoint sp = tool.closest_point(pivot - (R + g) * Eigen::Vector3d::UnitZ());
    EXPECT_NEAR(sp.distance, g, 1e-15) << g;
    EXPECT_NEAR((sp.normal - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-15);
    EXPECT_NEAR((sp.point - tool.lowest_point()).norm(), 0.0, 1e-15);
  }

  // Flank: the sharp flank line through K = (R, T/2), |ζ| growing by tan α inwards.
  const double a = s.angle;
  const Vec2 flank_dir(-std::cos(a), std::sin(a)), n_flank(std::sin(a), std::cos(a));
  for (const double depth : {0.004, 0.010, 0.030}) {
    for (const double t : {0.003, -0.001}) {
      const Vec2 q = Vec2(R, s.tip_width / 2) + depth / std::cos(a) * flank_dir;
      const Vec2 p = q + t * n_flank;
      // At azimuth 30° ahead of the bottom, on the −y side.
      const double phi = -kPi / 2 + 30 * kDeg;
      const Eigen::Vector3d e(std::cos(phi), 0, std::sin(phi));
      const SurfacePoint sp = tool.closest_point(pivot + p.x() * e - p.y() * Eigen::Vector3d::UnitY());
      EXPECT_NEAR(sp.distance, t, 1e-15) << depth;
      const Eigen::Vector3d outward = n_flank.x() * e - n_flank.y() * Eigen::Vector3d::UnitY();
      EXPECT_NEAR((sp.normal + outward).norm(), 0.0, 1e-14);
    }
  }

  // Fillet: on rays from C within its arc.
  const Vec2 C(profile.fillet_centre_rho(), profile.fillet_centre_zeta());
  for (const double theta : {1e-3, 0.3, 0.9, kPi / 2 - a - 1e-3}) {
    for (const double L : {0.0, 0.001, 0.0029, 0.0031, 0.02}) {
      const Vec2 p = C + L * Vec2(std::cos(theta), std::sin(theta));
      EXPECT_NEAR(profile.closest(p.x(), p.y()).distance, L - s.fillet, 1e-15) << theta << " " << L;
    }
  }

  // Side of the hub (ρ < R − H), the axle, and the axle centre itself.
  const double zd = profile.max_half_width();
  EXPECT_NEAR(zd, s.tip_width / 2 + s.hub_depth * std::tan(a), 1e-16);
  const SurfacePoint side = tool.closest_point(pivot + Eigen::Vector3d(0.0, zd + 0.007, -0.05));
  EXPECT_NEAR(side.distance, 0.007, 1e-15);
  EXPECT_NEAR((side.normal + Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-15);
  const SurfacePoint axle = tool.closest_point(pivot + Eigen::Vector3d(0.0, -zd - 0.002, 0.0));
  EXPECT_NEAR(axle.distance, 0.002, 1e-15);
  EXPECT_NEAR((axle.point - (pivot - zd * Eigen::Vector3d::UnitY())).norm(), 0.0, 1e-15);
  const SurfacePoint centre = tool.closest_point(pivot);
  EXPECT_NEAR(centre.distance, -zd, 1e-15);
  EXPECT_NEAR((pivot + centre.distance * centre.normal - centre.point).norm(), 0.0, 1e-15);
  EXPECT_TRUE(centre.normal.allFinite());

  // On the piece ends: distance 0 and a finite unit normal.
  const Vec2 B(profile.flank_start_rho(), profile.flank_start_zeta());
  const Vec2 A(R, profile.flat_half_width()), D(R - s.hub_depth, zd);
  for (const Vec2& v : {A, B, Vec2(C + s.fillet * Vec2(std::cos(0.5), std::sin(0.5))), D}) {
    const ProfilePoint q = profile.closest(v.x(), v.y());
    EXPECT_NEAR(q.distance, 0.0, 1e-16);
    EXPECT_NEAR(std::hypot(q.normal_rho, q.normal_zeta), 1.0, 1e-15);
  }

  // Groove half-width at penetration p: the fillet's for p ≤ r_f(1 − sin α), then the flank's.
  EXPECT_NEAR(profile.half_width_at(0.006), s.tip_width / 2 + 0.006 * std::tan(a), 1e-16);
  EXPECT_NEAR(profile.half_width_at(0.0), profile.flat_half_width(), 1e-16);
  EXPECT_EQ(profile.half_width_at(-0.001), 0.0);
  for (const double depth : {0.0005, 0.001, 0.006, 0.05}) {
    const double w = profile.half_width_at(depth);
    EXPECT_TRUE(profile.contains(R - depth, w - 1e-9));
    EXPECT_FALSE(profile.contains(R - depth, w + 1e-9));
  }
}

// Degenerate profiles in closed form: the semicircular tip (r_f = T/2, α = 0) and
// the plain disc (r_f = 0, α = 0).
TEST(DiscCutterProfile, DegenerateShapesInClosedForm) {
  const DiscCutterProfile round(0.2, 0.02, 0.01, 0.0, 0.05);
  EXPECT_EQ(round.flat_half_width(), 0.0);
  for (const double theta : {-1.2, -0.3, 0.0, 0.7, kPi / 2}) {
    for (const double L : {0.0, 0.004, 0.01, 0.03}) {
      const ProfilePoint q = round.closest(0.19 + L * std::cos(theta), L * std::sin(theta));
      EXPECT_NEAR(q.distance, L - 0.01, 1e-15) << theta << " " << L;
    }
  }
  const DiscCutterProfile plain(0.2, 0.02, 0.0, 0.0, 0.05);
  EXPECT_NEAR(plain.closest(0.21, 0.0).distance, 0.01, 1e-16);
  EXPECT_NEAR(plain.closest(0.21, 0.02).distance, std::hypot(0.01, 0.01), 1e-16);  // off the corner
  EXPECT_NEAR(plain.closest(0.1, 0.0).distance, -0.01, 1e-16);                     // nearer the sides
  EXPECT_NEAR(plain.closest(0.195, 0.0).distance, -0.005, 1e-16);                  // nearer the tip
  EXPECT_NEAR(plain.closest(-0.1, 0.03).distance, 0.02, 1e-16);                    // through the axle
}

// (4) may_touch never rejects a sphere within radius + range, and rejects far ones.
TEST(DiscCutterTool, MayTouchIsConservativeAndRejectsFarSpheres) {
  for (const Shape& s : kShapes) {
    SCOPED_TRACE(s.label);
    const Eigen::Vector3d pivot(0.0, 0.05, 0.21);
    const DiscCutterTool tool("cutter", cutter_law(1e9, 0.5), pivot, s.profile());
    std::mt19937_64 random(17);
    std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
    std::size_t touching = 0, rejected = 0;
    for (int k = 0; k < 30000; ++k) {
      const Eigen::Vector3d c = pivot + Eigen::Vector3d(0.3 * u(random), 0.08 * u(random), 0.3 * u(random));
      const double radius = 0.0005 + 0.005 * pos(random), range = 0.002 * pos(random);
      const double d = tool.closest_point(c).distance;
      const bool may = tool.may_touch(c, radius, range);
      if (d < radius + range) {
        ASSERT_TRUE(may) << "distance " << d << " < " << radius + range << " at " << c.transpose();
        ++touching;
      }
      rejected += may ? 0 : 1;
      const Eigen::Vector3d r = c - pivot;
      const double rho = std::hypot(r.x(), r.z());
      if (d > 0) {
        ASSERT_LE(tool.profile().distance_lower_bound(rho, r.y()), d + 1e-15);
      }
    }
    EXPECT_GT(touching, 1000u);
    EXPECT_GT(rejected, 6000u);
    EXPECT_FALSE(tool.may_touch(pivot + Eigen::Vector3d(1.0, 0.0, 0.0), 0.005, 0.001));
    EXPECT_FALSE(tool.may_touch(pivot + Eigen::Vector3d(0.0, 0.5, 0.0), 0.005, 0.001));
    EXPECT_FALSE(tool.may_touch(pivot - Eigen::Vector3d(0.0, 0.0, s.radius + 0.0061), 0.005, 0.001));
    EXPECT_TRUE(tool.may_touch(pivot - Eigen::Vector3d(0.0, 0.0, s.radius + 0.0059), 0.005, 0.001));
  }
}

// (5) Bad profiles are refused with one sentence naming the field, the value and the range.
TEST(DiscCutterProfile, RefusesBadShapesNamingFieldValueAndRange) {
  const auto make = [](double R, double T, double rf, double a, double H) {
    return [=] { DiscCutterProfile(R, T, rf, a, H); };
  };
  std::string m = refusal(make(0.216, -0.019, 0.003, 0.35, 0.06));
  EXPECT_NE(m.find("tip width (m) = -0.019"), std::string::npos) << m;
  EXPECT_NE(m.find("greater than 0"), std::string::npos) << m;
  m = refusal(make(0.0, 0.019, 0.003, 0.35, 0.06));
  EXPECT_NE(m.find("disc cutter radius (m) = 0"), std::string::npos) << m;
  m = refusal(make(0.216, 0.019, 0.01, 0.35, 0.06));
  EXPECT_NE(m.find("tip fillet radius (m) = 0.01"), std::string::npos) << m;
  EXPECT_NE(m.find("at most half the tip width, 0.0095"), std::string::npos) << m;
  m = refusal(make(0.216, 0.019, -0.001, 0.35, 0.06));
  EXPECT_NE(m.find("tip fillet radius (m) = -0.001"), std::string::npos) << m;
  m = refusal(make(0.216, 0.019, 0.003, kPi / 2, 0.06));
  EXPECT_NE(m.find("flank half-angle (rad)"), std::string::npos) << m;
  EXPECT_NE(m.find("[0, 1.5707963267948966)"), std::string::npos) << m;
  m = refusal(make(0.216, 0.019, 0.003, -0.1, 0.06));
  EXPECT_NE(m.find("flank half-angle (rad) = -0.1"), std::string::npos) << m;
  m = refusal(make(0.216, 0.019, 0.003, 0.35, 0.3));
  EXPECT_NE(m.find("hub depth below the tip (m) = 0.3"), std::string::npos) << m;
  EXPECT_NE(m.find(", 0.216)"), std::string::npos) << m;
  m = refusal(make(0.216, 0.019, 0.003, 0.0, 0.002));  // inside the fillet (r_f (1 − sin 0) = 3 mm)
  EXPECT_NE(m.find("hub depth below the tip (m) = 0.002"), std::string::npos) << m;
  EXPECT_NE(m.find("(0.003, 0.216)"), std::string::npos) << m;
  m = refusal(make(std::nan(""), 0.019, 0.003, 0.35, 0.06));
  EXPECT_NE(m.find("radius (m) = NaN"), std::string::npos) << m;
  EXPECT_EQ(m.back(), '.');
  EXPECT_EQ(m.find('\n'), std::string::npos);
  refusal([] { DiscCutterTool("cutter", nullptr, Eigen::Vector3d::Zero(), k17Inch.profile()); });
}

// The presets make profiles: profile_from reads the cutter's SI fields.
TEST(DiscCutterTool, ProfileFromPreset) {
  tbmdem::models::DiscCutter cutter;
  cutter.name = "17-inch";
  cutter.diameter = 0.432;
  cutter.tip_width = 0.019;
  cutter.tip_fillet_radius = 0.003;
  cutter.flank_half_angle = 20.0 * kDeg;
  const DiscCutterProfile p = DiscCutterTool::profile_from(cutter);
  EXPECT_EQ(p.max_radius(), 0.216);
  EXPECT_EQ(p.tip_width(), 0.019);
  EXPECT_EQ(p.fillet_radius(), 0.003);
  EXPECT_EQ(p.flank_half_angle(), 20.0 * kDeg);
  EXPECT_EQ(p.hub_depth(), DiscCutterTool::kDefaultHubDepth);
  EXPECT_EQ(DiscCutterTool::profile_from(cutter, 0.04).hub_depth(), 0.04);
  cutter.diameter = 0.1;  // the smallest ring models accepts: the default hub shrinks to R/2
  EXPECT_EQ(DiscCutterTool::profile_from(cutter).hub_depth(), 0.025);
}

// (6) In the engine: a fixed sphere below a cutter that moves down at constant
// speed. Once they touch, the load on the cutter is the upward reaction (+z, F_N >
// 0, DESIGN.md "Frame and units") of magnitude k_n δ, k_n = E_c π r²/r for a
// sphere–boundary contact, δ = r − d at the pivot position of the step's force
// stage (the pivot advances after the forces). Then a sphere beside the tip,
// touching the flank on the +y side: the load is k_n δ along the engine's normal
// (the flank's inward normal), pushing the cutter down the axle (−y) and up.
// Frictionless (μ = 0) and undamped, so the load is exactly the elastic normal force.
TEST(DiscCutterTool, EngineReactionOfAPressedSphereIsKnTimesOverlap) {
  constexpr double kR = 0.005, kEc = 1e9, kSpeed = 0.05, kDt = 1e-6, kGap = 1e-4;
  const double kn = normal_stiffness(kEc, kR, kR);
  const DiscCutterProfile profile = k17Inch.profile();
  struct Case {
    const char* label;
    Eigen::Vector3d sphere;  // the cutter's axle starts at the origin
    double closing;          // gap closed per metre the cutter descends
  };
  // Below the tip, kGap under it; and off the +y flank 8 mm below the tip, kGap
  // along the flank's normal, at the bottom azimuth (e_ρ = −z).
  const double a = k17Inch.angle, depth = 0.008;
  const Vec2 q = Vec2(k17Inch.radius, k17Inch.tip_width / 2) + depth / std::cos(a) * Vec2(-std::cos(a), std::sin(a));
  const Vec2 c_flank = q + (kR + kGap) * Vec2(std::sin(a), std::cos(a));
  for (const Case& cs : {Case{"below the tip", {0, 0, -(kR + k17Inch.radius + kGap)}, 1.0},
                         Case{"beside the flank", {0, c_flank.y(), -c_flank.x()}, std::sin(a)}}) {
    SCOPED_TRACE(cs.label);
    SimulationOptions options;
    options.time_step = kDt;
    auto sim =
        std::make_unique<Simulation>(std::vector<SphereSpec>{make_sphere(cs.sphere, kR, kRockDensity, Motion::Fixed)},
                                     cutter_law(kEc, 0.0), options);
    auto cutter = std::make_unique<DiscCutterTool>("cutter", cutter_law(kEc, 0.0), Eigen::Vector3d::Zero(), profile);
    cutter->set_velocity({0, 0, -kSpeed});
    Boundary& b = sim->add_boundary(std::move(cutter));
    const auto steps_to_contact = std::size_t(kGap / cs.closing / (kSpeed * kDt));
    sim->run(steps_to_contact - 10);
    EXPECT_EQ(b.loads().force.norm(), 0.0);
    double worst = 0.0;
    std::size_t touching = 0;
    for (int k = 0; k < 3000; ++k) {  // to 0.15 mm overlap below the tip (2.4 kN), 0.05 mm at the flank
      sim->run(1);
      const Eigen::Vector3d at_force = b.pivot() - b.velocity() * kDt;
      const DiscCutterTool probe("probe", cutter_law(kEc, 0.0), at_force, profile);
      const SurfacePoint sp = probe.closest_point(cs.sphere);
      const double overlap = kR - sp.distance;
      const Eigen::Vector3d f = b.loads().force;
      if (overlap <= 0.0) {
        ASSERT_EQ(f.norm(), 0.0);
        continue;
      }
      ++touching;
      const Eigen::Vector3d expected = kn * overlap * sp.normal;  // on the cutter: along the normal into it
      ASSERT_GT(f.z(), 0.0);
      worst = std::max(worst, (f - expected).norm() / expected.norm());
      if (cs.sphere.y() > 0) {
        ASSERT_LT(f.y(), 0.0);
      } else {
        ASSERT_NEAR(f.y(), 0.0, 1e-9 * f.norm());
      }
      ASSERT_EQ(b.loads().contacts, 1u);
    }
    EXPECT_GT(touching, 2500u);
    EXPECT_LT(worst, 1e-9);
    std::printf("%s: %zu steps in contact, final F = (%.2f, %.2f, %.2f) N, max |F − k_n δ n|/|k_n δ| = %.1e\n",
                cs.label, touching, b.loads().force.x(), b.loads().force.y(), b.loads().force.z(), worst);
  }
}

// Rolling: translating at +x with ω = +v/R ŷ, the lowest point is at rest
// (v + ω × (−R ẑ) = (v − ωR) x̂ = 0), the top moves at 2v, the front point
// (pivot + R x̂) moves down at v. In the engine, a sphere pressed under the rolling
// cutter as the axle passes over it gathers almost no tangential spring, while the
// same pass without spin (sliding) drags it by k_t·v·t.
TEST(DiscCutterTool, RollingSpinLeavesTheLowestPointAtRest) {
  constexpr double kSpeed = 2.0;
  DiscCutterTool tool("cutter", cutter_law(1e9, 0.5), Eigen::Vector3d(0.1, 0.0, 0.21), k17Inch.profile());
  tool.set_rolling({kSpeed, 0.0, 0.0});
  EXPECT_GT(tool.angular_velocity().y(), 0.0);
  EXPECT_NEAR(tool.angular_velocity().y(), kSpeed / 0.216, 1e-12);
  EXPECT_LT(tool.surface_velocity(tool.lowest_point()).norm(), 1e-15);
  const double R = tool.radius();
  EXPECT_NEAR(
      (tool.surface_velocity(tool.pivot() + R * Eigen::Vector3d::UnitZ()) - Eigen::Vector3d(2 * kSpeed, 0, 0)).norm(),
      0.0, 1e-14);
  EXPECT_NEAR(
      (tool.surface_velocity(tool.pivot() + R * Eigen::Vector3d::UnitX()) - Eigen::Vector3d(kSpeed, 0, -kSpeed)).norm(),
      0.0, 1e-14);

  // Slow enough that sliding stays below the Coulomb limit: k_t v t ≈ 470 N < μ k_n δ ≈ 1570 N.
  constexpr double kR = 0.005, kEc = 1e9, kDt = 1e-6, kOverlap = 1e-4, kPass = 0.5;
  constexpr int kSteps = 200;  // the axle moves ±0.05 mm about the sphere
  double tangential[2] = {0.0, 0.0};
  for (const bool rolling : {true, false}) {
    SimulationOptions options;
    options.time_step = kDt;
    auto sim =
        std::make_unique<Simulation>(std::vector<SphereSpec>{make_sphere({0, 0, 0}, kR, kRockDensity, Motion::Fixed)},
                                     cutter_law(kEc, 1.0), options);
    auto cutter = std::make_unique<DiscCutterTool>("cutter", cutter_law(kEc, 1.0),
                                                   Eigen::Vector3d(-kPass * kDt * kSteps / 2, 0, kR + R - kOverlap),
                                                   k17Inch.profile());
    if (rolling)
      cutter->set_rolling({kPass, 0, 0});
    else
      cutter->set_velocity({kPass, 0, 0});
    Boundary& b = sim->add_boundary(std::move(cutter));
    sim->run(kSteps);
    const Eigen::Vector3d f = b.loads().force;
    EXPECT_GT(f.z(), 0.0);
    // The tangential part: the normal of the step's force stage (before the advance).
    const DiscCutterTool probe("probe", cutter_law(kEc, 1.0), b.pivot() - b.velocity() * kDt, k17Inch.profile());
    const Eigen::Vector3d n = probe.closest_point(Eigen::Vector3d::Zero()).normal;
    const Eigen::Vector3d ft = f - f.dot(n) * n;
    tangential[rolling ? 0 : 1] = ft.norm();
    if (!rolling) {
      EXPECT_LT(ft.x(), 0.0) << "sliding drags the cutter back (F_R > 0)";
    }
  }
  const double expected_drag = 0.3 * normal_stiffness(kEc, kR, kR) * kPass * kDt * (kSteps - 1);
  EXPECT_NEAR(tangential[1] / expected_drag, 1.0, 0.02);
  EXPECT_LT(tangential[0], 1e-6 * tangential[1]);
  std::printf("pass over a sphere: tangential load rolling %.3e N, sliding %.3e N (k_t v t = %.3e N)\n", tangential[0],
              tangential[1], expected_drag);
}

}  // namespace disc_cutter_test
