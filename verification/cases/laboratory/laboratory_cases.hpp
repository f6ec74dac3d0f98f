// verification/cases/laboratory/laboratory_cases.hpp -- the laboratory group of `asphalt-dem
// verify`: the path by which laboratory curves enter the project (src/io/lab_tables.hpp reads
// them, src/lab/lab_curves.hpp aligns and fits them). The import path (a closed-form
// dynamic-modulus sweep written as CSV, read back and fitted), the alignment of a simulated
// curve with a measured one (a closed-form curve against itself shifted and scaled), and the
// Burger's fit of a real binder DSR frequency sweep (../shared/data; skipped when absent).
// One case per file beside this one (CASE.cpp for laboratory_CASE).
#pragma once
#include "suite/case.hpp"

#include <vector>

namespace adem::verify {

// The cases in reading order, with their names, titles, references and quick flags.
std::vector<Case> laboratory_cases();

CaseResult laboratory_curve_import_fit(const CaseContext& ctx);
CaseResult laboratory_curve_alignment(const CaseContext& ctx);
CaseResult laboratory_binder_dsr_burgers(const CaseContext& ctx);

}  // namespace adem::verify
