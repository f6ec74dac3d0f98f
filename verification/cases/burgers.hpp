// verification/cases/burgers.hpp -- the Burger's cases of `asphalt-dem verify`:
// one channel against its closed forms and CVODE (theory.md §5, C5.1-C5.8), the
// modified Burger's bond (§6, C6.1-C6.4), a mass on a channel (§7.3, C7.4), the
// Burger's point contact, and the two shipped two-ball Burger's scenes.
#pragma once
#include "suite/case.hpp"

#include <vector>

namespace adem::verify {

// In reading order; every case has its page verification/pages/NAME.md.
std::vector<Case> burgers_cases();

}  // namespace adem::verify
