#pragma once
// The built-in contact laws and the registry that names them: include this to build a
// law by name (make_contact_law) or by its pieces (make_elastic_brittle_law, …). Each
// law is one file pair beside this header; the step loop never names a law.

#include "tbmdem/laws/elastic_brittle_bond.hpp"
#include "tbmdem/laws/flat_joint.hpp"
#include "tbmdem/laws/frictional_contact.hpp"
#include "tbmdem/laws/law_registry.hpp"
#include "tbmdem/laws/mohr_coulomb_bond.hpp"
#include "tbmdem/laws/parallel_bond.hpp"
