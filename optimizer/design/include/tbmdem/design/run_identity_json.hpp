#pragma once
// A run's identity (engine/run_identity.hpp) as JSON, for the records that key on it:
// an evaluation's cache entry (objective.cpp) and a cutting study's settings (tbm
// study). Rows in their order, values as the identity writes them (exact text).

#include <nlohmann/json.hpp>

#include "tbmdem/engine/run_identity.hpp"

namespace tbmdem::design {

nlohmann::ordered_json run_identity_json(const dem::RunIdentity& identity);

}  // namespace tbmdem::design
