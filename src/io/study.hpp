// io/study.hpp -- a parametric study: one [specimen] scene run once per (value, seed),
// collected into one tidy table (`asphalt-dem study STUDY_FILE`).
//
// Study file (TOML; unknown keys are errors):
//   [study]  name (default: the file's stem; no '/'), description,
//            scene     the base scene, relative to the study file
//            parameter a key path of the scene, "a.b.c", with "name[i]" for arrays
//                      ("test[0].strain_rate", "specimen.grading.passing[2]"), or an
//                      array of paths all set to the same value
//                      (["materials.aggregate.stiffness_ratio", "bonds.stiffness_ratio"]);
//                      "run.seed" alone makes a seeds-only study (values are the seeds)
//            values    non-empty array: numbers, strings or inline tables (a whole
//                      strength distribution), each replacing the scene's node
//            seeds     distinct integers >= 0 written into run.seed and specimen.seed
//                      (added when absent: parse_scene takes a [specimen] scene's packing
//                      seed from there and does not read its run.seed) (default: the
//                      scene's seed)
//            set       inline table { "key.path" = value, ... }: other keys changed in every
//                      variant (full and quick; quick's own set is applied after it)
//            quick     inline table { values, seeds, set = { "key.path" = value, ... } }:
//                      what --quick runs instead (each absent part: the full study's);
//                      `set` changes other keys of every variant (a smaller specimen)
//   [output] directory (default "results/studies", relative to the working directory)
// Only keys the scene already has can be set (a typo is an error, not a new key);
// integers are accepted for float keys. Each variant's text is the scene re-emitted by
// toml++ and validated by parse_scene like any scene, before anything is run or written.
// Clumps vs spheres: parameter "specimen.clumps.fraction" (the base scene names the key).
//
// Output, DIR = output.directory, STEM = name (name_quick with --quick):
//   DIR/STEM/value_<i>_seed_<s>/  the lab run of each variant (io/lab_run.hpp files)
//   DIR/STEM/specimens/specimen_<hash>.h5 (+ .csv: its packing rows)  shared by every
//                       variant whose specimen fingerprint is the same (hash = FNV-1a of it),
//                       so parameters that do not make the specimen (test rates, tests'
//                       keys) pack once per seed; bonds are part of the specimen
//   DIR/STEM.csv        the tidy table: study, parameter, parameter_value (text),
//                       parameter_number (empty when not a number), seed, test, quantity,
//                       value, unit; one row per (value, seed, test, quantity), variants in
//                       order (values outer, seeds inner). Wall-clock rows (seconds,
//                       packing_seconds, prepare_seconds) are left out: the table of a
//                       study is the same on every run
//   DIR/STEM.h5         the same table, one 1-D dataset per column in group /table
//                       (strings; parameter_number and value doubles, NaN = not a number;
//                       seed int64), the study file's text as attribute study_text
//   DIR/STEM_TEST_QUANTITY.png  youngs_modulus, poisson_ratio, peak_stress, strain_at_end, broken_tension
//                       against the parameter value: each seed's points and their mean
// Tables are written .partial and renamed when complete.
#pragma once
#include "io/run.hpp"
#include "io/scene.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace adem {

struct StudyVariant {
    std::size_t value_index = 0;
    std::string value_text;               // the value as text (tables as { k = v, ... })
    std::optional<double> value_number;   // when the value is a number
    std::string value_label;              // short, for plots (a table's distribution)
    std::uint64_t seed = 0;
    Scene scene;                          // validated
};

struct Study {
    std::string path, text, name, description;
    std::string parameter;                // the key paths, joined by '+'
    bool quick = false;
    std::filesystem::path output_directory;
    std::vector<StudyVariant> variants;
};

struct StudyRow {
    std::string parameter_value;
    std::optional<double> parameter_number;
    std::uint64_t seed = 0;
    std::string test, quantity;
    double value = 0.0;
    std::string unit;
};

struct StudyResult {
    std::filesystem::path csv, h5;
    std::vector<std::filesystem::path> figures;
    std::vector<StudyRow> rows;
    double wall_seconds = 0.0;
};

// Reads and validates the study and every variant's scene; throws InputError, writes nothing.
Study read_study(const std::string& path, bool quick);

// Runs every variant (options.output_directory overrides the study's) and writes the table.
StudyResult run_study(const Study& study, const RunOptions& options);

}  // namespace adem
