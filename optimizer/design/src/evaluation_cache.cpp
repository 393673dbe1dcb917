#include "tbmdem/design/evaluation_cache.hpp"

#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tbmdem/models/atomic_write.hpp"
#include "tbmdem/models/fnv1a.hpp"

namespace tbmdem::design {

namespace fs = std::filesystem;

namespace {

nlohmann::ordered_json to_json(const Evaluation& e) {
  nlohmann::ordered_json j;
  j["spacing_m"] = e.at.spacing;
  j["penetration_m"] = e.at.penetration;
  j["fidelity"] = e.fidelity;
  j["normal_N"] = e.normal;
  j["rolling_N"] = e.rolling;
  j["side_N"] = e.side;
  j["specific_energy_J_m3"] = e.specific_energy;
  j["normal_peak_N"] = e.normal_peak;
  j["unrelieved_normal_N"] = e.unrelieved_normal;
  j["unrelieved_rolling_N"] = e.unrelieved_rolling;
  j["particles"] = e.particles;
  j["steps"] = e.steps;
  j["wall_seconds"] = e.wall_seconds;
  return j;
}

Evaluation from_json(const nlohmann::json& j) {
  Evaluation e;
  e.at.spacing = j.at("spacing_m").get<double>();
  e.at.penetration = j.at("penetration_m").get<double>();
  e.fidelity = j.at("fidelity").get<std::string>();
  e.normal = j.at("normal_N").get<double>();
  e.rolling = j.at("rolling_N").get<double>();
  e.side = j.at("side_N").get<double>();
  e.specific_energy = j.at("specific_energy_J_m3").get<double>();
  e.normal_peak = j.at("normal_peak_N").get<double>();
  e.unrelieved_normal = j.at("unrelieved_normal_N").get<double>();
  e.unrelieved_rolling = j.at("unrelieved_rolling_N").get<double>();
  e.particles = j.at("particles").get<std::size_t>();
  e.steps = j.at("steps").get<std::size_t>();
  e.wall_seconds = j.at("wall_seconds").get<double>();
  return e;
}

}  // namespace

std::string evaluation_to_text(const Evaluation& e) { return to_json(e).dump(); }
Evaluation evaluation_from_text(const std::string& text) { return from_json(nlohmann::json::parse(text)); }

std::string force_history_csv(const std::vector<dem::ForceSample>& history) {
  std::ostringstream out;
  out << std::setprecision(8)
      << "pass,time_s,cutter_x_mm,normal_kN,rolling_kN,side_kN,broken_bonds,contacts,contact_dx_mm,contact_z_mm,"
         "spin_torque_kNm,spin_rad_s\n";
  for (const auto& s : history)
    out << s.pass << ',' << s.time << ',' << s.cutter_x * 1e3 << ',' << s.normal / 1e3 << ',' << s.rolling / 1e3 << ','
        << s.side / 1e3 << ',' << s.broken_bonds << ',' << s.contacts << ',' << s.contact_dx * 1e3 << ','
        << s.contact_z * 1e3 << ',' << s.spin_torque / 1e3 << ',' << s.spin << '\n';
  return out.str();
}

/// FNV-1a over an entry's input and its result as compact JSON: the result is used only
/// when its checksum still matches what was written.
static std::string entry_checksum(const std::string& input, const nlohmann::ordered_json& result) {
  return models::fnv1a_hex(input + "\n" + result.dump());
}

EvaluationCache::EvaluationCache(fs::path directory) : directory_(std::move(directory)) {}

fs::path EvaluationCache::entry_file(const std::string& key) const { return directory_ / (key + ".json"); }
fs::path EvaluationCache::history_file(const std::string& key) const { return directory_ / (key + ".forces.csv"); }

std::optional<Evaluation> EvaluationCache::find(const CanonicalCase& c) const {
  std::ifstream in(entry_file(c.key));
  if (!in) return std::nullopt;
  try {
    const nlohmann::ordered_json j = nlohmann::ordered_json::parse(in);
    if (j.at("input").get<std::string>() != c.input_json) return std::nullopt;
    // A damaged entry (its checksum does not match) is simulated again, never used.
    if (j.at("checksum").get<std::string>() != entry_checksum(c.input_json, j.at("result"))) return std::nullopt;
    Evaluation e = from_json(nlohmann::json(j.at("result")));
    e.key = c.key;
    e.from_cache = true;
    return e;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // unreadable: simulate again and overwrite it
  }
}

std::optional<std::string> EvaluationCache::history(const std::string& key) const {
  std::ifstream entry(entry_file(key)), csv(history_file(key), std::ios::binary);
  if (!entry || !csv) return std::nullopt;
  try {
    const nlohmann::ordered_json j = nlohmann::ordered_json::parse(entry);
    std::ostringstream text;
    text << csv.rdbuf();
    if (j.value("history_checksum", std::string()) != models::fnv1a_hex(text.str())) return std::nullopt;
    return text.str();
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

void EvaluationCache::store(const CanonicalCase& c, const Evaluation& e,
                            const std::vector<dem::ForceSample>* history) const {
  fs::create_directories(directory_);
  // The history first: an entry that exists always has its history beside it.
  const std::string csv = history ? force_history_csv(*history) : std::string();
  if (history) write_file_atomically(history_file(c.key), csv);
  nlohmann::ordered_json j;
  j["key"] = c.key;
  j["input"] = c.input_json;
  j["result"] = to_json(e);
  j["checksum"] = entry_checksum(c.input_json, j["result"]);
  if (history) j["history_checksum"] = models::fnv1a_hex(csv);
  write_file_atomically(entry_file(c.key), j.dump(1) + "\n");
}

}  // namespace tbmdem::design
