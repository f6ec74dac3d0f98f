// io/scene.hpp -- a TOML scene file, validated once, into a ready World.
//
// The scene names everything it uses: materials, balls or generators, walls,
// which law applies to which pair kind, loading, time step and output. What it
// does not name is not built (no [bonds] table: no bond set, no bond cost).
// Every problem is reported at once, one line each, naming file, field, value
// and what is allowed (InputError); nothing is written on error.
// The accepted keys and their meaning are listed in scene.cpp's schema and in
// `asphalt-dem help-scene`.
#pragma once
#include "engine/schedule.hpp"
#include "world/world.hpp"
#include "lab/lab_tests.hpp"
#include "specimen/preparation.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace adem {

// Limits of what a scene may ask for, checked before anything is built:
// - max_balls: balls of [[balls]], [[generate]] and a [specimen]'s packing (an upper bound
//   from the grading); bytes_per_ball is the measured peak memory of `asphalt-dem run` per
//   ball of a bonded lattice (balls, contacts, bonds, neighbour list), so max_balls costs
//   about max_balls x bytes_per_ball.
// - max_run_steps: run.steps, or run.duration / dt.
// - initial_overlap_fraction: two balls, or a ball and a wall, may start overlapped by at most
//   this fraction of the smaller radius unless run.allow_initial_overlap = true.
constexpr std::int64_t max_balls = 2'000'000;
constexpr std::int64_t bytes_per_ball = 4'000;   // [B], measured: 108 000 bonded fcc balls, 400 MB
constexpr std::int64_t max_run_steps = 10'000'000'000;
constexpr double initial_overlap_fraction = 0.05;

struct OutputSpec {
    std::filesystem::path directory = "out";   // created if missing
    std::string stem;                          // file name without extension; default scene.name
    int history_every = 1;                     // steps between history rows
    int snapshot_every = 0;                    // steps between snapshots; 0: first and last only
    std::vector<BallId> track_balls;           // balls whose kinematics go into the history
    std::vector<std::pair<BallId, BallId>> track_bonds;   // bonds whose loads go into the history
};

// One laboratory test of a [specimen] scene, run on its own copy of the specimen.
struct LabTest {
    enum class Kind { uniaxial, creep, none };
    std::string name;            // output stem suffix; default the kind
    Kind kind = Kind::none;
    UniaxialSpec uniaxial;
    CreepSpec creep;
};

struct Scene {
    std::string path;          // as given
    std::string text;          // the file's text, stored in the output
    std::string name;
    std::string description;
    // scene.time_scale: simulated times are laboratory times x time_scale (viscosities and loading
    // times scaled together, theory.md §14.3); figures state the laboratory equivalent. 1: not scaled.
    double time_scale = 1.0;
    std::uint64_t seed = 1;
    std::int64_t steps = 0;                 // run.steps; from run.duration once dt is known (prepare_scene())
    std::optional<double> duration;         // run.duration [s]
    World world;               // built, not yet prepared; its Settings hold the time-step rule
    Schedule schedule;         // [[schedule]]: timed changes; run_scene applies them before each step
    std::vector<WallServo> servos;   // [[servo]]: walls whose velocity holds a stress (lab/lab_tests.hpp)
    std::string start_specimen;      // [start] specimen: the saved specimen the World was loaded from
    std::optional<BondSpec> bonds;   // [bonds] as read, for a scene of balls (a [specimen] scene: specimen->bonds)
    OutputSpec output;
    // A [specimen] scene (lab/): the World is empty until the specimen is made at run time.
    std::optional<SpecimenSpec> specimen;
    std::string specimen_file;          // reuse / save the prepared specimen here ("" = output dir)
    std::string specimen_fingerprint;   // the tables that make it (a saved one must match)
    std::vector<LabTest> tests;
    // The unit each number of the file was read in, by key path: "bonds.kelvin_modulus" -> "Pa",
    // "test[0].strain_rate" -> "1/s" (studies label their axes with it).
    std::map<std::string, std::string> key_units;
    // `--set KEY=VALUE` overrides, as given; `text` is then the scene with them applied.
    std::vector<std::string> overrides;
};

// Reads, validates and builds. Throws InputError listing every problem.
//
// `overrides` are command-line changes "KEY=VALUE": KEY a key path as in messages
// ("bonds.kelvin_modulus", "test[0].strain_rate"; a missing key of an existing entry is
// added), VALUE a TOML value ("5e7", "true", '"burgers"', "[1, 2, 3]"). With overrides, the
// scene is the file's tables with them applied, and Scene::text is that scene re-emitted by
// toml++ after a comment line listing them (what is stored in the output); a problem they
// cause names "--set KEY".
Scene read_scene(const std::string& path, const std::vector<std::string>& overrides = {});
Scene parse_scene(const std::string& text, const std::string& path_for_messages,
                  const std::vector<std::string>& overrides = {});

// The overrides as recorded in /provenance "overrides": one KEY=VALUE per line.
std::string join_overrides(const std::vector<std::string>& overrides);

// Text describing every table and key of a scene file (for --help).
std::string scene_reference();

// Every key a scene file accepts, by table: the one list the reader checks keys against
// (unknown keys are errors) and `scene-help --keys` prints. A table is named by its path
// with "[]" for an array of tables, "NAME" for a user's name, and " KEY=VALUE" for the
// variant a key selects ("walls[] kind=cylinder", "strength distribution=weibull" for
// bonds.tensile_strength and bonds.shear_strength).
struct SceneTable {
    std::string table;
    std::vector<std::string> keys;
};
const std::vector<SceneTable>& scene_schema();
// The keys of one table of scene_schema(); InvariantError for a table it does not name.
const std::vector<std::string>& schema_keys(const std::string& table);

}  // namespace adem
