// Cutterhead layout: cutter count against D/(2S), track radii, balance, head loads.
#include "tbmdem/models/cutterhead_layout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "model_fixtures.hpp"

using namespace tbmdem::models;
using namespace tbmdem::models::testing;

namespace {
double gauge_sum(int n, double q) {  // Σ_{j=1..n} q^j
  double s = 0.0, p = 1.0;
  for (int j = 0; j < n; ++j) s += (p *= q);
  return s;
}
}  // namespace

TEST(CutterheadLayout, EightMetreHeadAt80MillimetresByHand) {
  // D = 8 m, S = 0.080 m, automatic N_g = round(8 m / 1 m) = 8, q = 0.8:
  //   Σ q^j (j = 1..8) = 0.8·(1 − 0.8^8)/(1 − 0.8) = 4·(1 − 0.16777216) = 3.32891136
  //   W = 0.080 · 3.32891136 = 0.266313 m
  //   K = round((4 − 0.266313)/0.080) = round(46.671) = 47 tracks: 4 centre + 43 face
  //   λ = (4 − 47·0.080)/0.266313 = 0.24/0.266313 = 0.901194
  //   N_c = 47 + 8 = 55, against D/(2S) = 8/0.16 = 50 face tracks.
  const CutterheadLayout layout = make_cutterhead_layout(8.0, 0.080);
  EXPECT_EQ(layout.cutters.size(), 55u);
  EXPECT_EQ(layout.count(CutterRole::Centre), 4u);
  EXPECT_EQ(layout.count(CutterRole::Face), 43u);
  EXPECT_EQ(layout.count(CutterRole::Gauge), 8u);
  for (std::size_t k = 0; k < 47; ++k) EXPECT_DOUBLE_EQ(layout.cutters[k].radius, double(k + 1) * 0.080);
  // First gauge cutter: 3.76 + λ·S·q = 3.76 + 0.901194·0.080·0.8 = 3.817676 m.
  EXPECT_NEAR(layout.cutters[47].radius, 3.817676, 1e-6);
  EXPECT_EQ(layout.cutters.back().radius, 4.0);
  // Σ r = S·(1 + ... + 47) + gauge radii = 0.08·1128 + Σ gauge = 90.24 + Σ gauge.
  double gauge_radii = 0.0;
  for (std::size_t k = 47; k < 55; ++k) gauge_radii += layout.cutters[k].radius;
  EXPECT_NEAR(layout.sum_of_radii(), 90.24 + gauge_radii, 1e-9);
}

TEST(CutterheadLayout, CutterCountFollowsDiameterOverTwiceTheSpacing) {
  for (const double D : {2.0, 3.5, 6.2, 8.0, 10.0, 14.4}) {
    for (const double S : {0.050, 0.065, 0.080, 0.090, 0.100, 0.120}) {
      SCOPED_TRACE("D " + std::to_string(D) + " S " + std::to_string(S));
      const CutterheadLayout layout = make_cutterhead_layout(D, S);
      const int gauge = automatic_gauge_cutters(D);
      const double width = S * gauge_sum(gauge, 0.8);
      const double tracks = double(layout.count(CutterRole::Centre) + layout.count(CutterRole::Face));
      // Tracks fill the face inside the gauge zone: K = (D/2 − W)/S within rounding.
      EXPECT_LE(std::abs(tracks - (D / 2.0 - width) / S), 1.0);
      EXPECT_EQ(layout.count(CutterRole::Gauge), std::size_t(gauge));
      // N_c = D/(2S) − W/S + N_g, within one cutter.
      EXPECT_LE(std::abs(double(layout.cutters.size()) - (D / (2.0 * S) - width / S + gauge)), 1.0);
    }
  }
}

TEST(CutterheadLayout, TracksAndGaugeRadiiAreOrdered) {
  const CutterheadLayout layout = make_cutterhead_layout(6.2, 0.085);
  double previous = 0.0, previous_gap = INFINITY;
  bool in_gauge = false;
  for (const auto& c : layout.cutters) {
    EXPECT_GT(c.radius, previous);
    EXPECT_GE(c.angle, 0.0);
    EXPECT_LT(c.angle, 2.0 * units::kPi);
    if (c.role == CutterRole::Gauge) {
      const double gap = c.radius - previous;
      if (in_gauge) {
        EXPECT_LT(gap, previous_gap) << "gauge spacing closes up towards the rim";
      }
      EXPECT_LE(gap, 0.085 * (1.0 + 1e-12));
      EXPECT_GT(c.tilt, 0.0);
      previous_gap = gap;
      in_gauge = true;
    } else {
      EXPECT_FALSE(in_gauge) << "gauge cutters are outermost";
      EXPECT_EQ(c.tilt, 0.0);
    }
    previous = c.radius;
  }
  EXPECT_EQ(layout.cutters.back().radius, 3.1);
  EXPECT_DOUBLE_EQ(layout.cutters.back().tilt, units::from_deg(60.0));
}

