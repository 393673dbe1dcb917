#include "job_ranks.hpp"

#include <algorithm>
#include <memory>

namespace tbmdem::app {
namespace {
std::unique_ptr<distributed::RankGroup>& group() {
  static std::unique_ptr<distributed::RankGroup> g;
  return g;
}
}  // namespace

void start_job_ranks() {
  if (group()) return;
  group() = std::make_unique<distributed::RankGroup>();
  group()->silence_followers();
}

const distributed::RankGroup& job_ranks() {
  start_job_ranks();
  return *group();
}

int threads_per_rank(int threads) { return std::max(1, threads / job_ranks().ranks_on_this_machine()); }

}  // namespace tbmdem::app
