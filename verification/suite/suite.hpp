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
// Both files are written .partial and renamed when complete.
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

}  // namespace adem::verify
