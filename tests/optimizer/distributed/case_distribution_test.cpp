// One process (no launcher): every case once, in order, every result handed to the
// sink; a failing case ends the job with exit code 3 and a sentence naming it.
#include "tbmdem/distributed/case_distribution.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace tbmdem::distributed;

namespace {
std::string result_of(std::size_t i) {  // (not "r" + std::to_string: GCC 12's false -Wrestrict)
  std::string text = std::to_string(i * i);
  text.insert(text.begin(), 'r');
  return text;
}
}  // namespace

TEST(CaseDistribution, OneProcessEvaluatesEveryCaseOnceInOrder) {
  RankGroup ranks;
  EXPECT_EQ(ranks.size(), 1);
  EXPECT_TRUE(ranks.is_root());
  EXPECT_FALSE(ranks.uses_mpi());
  std::vector<std::size_t> evaluated, sunk;
  const auto results = evaluate_cases(
      ranks, 5,
      [&](std::size_t i) {
        evaluated.push_back(i);
        return result_of(i);
      },
      [&](std::size_t i, const std::string& text) {
        sunk.push_back(i);
        EXPECT_EQ(text, result_of(i));
      });
  EXPECT_EQ(results, (std::vector<std::string>{"r0", "r1", "r4", "r9", "r16"}));
  EXPECT_EQ(evaluated, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(sunk, evaluated);
  EXPECT_EQ(ranks.broadcast("text"), "text");
  EXPECT_TRUE(evaluate_cases(ranks, 0, [](std::size_t) { return std::string("x"); }).empty());
}

TEST(CaseDistribution, CasesGoRoundRobinOverTheRanks) {
  EXPECT_EQ(rank_of_case(0, 3), 0);
  EXPECT_EQ(rank_of_case(4, 3), 1);
  EXPECT_EQ(rank_of_case(5, 3), 2);
  EXPECT_EQ(rank_of_case(7, 1), 0);
}

TEST(CaseDistributionDeathTest, AFailingCaseEndsTheJobNamingTheError) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        RankGroup ranks;
        evaluate_cases(ranks, 3, [](std::size_t i) -> std::string {
          if (i == 1) throw std::invalid_argument("spacing S = 5 mm is not allowed");
          return "ok";
        });
      },
      ::testing::ExitedWithCode(3), "tbm: spacing S = 5 mm is not allowed");
}

TEST(CaseDistribution, OnlyOneGroupAtATime) {
  RankGroup ranks;
  EXPECT_THROW(RankGroup second, std::logic_error);
}
