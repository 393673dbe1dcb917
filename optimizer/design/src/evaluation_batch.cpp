#include "tbmdem/design/evaluation_batch.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <map>
#include <mutex>

#include "tbmdem/models/validation.hpp"

namespace tbmdem::design {

BatchShape batch_shape(std::size_t cases, int threads) {
  require_in_range("threads", threads, 1, 1024);
  BatchShape s;
  if (cases == 0) return s;
  s.concurrent = int(std::min<std::size_t>(cases, std::size_t(threads)));
  s.threads_per_case = threads / s.concurrent;
  return s;
}

CaseRunner local_runner(int threads, std::function<void(const BatchProgress&)> progress) {
  require_in_range("threads", threads, 1, 1024);
  return [threads, progress](const Objective& objective, std::span<const CanonicalCase> cases, const CaseSink& sink) {
    std::vector<CaseResult> results(cases.size());
    const BatchShape shape = batch_shape(cases.size(), threads);
    std::mutex report_mutex;
    std::size_t done = 0;
    auto run_one = [&](std::size_t i) {
      tbb::task_arena arena(shape.threads_per_case);
      results[i].evaluation = objective.evaluate(cases[i].at, &arena, &results[i].history);
      std::lock_guard lock(report_mutex);
      if (sink) sink(i, results[i]);
      if (progress) progress({++done, cases.size(), results[i].evaluation, shape.threads_per_case});
    };
    if (shape.concurrent <= 1) {
      for (std::size_t i = 0; i < cases.size(); ++i) run_one(i);
    } else {
      tbb::task_arena outer(shape.concurrent);
      outer.execute([&] {
        tbb::parallel_for(
            tbb::blocked_range<std::size_t>(0, cases.size(), 1),
            [&](const tbb::blocked_range<std::size_t>& r) {
              for (std::size_t i = r.begin(); i != r.end(); ++i) run_one(i);
            },
            tbb::simple_partitioner());
      });
    }
    return results;
  };
}

std::vector<Evaluation> evaluate_cases(const Objective& objective, std::span<const DesignCase> cases,
                                       const EvaluationCache* cache, const CaseRunner& runner) {
  std::vector<Evaluation> out(cases.size());
  if (!objective.fidelity().is_dem()) {
    for (std::size_t i = 0; i < cases.size(); ++i) out[i] = objective.evaluate(cases[i]);
    return out;
  }
  std::vector<CanonicalCase> missing;
  std::map<std::string, std::vector<std::size_t>> waiting;  // key -> positions in `cases`
  for (std::size_t i = 0; i < cases.size(); ++i) {
    CanonicalCase c = objective.canonical(cases[i]);
    auto [it, first] = waiting.try_emplace(c.key);
    it->second.push_back(i);
    if (!first) continue;
    if (cache) {
      if (auto hit = cache->find(c)) {
        out[i] = *hit;
        continue;
      }
    }
    missing.push_back(std::move(c));
  }
  // Each result goes to the cache the moment it is known, not at the end of the batch.
  const CaseSink store = [&](std::size_t k, const CaseResult& r) {
    if (cache) cache->store(missing[k], r.evaluation, &r.history);
  };
  const std::vector<CaseResult> ran = missing.empty() ? std::vector<CaseResult>{} : runner(objective, missing, store);
  if (ran.size() != missing.size())
    throw std::logic_error("evaluate_cases: the runner returned " + std::to_string(ran.size()) + " results for " +
                           std::to_string(missing.size()) + " cases");
  for (std::size_t k = 0; k < missing.size(); ++k) out[waiting[missing[k].key].front()] = ran[k].evaluation;
  // Repeated cases share the first one's result.
  for (const auto& [key, positions] : waiting)
    for (std::size_t j = 1; j < positions.size(); ++j) out[positions[j]] = out[positions.front()];
  return out;
}

}  // namespace tbmdem::design
