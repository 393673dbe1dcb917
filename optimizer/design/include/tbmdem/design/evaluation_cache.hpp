#pragma once
// The on-disk evaluation cache (DESIGN.md "Outputs"): one file per evaluation,
// <directory>/<key>.json, holding the canonical input and the result, and, for a DEM
// cut, its force history <key>.forces.csv. A rerun or a resumed study reads these
// instead of simulating again. Entries are written atomically (temporary file, then
// rename): a killed run leaves whole entries or none. An entry whose stored input
// differs from the request (a hash collision, a hand-edited file) is not used.

#include <filesystem>
#include <optional>
#include <vector>

#include "tbmdem/design/objective.hpp"

namespace tbmdem::design {

class EvaluationCache {
 public:
  /// The folder is created on the first store.
  explicit EvaluationCache(std::filesystem::path directory);

  const std::filesystem::path& directory() const { return directory_; }
  /// The stored evaluation (from_cache = true), or nothing.
  std::optional<Evaluation> find(const CanonicalCase& c) const;
  /// Writes the entry (and the history, when given) atomically.
  void store(const CanonicalCase& c, const Evaluation& e, const std::vector<dem::ForceSample>* history = nullptr) const;
  /// Where a key's entry and force history live (they may not exist).
  std::filesystem::path entry_file(const std::string& key) const;
  std::filesystem::path history_file(const std::string& key) const;
  /// A key's force history as its CSV text, when its entry is there and the text still
  /// matches the checksum the entry holds of it; nothing otherwise (absent or damaged).
  std::optional<std::string> history(const std::string& key) const;

 private:
  std::filesystem::path directory_;
};

/// An evaluation as the JSON text of a cache entry's "result", and back (exact).
std::string evaluation_to_text(const Evaluation& e);
Evaluation evaluation_from_text(const std::string& text);

/// The force history as CSV (pass, time_s, cutter_x_mm, normal_kN, rolling_kN, side_kN, ...),
/// the columns of `tbm cut`'s forces.csv.
std::string force_history_csv(const std::vector<dem::ForceSample>& history);

}  // namespace tbmdem::design
