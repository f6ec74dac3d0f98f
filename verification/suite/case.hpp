// verification/suite/case.hpp -- one verification case of `asphalt-dem verify`.
//
// A case runs the engine (a law, a scene, a specimen) and compares what it computes
// with an independent reference: a closed form (verification/oracles), the CVODE
// reference, a conservation law, a convergence order, a bound. Each comparison is one
// Check: the quantity (with its unit), the reference value, the computed value, the
// error, the tolerance and whether it passed. A case passes when all its checks pass;
// a case that needs data it cannot find (../shared/data) says so in `skipped`
// and has no checks. Cases write their figures (PNG, io/plots.hpp) and any files into
// CaseContext::output_dir and list the figures they wrote.
//
// Each case has a teaching page verification/pages/NAME.md (theory, scene, expected
// result, what the plot shows); the report links to it.
#pragma once
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace adem::verify {

struct Check {
    std::string quantity;             // what is compared, with its unit: "F_n at t = 1 s [N]"
    double reference = 0.0;           // the independent value (closed form, CVODE, bound, order)
    double computed = 0.0;            // what the engine gave
    double error = 0.0;               // in the measure `error_kind` names
    std::string error_kind;           // "relative", "absolute [N]", "order difference", "bound" ...
    double tolerance = 0.0;           // passed when error <= tolerance
    bool passed = false;
};

// |computed - reference| / |reference| <= tolerance (reference must not be 0).
Check relative_check(std::string quantity, double reference, double computed, double tolerance);
// |computed - reference| <= tolerance, the error in the quantity's unit.
Check absolute_check(std::string quantity, double reference, double computed, double tolerance,
                     const std::string& unit);
// computed <= bound (error = computed - bound, tolerance 0), and computed >= bound.
Check at_most_check(std::string quantity, double bound, double computed);
Check at_least_check(std::string quantity, double bound, double computed);

struct CaseContext {
    std::filesystem::path output_dir;    // this case's own folder for figures and files (exists)
    std::filesystem::path source_dir;    // the project's source tree (scenes, pages)
    std::filesystem::path data_dir;      // ../shared/data when present, else empty
    bool full = false;                   // --full: the case may sweep wider or finer
};

struct CaseResult {
    std::vector<Check> checks;
    std::vector<std::filesystem::path> figures;   // PNGs written into output_dir
    std::optional<std::string> skipped;           // why the case did not run (then no checks)
    std::string summary;                          // one or two lines for the report
};

struct Case {
    std::string name;       // snake_case, unique; also the page name verification/pages/NAME.md
    std::string title;      // one line
    std::string reference;  // where the reference comes from: "theory.md §3 (C3.1), seed Eq. 4"
    bool quick = true;      // in the default set; --full runs every case
    std::function<CaseResult(const CaseContext&)> run;
};

// The table of cases, in reading order (verification/cases/all_cases.cpp).
std::vector<Case> all_cases();

}  // namespace adem::verify
