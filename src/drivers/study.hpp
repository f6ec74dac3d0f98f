// drivers/study.hpp -- run a parametric study (io/study_file.hpp): one [specimen] scene run
// once per (value, seed), collected into one tidy table (`asphalt-dem study STUDY_FILE`).
//
// Output, DIR = output.directory, STEM = name (name_quick with --quick):
//   DIR/STEM/value_<i>_seed_<s>/  the lab run of each variant (drivers/lab_run.hpp files)
//   DIR/STEM/specimens/specimen_<hash>.h5 (+ .csv: its packing rows)  shared by every
//                       variant whose specimen fingerprint is the same (hash = FNV-1a of it),
//                       so parameters that do not make the specimen (test rates, tests'
//                       keys) pack once per seed; bonds are part of the specimen
//   DIR/STEM.csv        the tidy table: study, parameter, parameter_value (text),
//                       parameter_number (empty when not a number), seed, test, quantity,
//                       value, unit, status ("ok" | "failed"), error (the message of a failed
//                       variant); one row per (value, seed, test, quantity), variants in
//                       order (values outer, seeds inner). Wall-clock rows (seconds,
//                       packing_seconds, prepare_seconds) are left out: the table of a
//                       study is the same on every run
//   DIR/STEM.h5         the same table, one 1-D dataset per column in group /table
//                       (strings; parameter_number and value doubles, NaN = not a number;
//                       seed int64), the study file's text as attribute study_text
//   DIR/STEM_TEST_QUANTITY.png  youngs_modulus, poisson_ratio, peak_stress, strain_at_end, broken_tension
//                       against the parameter: the mean over seeds, error bars of one standard
//                       deviation, n in the legend (drivers/lab_figures.hpp)
// Tables are written .partial and renamed when complete.
#pragma once
#include "drivers/run.hpp"
#include "io/study_table.hpp"

#include <filesystem>
#include <vector>

namespace adem {

struct StudyResult {
    std::filesystem::path csv, h5;
    std::vector<std::filesystem::path> figures;
    std::vector<StudyRow> rows;
    std::size_t failed = 0;          // variants that stopped with an error (keep_going)
    double wall_seconds = 0.0;
};

// Runs every variant (options.output_directory overrides the study's) and writes the table.
// A variant that throws is named on stderr ("variant K/N: KEY = VALUE, seed S: failed: ...");
// then the study stops with that exception, or with keep_going records it as one row
// (status "failed", error the message, value NaN, no test or quantity) and goes on.
StudyResult run_study(const Study& study, const RunOptions& options, bool keep_going = false);

}  // namespace adem
