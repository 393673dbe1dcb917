#include "tbmdem/studies/study_runs.hpp"

#include <fstream>
#include <numeric>
#include <set>
#include <sstream>

#include "tbmdem/models/atomic_write.hpp"
#include "tbmdem/models/fnv1a.hpp"
#include "tbmdem/models/validation.hpp"
#include "tbmdem/scenes/linear_cutting_identity.hpp"

namespace tbmdem::dem {

std::vector<std::string> comma_words(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

nlohmann::ordered_json fidelity_run_json(const FidelityRun& r) {
  nlohmann::ordered_json j;
  j["knob"] = r.knob;
  j["setting"] = r.setting;
  j["seed"] = r.seed;
  j["particles"] = r.particles;
  j["steps"] = r.steps;
  j["wall_seconds"] = r.wall_seconds;
  j["cpu_seconds"] = r.cpu_seconds;
  j["values"] = r.values;
  return j;
}

FidelityRun fidelity_run_from_json(const nlohmann::json& j) {
  FidelityRun r;
  r.knob = j.at("knob").get<std::string>();
  r.setting = j.at("setting").get<std::string>();
  r.seed = j.at("seed").get<std::uint64_t>();
  r.particles = j.at("particles").get<std::size_t>();
  r.steps = j.at("steps").get<std::size_t>();
  r.wall_seconds = j.at("wall_seconds").get<double>();
  r.cpu_seconds = j.at("cpu_seconds").get<double>();
  r.values = j.at("values").get<std::vector<double>>();
  r.note = j.at("note").get<std::string>();
  return r;
}

SavedRuns::SavedRuns(std::filesystem::path dir, std::string name, std::string key, bool resume, StudyRunNotices notices)
    : dir_(std::move(dir)),
      name_(std::move(name)),
      key_(std::move(key)),
      resume_(resume),
      notices_(std::move(notices)) {}

std::filesystem::path SavedRuns::file(std::size_t k) const {
  return dir_ / (name_ + "-" + std::to_string(k) + ".json");
}

/// FNV-1a over the key, the index and the run as compact JSON: a run is read back only
/// when it is still what was written.
std::string SavedRuns::checksum(std::size_t k, const nlohmann::ordered_json& run) const {
  return models::fnv1a_hex(key_ + "\n" + std::to_string(k) + "\n" + run.dump());
}

std::optional<FidelityRun> SavedRuns::read(std::size_t k, std::size_t count) const {
  const auto path = file(k);
  if (!std::filesystem::exists(path)) return std::nullopt;
  std::ifstream in(path);
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(in, nullptr, false);
  if (j.is_discarded() || j.value("key", std::string()) != key_ || j.value("index", count) != k || !j.contains("run"))
    return std::nullopt;
  if (j.value("checksum", std::string()) != checksum(k, j.at("run"))) return std::nullopt;  // damaged
  try {  // a field missing (e.g. cpu_seconds, from an older program) or of the wrong type: not this run
    return fidelity_run_from_json(nlohmann::json(j.at("run")));
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

FidelityRun SavedRuns::get(std::size_t k, std::size_t count, const std::function<FidelityRun(std::size_t)>& run) const {
  const auto path = file(k);
  if (resume_ && std::filesystem::exists(path)) {
    if (const auto r = read(k, count)) {
      if (notices_.run) notices_.run(*r, k, count, " (done before: read from its file)");
      return *r;
    }
    if (notices_.rerun) notices_.rerun(path, k);
  }
  const FidelityRun r = run(k);
  nlohmann::ordered_json j;
  j["key"] = key_;
  j["index"] = k;
  nlohmann::ordered_json m = fidelity_run_json(r);
  m["note"] = r.note;
  j["run"] = m;
  j["checksum"] = checksum(k, j["run"]);
  std::filesystem::create_directories(dir_);
  write_file_atomically(path, j.dump(2) + "\n");
  if (notices_.run) notices_.run(r, k, count, "");
  return r;
}

std::vector<std::size_t> run_numbers(const std::string& text, std::size_t count) {
  const auto refuse = [&] {
    throw InputError("--runs = " + text + " is not allowed: it must be none or run numbers from 1 to " +
                     std::to_string(count) + " (this study has " + std::to_string(count) +
                     " runs), comma-separated, ranges low-high as 3-5.");
  };
  if (text == "none") return {};
  std::set<std::size_t> out;
  for (const auto& item : comma_words(text)) {
    const auto dash = item.find('-');
    const std::string first = item.substr(0, dash), last = dash == std::string::npos ? first : item.substr(dash + 1);
    const auto number = [&](const std::string& t) {
      if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos || t.size() > 9) refuse();
      const std::size_t v = std::stoul(t);
      if (v < 1 || v > count) refuse();
      return v;
    };
    const std::size_t a = number(first), b = number(last);
    if (b < a) refuse();
    for (std::size_t k = a; k <= b; ++k) out.insert(k - 1);
  }
  if (out.empty()) refuse();
  return {out.begin(), out.end()};
}

std::string run_ranges(const std::vector<std::size_t>& runs) {
  std::ostringstream s;
  for (std::size_t i = 0; i < runs.size();) {
    std::size_t j = i;
    while (j + 1 < runs.size() && runs[j + 1] == runs[j] + 1) ++j;
    s << (i ? "," : "") << runs[i] + 1;
    if (j > i) s << "-" << runs[j] + 1;
    i = j + 1;
  }
  return s.str();
}

FidelityRunMapper saved_runs_mapper(const std::optional<SavedRuns>& saved, const FidelityRunMapper& ranks,
                                    const std::optional<std::vector<std::size_t>>& only) {
  if (!saved) return ranks;
  return [saved, ranks, only](std::size_t count, const std::function<FidelityRun(std::size_t)>& run) {
    std::vector<std::size_t> make(count);
    std::iota(make.begin(), make.end(), std::size_t{0});
    if (only) make = *only;
    const auto one = [&](std::size_t i) { return saved->get(make[i], count, run); };
    std::vector<FidelityRun> made;
    if (ranks && !make.empty())
      made = ranks(make.size(), one);
    else
      for (std::size_t i = 0; i < make.size(); ++i) made.push_back(one(i));
    if (make.size() == count) return made;
    std::vector<std::optional<FidelityRun>> all(count);
    for (std::size_t i = 0; i < make.size(); ++i) all[make[i]] = made[i];
    StudyIncomplete incomplete;
    incomplete.count = count;
    incomplete.dir = saved->dir();
    for (std::size_t k = 0; k < count; ++k) {
      if (all[k] || (all[k] = saved->read(k, count))) continue;
      incomplete.missing.push_back(k);
      if (std::filesystem::exists(saved->file(k))) incomplete.other_inputs.push_back(k);
    }
    if (!incomplete.missing.empty()) throw incomplete;
    std::vector<FidelityRun> runs;
    for (auto& r : all) runs.push_back(std::move(*r));
    return runs;
  };
}

nlohmann::ordered_json cutting_study_settings(const CuttingFidelityOptions& o) {
  nlohmann::ordered_json j;
  j["spacing_m"] = o.reference.spacing;
  j["penetration_m"] = o.reference.penetration;
  nlohmann::ordered_json reference = nlohmann::ordered_json::object();  // the reference cut's identity rows
  const RunIdentity identity = linear_cutting_options_identity(o.reference);
  for (const auto& [key, value] : identity.rows()) reference[key] = value;
  j["reference"] = reference;
  j["reference_radius_m"] = o.reference_radius;
  j["radii_m"] = o.radii;
  j["safety_factors"] = o.safety_factors;
  j["speeds_m_s"] = o.speeds;
  j["dampings"] = o.dampings;
  j["margin_factors"] = o.margin_factors;
  j["vary_sleeping"] = o.vary_sleeping;
  j["steady_lengths_m"] = o.steady_lengths;
  j["seeds"] = o.seeds;
  return j;
}

nlohmann::ordered_json lab_study_settings(const LabFidelityOptions& o) {
  nlohmann::ordered_json j;
  j["particles_across"] = o.particles_across;
  j["strain_rate"] = o.strain_rate;
  j["seed"] = o.seed;
  j["resolutions"] = o.resolutions;
  j["strain_rates"] = o.strain_rates;
  j["seeds"] = o.seeds;
  return j;
}

std::string study_key(const std::string& code_version, const std::string& study, const std::vector<std::string>& args,
                      const nlohmann::ordered_json& settings, const std::vector<std::filesystem::path>& files) {
  static const std::set<std::string> ignored = {"--threads", "--json", "--out", "--resume", "--runs"};
  std::ostringstream key;
  key << code_version << "\nstudy " << study << "\n";
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string flag = args[k].substr(0, args[k].find('='));
    if (ignored.count(flag)) {
      const bool takes_value = flag != "--json" && flag != "--resume" && args[k].find('=') == std::string::npos;
      if (takes_value) ++k;  // and its value
      continue;
    }
    key << args[k] << "\n";
  }
  key << "settings " << settings.dump() << "\n";
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    std::ostringstream content;
    content << in.rdbuf();
    key << "file " << f.filename().string() << " " << models::fnv1a_64(content.str()) << "\n";
  }
  return key.str();
}

}  // namespace tbmdem::dem
