#include "tbmdem/design/distributed_runner.hpp"

#include <tbb/task_arena.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>

#include "tbmdem/design/evaluation_cache.hpp"
#include "tbmdem/distributed/case_distribution.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::design {

static_assert(std::is_trivially_copyable_v<dem::ForceSample>, "force samples travel as their bytes");

std::string serialize_case_result(const CaseResult& r) {
  const std::string evaluation = evaluation_to_text(r.evaluation);
  const std::uint64_t length = evaluation.size();
  std::string bytes(sizeof length + evaluation.size() + r.history.size() * sizeof(dem::ForceSample), '\0');
  std::memcpy(bytes.data(), &length, sizeof length);
  std::memcpy(bytes.data() + sizeof length, evaluation.data(), evaluation.size());
  if (!r.history.empty())
    std::memcpy(bytes.data() + sizeof length + evaluation.size(), r.history.data(),
                r.history.size() * sizeof(dem::ForceSample));
  return bytes;
}

CaseResult deserialize_case_result(const std::string& bytes) {
  std::uint64_t length = 0;
  if (bytes.size() < sizeof length) throw std::runtime_error("a case result message is truncated");
  std::memcpy(&length, bytes.data(), sizeof length);
  const std::size_t rest = bytes.size() - sizeof length;
  if (length > rest || (rest - length) % sizeof(dem::ForceSample) != 0)
    throw std::runtime_error("a case result message is damaged");
  CaseResult r;
  r.evaluation = evaluation_from_text(bytes.substr(sizeof length, length));
  r.history.resize((rest - length) / sizeof(dem::ForceSample));
  if (!r.history.empty())
    std::memcpy(r.history.data(), bytes.data() + sizeof length + length, r.history.size() * sizeof(dem::ForceSample));
  return r;
}

CaseRunner distributed_runner(const distributed::RankGroup& ranks, int threads_per_rank,
                              std::function<void(const BatchProgress&)> progress) {
  require_in_range("threads", threads_per_rank, 1, 1024);
  return [&ranks, threads_per_rank, progress](const Objective& objective, std::span<const CanonicalCase> cases,
                                              const CaseSink& sink) {
    // Every rank must be working on the same batch: rank 0's keys decide.
    std::string keys;
    for (const auto& c : cases) keys += c.key + "\n";
    if (ranks.broadcast(keys) != keys)
      throw std::logic_error("the ranks disagree on the cases to simulate (the cache changed under a rank?)");
    std::size_t done = 0;
    const auto texts = distributed::evaluate_cases(
        ranks, cases.size(),
        [&](std::size_t i) {
          tbb::task_arena arena(threads_per_rank);
          CaseResult r;
          r.evaluation = objective.evaluate(cases[i].at, &arena, &r.history);
          return serialize_case_result(r);
        },
        [&](std::size_t i, const std::string& text) {
          const CaseResult r = deserialize_case_result(text);
          if (sink) sink(i, r);
          if (progress) progress({++done, cases.size(), r.evaluation, threads_per_rank});
        });
    std::vector<CaseResult> results;
    results.reserve(texts.size());
    for (const auto& t : texts) results.push_back(deserialize_case_result(t));
    return results;
  };
}

}  // namespace tbmdem::design
