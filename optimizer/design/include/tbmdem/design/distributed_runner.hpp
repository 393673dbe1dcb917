#pragma once
// The CaseRunner for `mpirun -np K tbm sweep|optimize|design …`: rank r
// simulates the cases i ≡ r (mod K), each on `threads_per_rank` threads, and sends
// each result to rank 0 as it finishes; rank 0 hands it to the sink (the cache
// write) at once, and then every rank gets every result (distributed::evaluate_cases).
// A result is the same bits whichever rank computed it: the engine is deterministic
// for any thread count, and a result travels as its exact bytes.
//
// With a RankGroup of one (no launcher) it is a plain serial runner.

#include <functional>

#include "tbmdem/design/evaluation_batch.hpp"
#include "tbmdem/distributed/rank_group.hpp"

namespace tbmdem::design {

/// `progress` (if set) runs on rank 0 for every case, in the order results arrive.
CaseRunner distributed_runner(const distributed::RankGroup& ranks, int threads_per_rank,
                              std::function<void(const BatchProgress&)> progress = {});

/// A case's result as bytes and back (exact: the evaluation's JSON keeps every double's
/// shortest round-trip form; the force history is copied as it is in memory).
std::string serialize_case_result(const CaseResult& r);
CaseResult deserialize_case_result(const std::string& bytes);

}  // namespace tbmdem::design