TEST(CutterheadLayout, SymmetricLayoutIsBalanced) {
  // Cutters in diametrically opposed pairs with equal tilts: the in-plane forces
  // and the overturning moments cancel pair by pair, whatever the loads.
  std::vector<CutterPosition> cutters;
  for (int k = 1; k <= 12; ++k) {
    const double theta = 0.7 * k;
    const double tilt = k > 10 ? units::from_deg(30.0 + k) : 0.0;
    cutters.push_back({CutterRole::Face, 0.25 * k, theta, tilt});
    cutters.push_back({CutterRole::Face, 0.25 * k, theta + units::kPi, tilt});
  }
  const CutterLoads loads{units::from_kN(200.0), units::from_kN(25.0), units::from_kN(-7.0)};
  const HeadLoads h = head_loads(cutters, loads);
  EXPECT_NEAR(h.in_plane_force.norm(), 0.0, 1e-9);
  EXPECT_NEAR(h.overturning_moment.norm(), 0.0, 1e-8);
  // Torque = Σ r F_R = 2·0.25·(1 + ... + 12)·25 kN = 2·0.25·78·25 = 975 kN·m.
  EXPECT_NEAR(units::to_kNm(h.torque), 975.0, 1e-9);
}

TEST(CutterheadLayout, OneCutterByHand) {
  // r = 2 m, θ = 90°, upright: r̂ = (0, 1), t̂ = (−1, 0). F_N = 200, F_R = 20, F_S = 5 kN:
  //   F = −200 ẑ − 20·t̂ + 5·r̂ = (20, 5, −200) kN
  //   M = (0, 2, 0) × (20, 5, −200) = (2·(−200) − 0·5, 0·20 − 0·(−200), 0·5 − 2·20) = (−400, 0, −40) kN·m
  std::vector<CutterPosition> one{{CutterRole::Face, 2.0, units::kPi / 2.0, 0.0}};
  HeadLoads h = head_loads(one, CutterLoads{200e3, 20e3, 5e3});
  EXPECT_NEAR(h.in_plane_force.x(), 20e3, 1e-9);
  EXPECT_NEAR(h.in_plane_force.y(), 5e3, 1e-9);
  EXPECT_NEAR(h.axial_force, 200e3, 1e-9);
  EXPECT_NEAR(h.overturning_moment.x(), -400e3, 1e-9);
  EXPECT_NEAR(h.overturning_moment.y(), 0.0, 1e-9);
  EXPECT_NEAR(h.torque, 40e3, 1e-9);

  // A gauge cutter at r = 4 m, θ = 0, tilted 60°, F_N = 100 kN, F_R = 10 kN:
  //   F = 100·(−cos 60° ẑ − sin 60° r̂) − 10·t̂ = (−86.6025, −10, −50) kN
  //   M = (4, 0, 0) × F = (0, −4·(−50), 4·(−10)) = (0, 200, −40) kN·m
  one = {{CutterRole::Gauge, 4.0, 0.0, units::from_deg(60.0)}};
  h = head_loads(one, CutterLoads{100e3, 10e3, 0.0});
  EXPECT_NEAR(h.in_plane_force.x(), -86602.54, 0.01);
  EXPECT_NEAR(h.in_plane_force.y(), -10e3, 1e-9);
  EXPECT_NEAR(h.axial_force, 50e3, 1e-9);
  EXPECT_NEAR(h.overturning_moment.y(), 200e3, 1e-6);
  EXPECT_NEAR(h.torque, 40e3, 1e-9);
}

TEST(CutterheadLayout, GeneratedLayoutsAreBalanced) {
  const CutterLoads loads{units::from_kN(215.0), units::from_kN(25.5), 0.0};
  for (const double D : {3.0, 6.2, 8.0, 11.0}) {
    for (const double S : {0.060, 0.075, 0.080, 0.090, 0.110}) {
      for (const int gauge : {4, 7, 8}) {
        SCOPED_TRACE("D " + std::to_string(D) + " S " + std::to_string(S) + " gauge " + std::to_string(gauge));
        LayoutOptions o;
        o.gauge_cutters = gauge;
        const CutterheadLayout layout = make_cutterhead_layout(D, S, o);
        const HeadLoads h = head_loads(layout.cutters, loads);
        // Opposed pairs and 120° triples cancel the rolling forces, and equal tilts
        // within a gauge group cancel the radial pushes: no net in-plane force.
        EXPECT_LT(h.in_plane_force.norm(), 1e-9 * loads.normal * double(layout.cutters.size()));
        // Overturning moment: well under one cutter's F_N at the rim.
        EXPECT_LT(h.overturning_moment.norm(), 0.25 * loads.normal * D / 2.0);
        EXPECT_NEAR(h.torque, loads.rolling * layout.sum_of_radii(), 1e-9 * h.torque);
      }
    }
  }
}

