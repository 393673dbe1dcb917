#include "tbmdem/distributed/case_distribution.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>

#ifdef TBMDEM_WITH_MPI
#include <mpi.h>
#endif

namespace tbmdem::distributed {
namespace {

[[noreturn]] void fail(const RankGroup& ranks, std::size_t i, const std::exception& e) {
  const std::string where = ranks.size() > 1 ? " (" + ranks.label() + ", case " + std::to_string(i) + ")" : "";
  ranks.report_error(std::string("tbm: ") + e.what() + where);
  ranks.abort(3);
}

#ifdef TBMDEM_WITH_MPI
constexpr int kResultTag = 7301;

/// One result message: the case index (8 bytes) and the text.
void send_result(std::size_t i, const std::string& text) {
  std::string message(sizeof(std::uint64_t) + text.size(), '\0');
  const std::uint64_t index = i;
  std::memcpy(message.data(), &index, sizeof index);
  std::memcpy(message.data() + sizeof index, text.data(), text.size());
  MPI_Send(message.data(), int(message.size()), MPI_CHAR, 0, kResultTag, MPI_COMM_WORLD);
}

/// Receives one result (blocking when `wait`, else only if one has arrived).
bool receive_result(bool wait, std::size_t& i, std::string& text) {
  MPI_Status status;
  if (wait) {
    MPI_Probe(MPI_ANY_SOURCE, kResultTag, MPI_COMM_WORLD, &status);
  } else {
    int arrived = 0;
    MPI_Iprobe(MPI_ANY_SOURCE, kResultTag, MPI_COMM_WORLD, &arrived, &status);
    if (!arrived) return false;
  }
  int bytes = 0;
  MPI_Get_count(&status, MPI_CHAR, &bytes);
  std::string message(std::size_t(bytes), '\0');
  MPI_Recv(message.data(), bytes, MPI_CHAR, status.MPI_SOURCE, kResultTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  std::uint64_t index = 0;
  std::memcpy(&index, message.data(), sizeof index);
  i = std::size_t(index);
  text = message.substr(sizeof index);
  return true;
}
#endif

}  // namespace

std::vector<std::string> evaluate_cases(const RankGroup& ranks, std::size_t n, const CaseEvaluator& evaluate,
                                        const CaseResultSink& on_result) {
  const int k = ranks.size(), r = ranks.rank();
  std::vector<std::string> results(n);
  std::vector<bool> known(ranks.is_root() ? n : 0, false);
  std::size_t received = 0;
  auto keep = [&](std::size_t i, std::string text) {
    if (on_result) on_result(i, text);
    results[i] = std::move(text);
    known[i] = true;
    ++received;
  };
#ifdef TBMDEM_WITH_MPI
  auto take_arrived = [&](bool wait) {
    std::size_t i = 0;
    std::string text;
    while (receive_result(wait, i, text)) {
      if (i < n && !known[i]) keep(i, std::move(text));
      if (wait) return;
    }
  };
#endif
  for (std::size_t i = std::size_t(r); i < n; i += std::size_t(k)) {
    std::string text;
    try {
      text = evaluate(i);
    } catch (const std::exception& e) {
      fail(ranks, i, e);
    }
    if (ranks.is_root()) {
      keep(i, std::move(text));
#ifdef TBMDEM_WITH_MPI
      if (k > 1) take_arrived(false);  // write what the others finished meanwhile
#endif
    } else {
#ifdef TBMDEM_WITH_MPI
      send_result(i, text);
#endif
    }
  }
#ifdef TBMDEM_WITH_MPI
  if (ranks.is_root())
    while (received < n) take_arrived(true);
#endif
  if (ranks.size() > 1)
    for (auto& result : results) result = ranks.broadcast(result);  // every rank continues with the same results
  return results;
}

}  // namespace tbmdem::distributed
