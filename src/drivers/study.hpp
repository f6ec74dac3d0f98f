// drivers/study.hpp -- run a parametric study (io/study_file.hpp): one [specimen] scene run
// once per (value, seed), collected into one tidy table (`asphalt-dem study STUDY_FILE`).
//
// Output, DIR = output.directory, STEM = name (name_quick with --quick):
//   DIR/STEM/value_<i>_seed_<s>/  the lab run of each variant (drivers/lab_run.hpp files)
//   DIR/STEM/specimens/specimen_<hash>.h5 (+ .csv: its packing rows)  shared by every
//                       variant whose specimen fingerprint is the same (hash = FNV-1a of it),
//                       so parameters that do not make the specimen (test rates, tests'
//                       keys) pack once per seed; bonds are part of the specimen. The .csv
//                       is written before the .h5, so a run that finds the specimen finds
//                       its rows (another shard may have made it)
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
//   DIR/STEM.shard-K-of-N.csv  with a shard (below): that shard's rows instead of the table
//                       and figures (io/study_table.hpp, the shard file)
// Every file is written .partial-PID and renamed when complete.
//
// Many variants at once: each variant is an independent simulation (its own Scene and
// World, its own directory), and its rows go to its slot in variant order, so the table
// is the same for any number of jobs or shards, byte for byte.
//   jobs N      runs up to N variants at once on threads (each variant's force loops use its
//               scene's run.threads, default 1: about N cores in all). A variant whose
//               specimen an earlier variant of the same run makes waits until it is saved (as
//               in the serial order), so one file is never made twice at once and each
//               specimen is packed once.
//   shard K/N   runs only the variants of index i (0-based, in table order) with
//               i mod N = K - 1, and writes DIR/STEM.shard-K-of-N.csv; `merge_study` then
//               writes the table and figures from all N, as the serial run writes them.
//               Shards may run on other machines (a Slurm job array) into one DIR, or
//               each into its own DIR with the shard files copied together to merge.
#pragma once
#include "drivers/run.hpp"
#include "io/study_table.hpp"

#include <filesystem>
#include <optional>
#include <vector>

namespace adem {

struct StudyOptions {
    bool keep_going = false;                 // a failed variant is a row (status "failed"), not the end
    unsigned jobs = 1;                       // variants run at once (threads), >= 1
    std::optional<StudyShard> shard;         // run only this shard's variants; write its shard file
};

struct StudyResult {
    std::filesystem::path csv, h5;           // the table (empty for a shard)
    std::filesystem::path shard_file;        // a shard's file (empty otherwise)
    std::vector<std::filesystem::path> figures;
    std::vector<StudyRow> rows;              // of the variants run (a shard: its own)
    std::size_t variants_run = 0;
    std::size_t failed = 0;                  // variants that stopped with an error (keep_going)
    double wall_seconds = 0.0;
};

// Runs every variant, or a shard's (options.output_directory overrides the study's), and
// writes the table or the shard file. A variant that throws is named on stderr ("variant
// K/N: KEY = VALUE, seed S: failed: ..."); then the study stops with that exception (of the
// first such variant in table order, once the variants already running have ended), or with
// keep_going records it as one row (status "failed", error the message, value NaN, no test
// or quantity) and goes on.
StudyResult run_study(const Study& study, const RunOptions& options, const StudyOptions& study_options = {});

// Writes the table and figures of a sharded study from DIR/STEM.shard-K-of-N.csv, K = 1..N:
// the same files as the serial run. InputError (one line, naming the file) when a shard file
// is damaged, of another study file, of other variants (the base scene, --quick, --set),
// of another build, of another N, a duplicate, or when one is missing; nothing is written then.
StudyResult merge_study(const Study& study, const RunOptions& options);

}  // namespace adem
