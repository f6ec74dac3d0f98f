// verification/cases/laboratory.hpp -- laboratory curves (issue 5 item 3): the import
// path (a closed-form dynamic-modulus sweep written as CSV, read back and fitted), the
// alignment of a simulated curve with a measured one (a closed-form curve against itself
// shifted and scaled), and the Burger's fit of a real binder DSR frequency sweep
// (../shared/data; skipped when absent).
#pragma once
#include "suite/case.hpp"

#include <vector>

namespace adem::verify {

std::vector<Case> laboratory_cases();

}  // namespace adem::verify
