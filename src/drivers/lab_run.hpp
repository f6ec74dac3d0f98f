// drivers/lab_run.hpp -- run a [specimen] scene: make (or reuse) the specimen, then each
// [[test]] on its own copy of it, and write the results.
//
// Files in the output directory (STEM = output.stem, default scene.name):
//   STEM_specimen.h5       the prepared specimen (io/checkpoint.hpp), unless specimen.file
//                          names another place; reused when present and made from the same
//                          [specimen], [materials], [contacts], [bonds] and run.seed/dt_safety
//                          (a fingerprint of those tables is stored in it), an error otherwise
//   STEM_TEST.h5/.csv/.xdmf  per test: history (the LabRecord columns), snapshots at the start,
//                          every output.snapshot_every steps (when > 0), at the turn to
//                          unloading (uniaxial) and at the end, the breakage log
//   STEM_summary.csv       one tidy table: test, quantity, value, unit (written last)
// Every file is written as .partial-PID and renamed when complete; the run holds DIR/STEM.lock.
#pragma once
#include "drivers/run.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace adem {

struct LabSummaryRow {
    std::string test, quantity;
    double value = 0.0;
    std::string unit;
};

struct LabRunSummary {
    std::filesystem::path specimen;            // the specimen file used
    bool specimen_reused = false;
    std::vector<std::filesystem::path> files;  // every result file written
    std::vector<LabSummaryRow> rows;           // also in STEM_summary.csv
    double wall_seconds = 0.0;
};

// What a caller sharing specimen files between runs is told (drivers/study.cpp).
struct SpecimenHooks {
    // With the specimen's rows (test "specimen") once it is made, before its file is saved:
    // what it writes is in place before any other run can find the specimen and reuse it.
    std::function<void(const std::vector<LabSummaryRow>&)> made;
    // Once the specimen file is in place (saved, or found and read), before the tests run.
    std::function<void()> ready;
};

LabRunSummary run_lab_scene(Scene& s, const RunOptions& options, const SpecimenHooks& hooks = {});

// The history columns of a lab test's records (io/results.hpp History).
History lab_history(const std::vector<LabRecord>& records);

}  // namespace adem
