// verification/cases/elastic.hpp -- the elastic cases of `asphalt-dem verify`: the
// contact and bond laws (seed Eqs. 1-8; theory.md §1-2), the two-ball scenes (§3), the
// bonded cantilever (§4), impacts, time stepping and local damping (§7).
#pragma once
#include "suite/case.hpp"

#include <vector>

namespace adem::verify {

std::vector<Case> elastic_cases();

}  // namespace adem::verify
