#pragma once
// A study's runs kept and found again: each finished run in its own file (DIR/runs/
// NAME-K.json) with the key of the inputs that made it and a checksum of what it holds,
// the runs a share of the study makes (--runs: "1-3,7"), what is still missing, and the
// key itself (the code version, the flags, the settings they resolve to, the files
// read). A study killed part-way and started again reads the runs it finished; a file
// of other inputs, or damaged, is run again.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tbmdem/studies/cutting_fidelity_study.hpp"
#include "tbmdem/studies/fidelity_table.hpp"
#include "tbmdem/studies/lab_fidelity_study.hpp"

namespace tbmdem::dem {

/// What one run measured (the fields a run has before its table is finished; no note).
nlohmann::ordered_json fidelity_run_json(const FidelityRun& run);
/// The inverse of fidelity_run_json plus "note" (throws nlohmann::json::exception).
FidelityRun fidelity_run_from_json(const nlohmann::json& j);

/// What a study says of a run as it goes: `how` is "" (made) or " (done before: read from
/// its file)"; `rerun` names a file that held other inputs or was damaged.
struct StudyRunNotices {
  std::function<void(const FidelityRun&, std::size_t k, std::size_t count, const char* how)> run;
  std::function<void(const std::filesystem::path& file, std::size_t k)> rerun;
};

class SavedRuns {
 public:
  /// `dir`: DIR/runs; `name`: "fidelity" or "lab"; `key`: study_key's text.
  SavedRuns(std::filesystem::path dir, std::string name, std::string key, bool resume, StudyRunNotices notices = {});

  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path file(std::size_t k) const;
  /// Run k as its file holds it, when the file was made with these inputs and is intact.
  std::optional<FidelityRun> read(std::size_t k, std::size_t count) const;
  /// Run k: read from its file when resuming and the file holds it, else run and saved.
  FidelityRun get(std::size_t k, std::size_t count, const std::function<FidelityRun(std::size_t)>& run) const;

 private:
  std::string checksum(std::size_t k, const nlohmann::ordered_json& run) const;
  std::filesystem::path dir_;
  std::string name_, key_;
  bool resume_ = false;
  StudyRunNotices notices_;
};

/// A study made in part: the runs it made are kept, the table waits for the others.
struct StudyIncomplete : std::exception {
  std::vector<std::size_t> missing;       ///< 0-based: no file of these inputs yet
  std::vector<std::size_t> other_inputs;  ///< 0-based, of `missing`: a file is there, made with other inputs
  std::size_t count = 0;
  std::filesystem::path dir;
  const char* what() const noexcept override { return "the study is not complete"; }
};

/// The words of a comma list, empty ones left out: "a,,b" → {"a", "b"}.
std::vector<std::string> comma_words(const std::string& text);

/// The runs "1-3,5" names, 0-based ({0, 1, 2, 4}); "none": none. Checked against the
/// study's `count` runs; InputError naming --runs otherwise.
std::vector<std::size_t> run_numbers(const std::string& text, std::size_t count);
/// "1,3-5,9" from 0-based run indices: a value run_numbers takes back.
std::string run_ranges(const std::vector<std::size_t>& runs);

/// The runs go through `saved` (when set) and then through `ranks` (under mpirun; empty:
/// one after the other). With `only`, only those are made; the others are read from their
/// files, and when some are not there yet the study stops with StudyIncomplete.
FidelityRunMapper saved_runs_mapper(const std::optional<SavedRuns>& saved, const FidelityRunMapper& ranks,
                                    const std::optional<std::vector<std::size_t>>& only = std::nullopt);

/// What a cutting or a lab study's runs are made with, as its flags and preset resolve them.
nlohmann::ordered_json cutting_study_settings(const CuttingFidelityOptions& options);
nlohmann::ordered_json lab_study_settings(const LabFidelityOptions& options);

/// The key of a study's inputs: `code_version`, the study, its flags (those that change no
/// result left out: --threads, --json, --out, --resume, --runs), the settings they resolve
/// to (a preset's or a default's values, which a later program may change under the same
/// flags) and the contents of the files it reads.
std::string study_key(const std::string& code_version, const std::string& study, const std::vector<std::string>& args,
                      const nlohmann::ordered_json& settings, const std::vector<std::filesystem::path>& files);

}  // namespace tbmdem::dem
