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
};

// Reads, validates and builds. Throws InputError listing every problem.
Scene read_scene(const std::string& path);
Scene parse_scene(const std::string& text, const std::string& path_for_messages);

// Text describing every table and key of a scene file (for --help).
std::string scene_reference();

}  // namespace adem
