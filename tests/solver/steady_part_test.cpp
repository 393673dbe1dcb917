// The steady part of a pass (find_steady_part): where the moving average of F_N over one
// contact chord first and last reaches 80 % of its median while the cutter is wholly in
// the block. Against the closed form for a plateau, against the direct definition on noisy
// and unordered histories, and at the size of a 100x slow cut's history.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <utility>
#include <vector>

#include "tbmdem/scenes/linear_cutting.hpp"

namespace tbmdem::dem::steady_part_test {  // each suite in its own namespace: the suites are compiled in batches
namespace {

ForceSample sample_at(double x, double normal) {
  ForceSample s{};
  s.pass = 1;
  s.cutter_x = x;
  s.normal = normal;
  return s;
}

// The definition, written out directly (O(n^2)): the moving average over |x_q - x_k| <= chord/2,
// its median over the samples whose chord lies in the block, and the first and last sample
// at 80 % of it or more.
std::pair<std::size_t, std::size_t> steady_part_by_definition(const std::vector<ForceSample>& s, double chord,
                                                              double block_length) {
  const std::size_t n = s.size();
  std::vector<double> average(n);
  for (std::size_t k = 0; k < n; ++k) {
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t q = 0; q < n; ++q)
      if (std::abs(s[q].cutter_x - s[k].cutter_x) <= 0.5 * chord) sum += s[q].normal, ++count;
    average[k] = sum / double(count);
  }
  const auto inside = [&](std::size_t k) { return s[k].cutter_x >= 0.0 && s[k].cutter_x + chord <= block_length; };
  std::vector<double> in;
  for (std::size_t k = 0; k < n; ++k)
    if (inside(k)) in.push_back(average[k]);
  std::nth_element(in.begin(), in.begin() + in.size() / 2, in.end());
  const double level = 0.8 * in[in.size() / 2];
  std::size_t first = n, last = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (inside(k) && average[k] >= level) first = std::min(first, k), last = k + 1;
  return first < last ? std::pair{first, last} : std::pair<std::size_t, std::size_t>{0, 0};
}

// Samples k = -2h ... k_end at x = k dx (dx a power of two, so every difference of x is exact),
// F_N 1 kN on the plateau k in [p0, p1] and 0 elsewhere. With a chord of 2h samples the
// window holds 2h + 1 samples; a sample is steady when at least c = ceil(0.8 (2h + 1)) of
// its window lie on the plateau (the median is 1 kN: the plateau is most of the block):
// from k = c + p0 - h - 1 to k = p1 + h + 1 - c, and only where the chord ends in the
// block, x + 2h dx <= L. (Starting at -2h, the history holds every window in the block whole.)
struct Plateau {
  long h, p0, p1, k_end, block_samples;
  double dx;
  std::vector<ForceSample> samples() const {
    std::vector<ForceSample> s;
    s.reserve(std::size_t(k_end + 2 * h + 1));
    for (long k = -2 * h; k <= k_end; ++k) s.push_back(sample_at(double(k) * dx, k >= p0 && k <= p1 ? 1000.0 : 0.0));
    return s;
  }
  double chord() const { return 2.0 * double(h) * dx; }
  double block_length() const { return double(block_samples) * dx; }
  std::pair<std::size_t, std::size_t> closed_form() const {
    const long c = long(std::ceil(0.8 * double(2 * h + 1)));
    const long first = c + p0 - h - 1, last = std::min(p1 + h + 1 - c, block_samples - 2 * h);
    return {std::size_t(first + 2 * h), std::size_t(last + 2 * h + 1)};  // indices into samples(), from k = -2h
  }
};

TEST(SteadyPart, PlateauMatchesTheClosedForm) {
  // h = 8: a 17-sample window, c = 14: steady from k = 15 to k = 95 (indices 31 ... 111).
  const Plateau falls{8, 10, 100, 150, 128, std::ldexp(1.0, -10)};
  EXPECT_EQ(falls.closed_form(), (std::pair<std::size_t, std::size_t>{31, 112}));
  EXPECT_EQ(find_steady_part(falls.samples(), falls.chord(), falls.block_length()), falls.closed_form());
  // A plateau past the block's end: the steady part ends where the chord reaches the end,
  // k + 16 <= 128.
  const Plateau cut_off{8, 10, 200, 220, 128, std::ldexp(1.0, -10)};
  EXPECT_EQ(cut_off.closed_form(), (std::pair<std::size_t, std::size_t>{31, 129}));
  EXPECT_EQ(find_steady_part(cut_off.samples(), cut_off.chord(), cut_off.block_length()), cut_off.closed_form());
  // Fewer than three samples: the whole history is returned; no sample inside the block: none.
  EXPECT_EQ(find_steady_part({sample_at(0.0, 1.0), sample_at(0.1, 1.0)}, 0.01, 1.0),
            (std::pair<std::size_t, std::size_t>{0, 2}));
  EXPECT_EQ(find_steady_part({sample_at(-0.3, 1.0), sample_at(-0.2, 1.0), sample_at(-0.1, 1.0)}, 0.01, 1.0),
            (std::pair<std::size_t, std::size_t>{0, 0}));
}

// Noisy histories with uneven spacing, in the cutter's order, reversed, with neighbours
// swapped, with every position taken twice (ties in x) and shuffled: the same range as the
// definition's. Reversed, the range is the mirror of the ordered one's, which a search that
// ignored the order would not find.
TEST(SteadyPart, NoisyAndUnorderedHistoriesAgreeWithTheDefinition) {
  std::mt19937_64 random(20261214);
  std::uniform_real_distribution<double> step(0.2e-3, 1.8e-3), noise(-400.0, 400.0);
  std::bernoulli_distribution coin(0.5);
  for (int history = 0; history < 10; ++history) {
    const int order = history % 5;  // 0 ordered, 1 reversed, 2 neighbours swapped, 3 ties, 4 shuffled
    std::vector<ForceSample> s;
    double x = -0.03;
    for (int k = 0; k < 1500; ++k) {
      const double load = x < 0.0 ? 0.0 : std::min(1.0, x / 0.02) * (x > 0.9 ? 0.3 : 1.0);  // entry ramp, exit drop
      s.push_back(sample_at(x, 2000.0 * load + noise(random)));
      if (order == 3) s.push_back(sample_at(x, 2000.0 * load + noise(random)));
      x += step(random);
    }
    const double chord = 0.015 + 0.005 * history, length = 1.0;
    const auto ordered = steady_part_by_definition(s, chord, length);
    if (order == 1) std::reverse(s.begin(), s.end());
    if (order == 2) {
      for (std::size_t k = 0; k + 1 < s.size(); k += 2)
        if (coin(random)) std::swap(s[k], s[k + 1]);
    }
    if (order == 4) std::shuffle(s.begin(), s.end(), random);
    const auto expected = steady_part_by_definition(s, chord, length);
    ASSERT_LT(expected.first, expected.second) << history;
    if (order == 1) {
      EXPECT_EQ(expected, (std::pair{s.size() - ordered.second, s.size() - ordered.first}));
    }
    EXPECT_EQ(find_steady_part(s, chord, length), expected) << "history " << history;
  }
}

// A 100x slow cut's pass has millions of samples (74 M steps / 20): the search must not
// grow with their square (the direct definition would take about 10^12 operations here).
TEST(SteadyPart, AMillionSamplesWithWideWindows) {
  const Plateau slow{5000, 10, 750'000, 1'000'000, 950'000, std::ldexp(1.0, -24)};  // 10,001-sample window
  // c = 8,001: steady from k = 3,010 to k = 747,000, indices from k = -10,000.
  EXPECT_EQ(slow.closed_form(), (std::pair<std::size_t, std::size_t>{13'010, 757'001}));
  EXPECT_EQ(find_steady_part(slow.samples(), slow.chord(), slow.block_length()), slow.closed_form());
}

}  // namespace
}  // namespace tbmdem::dem::steady_part_test
