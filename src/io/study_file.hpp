// io/study_file.hpp -- a study file: a parametric study of one [specimen] scene, read and
// validated into one Scene per (value, seed) before anything is run (drivers/study.hpp runs it).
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
#pragma once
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

// Reads and validates the study and every variant's scene; throws InputError, writes nothing.
// `overrides` ("KEY=VALUE", io/scene.hpp parse_scene) change the base scene before the study's
// own changes; each variant records them.
Study read_study(const std::string& path, bool quick, const std::vector<std::string>& overrides = {});

}  // namespace adem
