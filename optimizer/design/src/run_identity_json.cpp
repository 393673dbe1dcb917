#include "tbmdem/design/run_identity_json.hpp"

namespace tbmdem::design {

nlohmann::ordered_json run_identity_json(const dem::RunIdentity& identity) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [key, value] : identity.rows()) j[key] = value;
  return j;
}

}  // namespace tbmdem::design
