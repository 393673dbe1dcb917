// Evaluates 11 cases whose results depend only on the case (some take longer than
// others, so results arrive at rank 0 out of order) and prints, on rank 0, every
// result in case order and then the order `on_result` saw. Run alone and under
// mpirun: the first part must be the same bytes.
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "tbmdem/distributed/case_distribution.hpp"

int main() {
  tbmdem::distributed::RankGroup ranks;
  std::string arrival;
  const auto results = tbmdem::distributed::evaluate_cases(
      ranks, 11,
      [](std::size_t i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(i % 3 == 0 ? 40 : 5));
        double x = 1.0;
        for (std::size_t k = 0; k < 1000 * (i + 1); ++k) x = x * 1.0000001 + 1e-9 * double(k);
        char text[64];
        std::snprintf(text, sizeof text, "case %zu: %.17g", i, x);
        return std::string(text);
      },
      [&](std::size_t i, const std::string&) {
        arrival += ' ';
        arrival += std::to_string(i);
      });
  // Every rank holds every result; each prints a digest so the test can compare them.
  std::string all;
  for (const auto& r : results) all += r + "\n";
  const std::string root_view = ranks.broadcast(all);
  if (root_view != all) {
    std::fprintf(stderr, "rank %d holds other results than rank 0\n", ranks.rank());
    return 1;
  }
  if (ranks.is_root()) {
    std::printf("%s", all.c_str());
    std::printf("ranks %d\n", ranks.size());
    std::fprintf(stderr, "arrival order:%s\n", arrival.c_str());
  }
  return 0;
}
