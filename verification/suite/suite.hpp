// verification/suite/suite.hpp -- run the verification cases and write the report
// (`asphalt-dem verify [--full] [--only PATTERN] [-o DIR]`).
//
// Output in DIR (default results/verification):
//   verification.json   for every case: name, title, reference source, quick, skipped
//                       (reason), passed, seconds, and its checks (quantity, reference,
//                       computed, error, error_kind, tolerance, passed); totals
//   report.md           one section per case: the table of checks, its figures, a link
//                       to its teaching page verification/pages/NAME.md
//   NAME/               each case's figures and files
// Both files are written .partial and renamed when complete. With update_pages, the
// results region of each run case's page verification/pages/NAME.md is rewritten from the
// run (the table of checks and the summary): the pages show a real run, never typed numbers.
//
// A case passes when it ran (not skipped), threw nothing and has at least one check, all
// passed; a skipped case neither passes nor fails. The suite passes when no case failed.
// No case selected (--only matching nothing) is an input error (InputError, exit 2).
#pragma once
#include "suite/case.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace adem::verify {

struct SuiteOptions {
    std::filesystem::path output_dir = "results/verification";
    std::filesystem::path source_dir;   // the project's source tree
    std::filesystem::path data_dir;     // ../shared/data, empty when absent
    bool full = false;
    std::string only;                   // run only cases whose name contains this
    bool progress = false;              // a line per case on stdout
    bool update_pages = false;          // rewrite each run case's results region in its teaching page
};

struct CaseRecord {
    Case meta;        // run is not called again
    CaseResult result;
    bool passed = false;
    double seconds = 0.0;
    std::string error;   // an exception the case threw (the case then failed)
};

struct SuiteResult {
    std::vector<CaseRecord> cases;
    std::size_t passed = 0, failed = 0, skipped = 0;
    std::filesystem::path json, report;
    double seconds = 0.0;
};

SuiteResult run_suite(const std::vector<Case>& cases, const SuiteOptions& options);

// The source tree this program was built from (the ADEM_SOURCE_DIR compile definition).
std::filesystem::path default_source_dir();
// SOURCE/../shared/data when that folder exists, else empty (cases needing it skip).
std::filesystem::path default_data_dir(const std::filesystem::path& source_dir);

// The checks as a Markdown table (the report's, and each teaching page's results region).
std::string checks_table(const std::vector<Check>& checks);

// A teaching page's results region is the text between these two lines; `asphalt-dem verify
// --update-pages` rewrites it with page_results_text() of the case's run.
inline constexpr const char* page_results_begin = "<!-- results: written by asphalt-dem verify --update-pages -->";
inline constexpr const char* page_results_end = "<!-- end of results -->";
std::string page_results_text(const CaseRecord& c);

// The check nearest to failing (a failed one first, else the largest error/tolerance);
// nullptr when there are none.
const Check* worst_check(const std::vector<Check>& checks);
// One line: "quantity: error E (kind), tolerance T".
std::string describe_check(const Check& c);

}  // namespace adem::verify