TEST(CutterheadLayout, CentreBlockOfFourIsBalancedOnItsOwn) {
  // Thue–Morse sides 0, π, π, 0 on tracks S, 2S, 3S, 4S: Σ r e^{iθ} = S·(1 − 2 − 3 + 4) = 0.
  const CutterheadLayout layout = make_cutterhead_layout(8.0, 0.080);
  std::vector<CutterPosition> centre(layout.cutters.begin(), layout.cutters.begin() + 4);
  for (const auto& c : centre) EXPECT_EQ(c.role, CutterRole::Centre);
  const HeadLoads h = head_loads(centre, CutterLoads{200e3, 25e3, 0.0});
  EXPECT_NEAR(h.in_plane_force.norm(), 0.0, 1e-9);
  EXPECT_NEAR(h.overturning_moment.norm(), 0.0, 1e-9);
}

TEST(CutterheadLayout, IsDeterministic) {
  const auto a = make_cutterhead_layout(6.2, 0.080);
  const auto b = make_cutterhead_layout(6.2, 0.080);
  ASSERT_EQ(a.cutters.size(), b.cutters.size());
  for (std::size_t k = 0; k < a.cutters.size(); ++k) EXPECT_EQ(a.cutters[k].angle, b.cutters[k].angle);
}

TEST(CutterheadLayout, RefusesASpacingTheHeadCannotHold) {
  // D = 1 m with 4 centre and 4 gauge cutters: W = S·(0.8 + 0.64 + 0.512 + 0.4096) = 2.3616·S.
  // At S = 85 mm: (0.5 − 0.2007)/0.085 = 3.52 rounds to 4 tracks, and the first gauge
  // gap 0.5 − 4·0.085 = 0.16 m is above W/2 = 0.100 m: 4 tracks fit. At 86 mm:
  // (0.5 − 0.2031)/0.086 = 3.45 rounds to 3 tracks, too few.
  const std::string m = input_error([&] { make_cutterhead_layout(1.0, 0.200); });
  EXPECT_EQ(m,
            "spacing_mm (cutter spacing) = 200 is not allowed for a 1 m head with 4 centre and 4 gauge cutters: it "
            "must be at most 85 mm, so that at least 4 track(s) fit inside the gauge zone.");
  EXPECT_NO_THROW(make_cutterhead_layout(1.0, 0.085));
  EXPECT_THROW(make_cutterhead_layout(1.0, 0.086), tbmdem::InputError);
  EXPECT_EQ(input_error([&] { make_cutterhead_layout(8.0, 0.0); }),
            "spacing_mm (cutter spacing) = 0 is not allowed: it must be finite and greater than 0.");
  EXPECT_EQ(input_error([&] { make_cutterhead_layout(0.1, 0.08); }),
            "diameter_m (cutterhead diameter) = 0.1 is not allowed: it must be in [0.5, 25].");
}

TEST(CutterheadLayout, RefusesOptionsOutsideTheirRange) {
  LayoutOptions o;
  o.gauge_cutters = 0;
  EXPECT_EQ(input_error([&] { o.validate(); }),
            "gauge_cutters (gauge cutter count) = 0 is not allowed: it must be in [1, 30].");
  o = {};
  o.centre_cutters = -1;
  EXPECT_EQ(input_error([&] { o.validate(); }),
            "centre_cutters (centre cutter count) = -1 is not allowed: it must be in [0, 64].");
  o = {};
  o.gauge_spacing_ratio = 1.5;
  EXPECT_EQ(input_error([&] { o.validate(); }),
            "gauge_spacing_ratio (ratio of successive gauge spacings) = 1.5 is not allowed: it must be in [0.5, 1].");
  o = {};
  o.max_gauge_tilt = units::from_deg(80.0);
  const std::string tilt = input_error([&] { o.validate(); });
  EXPECT_NE(tilt.find("max_gauge_tilt_deg (tilt of the outermost gauge cutter) = 80"), std::string::npos) << tilt;
  EXPECT_EQ(input_error([&] {
              std::vector<CutterPosition> two(2);
              std::vector<CutterLoads> one(1);
              head_loads(two, one);
            }),
            "loads has 1 entries, which is not allowed: it must have 2, one per cutter.");
}
