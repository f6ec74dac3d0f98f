// Every key of a set of valid scenes set to hostile values: a wrong type, nan, +-inf, 0, a
// negative number, 2^32 and 1e300. The reader (and for a scene of balls what `check` does next,
// prepare_scene) either accepts the value or throws InputError with exactly one problem, at
// that key or its entry; never another exception. A value of the wrong type, or a non-finite
// one for a number, is always refused. A few of them go through the program end to end.
#include "drivers/run.hpp"
#include "io/scene.hpp"
#include "io/text_file.hpp"
#include "io/toml_reader.hpp"
#include "support/cli.hpp"
#include "support/scene_support.hpp"

#include <algorithm>
#include <fstream>
#include <gtest/gtest.h>
#include <set>
#include <sstream>

namespace adem {
namespace {

namespace fs = std::filesystem;

// Key paths of every key of `t` ("a.b", "a[0].b"), as set_at() takes them: the leaves and,
// when `tables`, the tables and arrays of tables that hold them too.
void keys_of(const toml::table& t, const std::string& prefix, std::vector<std::string>& out, bool tables)
{
    for (auto&& [k, v] : t) {
        const std::string path = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
        if (const toml::table* sub = v.as_table()) {
            if (tables) out.push_back(path);
            keys_of(*sub, path, out, tables);
        } else if (const toml::array* a = v.as_array(); a && !a->empty() && a->get(0)->is_table()) {
            if (tables) out.push_back(path);
            for (std::size_t i = 0; i < a->size(); ++i)
                keys_of(*a->get(i)->as_table(), path + "[" + std::to_string(i) + "]", out, tables);
        } else {
            out.push_back(path);
        }
    }
}

// The scene_schema() table a key path of `base` lies in, and the key: "walls[1].radius" ->
// ("walls[] kind=cylinder", "radius"); "bonds.tensile_strength.value" -> ("strength
// distribution=constant", "value"); "materials.stone" -> ("", "materials").
std::pair<std::string, std::string> schema_entry(const toml::table& base, const std::string& path)
{
    const auto dot = path.rfind('.');
    const std::string key = path.substr(dot == std::string::npos ? 0 : dot + 1);
    if (dot == std::string::npos) return {"", key.substr(0, key.find('['))};
    const std::string parent = path.substr(0, dot);
    if (parent == "materials") return {"", "materials"};   // a user's material: a table of the top-level key
    std::string table;   // the parent's path with [i] -> [] and a user's material name -> NAME
    for (std::size_t i = 0; i < parent.size(); ++i) {
        if (parent[i] == '[') {
            table += "[]";
            i = parent.find(']', i);
        } else {
            table += parent[i];
        }
    }
    if (table.starts_with("materials.")) table = "materials.NAME";
    const toml::table* holder = base.at_path(parent).as_table();
    const auto variant = [&](const char* selector) -> std::string {
        const toml::node* v = holder ? holder->get(selector) : nullptr;
        return v && v->is_string() ? std::string(" ") + selector + "=" + v->value<std::string>().value() : "";
    };
    if (table.ends_with("_strength")) table = "strength" + variant("distribution");
    else if (table == "bonds") table += variant("law");
    else if (table == "generate[]" || table == "walls[]" || table == "test[]") table += variant("kind");
    return {table, key.substr(0, key.find('['))};
}

struct Outcome {
    bool accepted = false;
    std::vector<Problem> problems;
    std::string other;   // another exception's message
};

Outcome check_text(const std::string& text)
{
    Outcome o;
    try {
        Scene s = parse_scene(text, "fuzz.toml");
        if (!s.specimen) prepare_scene(s);
        o.accepted = true;
    } catch (const InputError& e) {
        o.problems = e.problems();
    } catch (const std::exception& e) {
        o.other = e.what();
    }
    return o;
}

std::string text_of(const toml::table& t)
{
    std::ostringstream out;
    out << t << '\n';
    return out.str();
}

// The keys no shipped scene below uses: every [run] key, fcc and chain generators, an axis
// boundary, walls with springs and a cylinder, the Burger's point contact, a schedule entry on
// a wall; the scene is valid (a test below says so).
const std::string every_key = R"(
[scene]
name = "every_key"
description = "keys the shipped scenes do not use"
[run]
steps = 5
dt_safety = 0.5
seed = 3
local_damping = 0.1
gravity = [0.0, 0.0, -9.81]
allow_unstable_dt = false
threads = 1
skin = 1.0e-4
energy_check_every = 10
allow_initial_overlap = false
[materials.stone]
density = 2650.0
contact_modulus = 1.0e9
stiffness_ratio = 2.0
friction = 0.5
[[balls]]
position = [0.0, 0.0, 0.01]
radius = 1.0e-3
material = "stone"
velocity = [0.0, 0.0, -0.1]
spin = [0.0, 1.0, 0.0]
fixed = false
force = [0.0, 0.0, -1.0e-3]
moment = [0.0, 0.0, 0.0]
[[generate]]
kind = "fcc"
material = "stone"
radius = 1.0e-3
lattice_constant = 2.8284271247461903e-3
cells = [1, 1, 1]
origin = [0.0, 0.0, 0.0]
[[generate]]
kind = "chain"
material = "stone"
radius = 1.0e-3
count = 2
origin = [0.0, 0.0, 0.02]
[[boundary]]
axis = "z"
below = 0.5e-3
above = 1.0e-9
fixed = true
velocity = [0.0, 0.0, 0.0]
spin = [0.0, 0.0, 0.0]
force = [0.0, 0.0, 0.0]
moment = [0.0, 0.0, 0.0]
[[walls]]
kind = "plane"
name = "floor"
point = [0.0, 0.0, -1.0e-3]
normal = [0.0, 0.0, 1.0]
velocity = [0.0, 0.0, 0.0]
stiffness_n = 1.0e6
stiffness_s = 1.0e6
friction = 0.3
[[walls]]
kind = "cylinder"
name = "mould"
point = [0.0, 0.0, 0.0]
axis = [0.0, 0.0, 1.0]
radius = 0.05
velocity = [0.0, 0.0, 0.0]
stiffness_n = 1.0e6
stiffness_s = 1.0e6
friction = 0.3
[[schedule]]
at = 1.0e-6
wall = 0
velocity = [0.0, 0.0, 0.01]
[[schedule]]
at = 2.0e-6
boundary = 0
spin = [0.0, 0.0, 0.0]
force = [0.0, 0.0, 0.0]
moment = [0.0, 0.0, 0.0]
[bonds]
law = "none"
[contacts]
ball_ball = "burgers"
ball_wall = "linear"
shear_carry = "project"
[contacts.burgers]
k_maxwell = 1.0e6
c_maxwell = 1.0e2
k_kelvin = 1.0e6
c_kelvin = 1.0e2
shear_ratio = 2.0
[output]
directory = "out"
stem = "every"
history_every = 1
snapshot_every = 2
track_balls = [0]
)";

// The keys of a [specimen] scene no shipped scene below uses.
const std::string every_lab_key = R"(
[scene]
name = "every_lab_key"
[run]
dt_safety = 0.3
[materials.stone]
density = 2650.0
contact_modulus = 1.0e9
stiffness_ratio = 2.0
friction = 0.5
[contacts]
ball_ball = "linear"
[bonds]
law = "burgers_bond"
maxwell_modulus = 1.0e8
maxwell_viscosity = 1.0e6
kelvin_modulus = 1.0e8
kelvin_viscosity = 1.0e5
stiffness_ratio = 2.5
radius_multiplier = 0.5
coupling = "bond_only"
gap_tolerance = 1.0e-5
tensile_strength = { distribution = "normal", mean = 1.0e6, std = 1.0e5 }
shear_strength = { distribution = "weibull", shape = 5.0, scale = 1.0e6 }
[specimen]
material = "stone"
diameter = 0.01
height = 0.01
solid_fraction = 0.5
seed = 4
equilibrium_ratio = 1.0e-3
settle_ratio = 1.0e-3
seating_stress = 1.0e4
remove_mould = true
wall_friction = 0.0
friction_during_packing = 0.0
file = "out/every_specimen.h5"
[specimen.grading]
sieve = [1.0e-3, 2.0e-3]
passing = [0.0, 100.0]
cutoff = 1.0e-3
source = "made up"
[[test]]
kind = "uniaxial"
name = "compression"
strain_rate = 1.0
target_strain = 0.01
unload = true
record_every = 10
fit_fraction = 0.5
[[test]]
kind = "creep"
name = "hold"
stress = 1.0e5
ramp_time = 1.0e-3
duration = 1.0e-2
gain = 0.5
max_speed = 0.1
record_every = 10
[[test]]
kind = "none"
name = "prepare_only"
)";

// The shipped creep-recovery scene ([start], [[servo]], [[schedule]] stresses, run.duration)
// on a small specimen made once for this program (support/scene_support.hpp), with every
// servo key.
std::string start_scene()
{
    static const std::string text = [] {
        const fs::path dir = test::scratch_dir("InputFuzz.Specimen");
        std::string specimen = test::small_specimen_scene();   // made only, no test
        specimen.erase(specimen.find("[[test]]"), specimen.find("[output]") - specimen.find("[[test]]"));
        specimen.replace(specimen.find("[output]"), 8, "[[test]]\nkind = \"none\"\n[output]");
        std::ofstream(dir / "small.toml") << specimen;
        const test::CliResult r = test::run_cli("run -q small.toml", dir);
        EXPECT_EQ(r.exit_code, 0) << r.output;
        std::string out = read_input_file(test::source_path("paper/scenes/creep_recovery.toml"));
        const std::string from = "specimen = \"results/dense_graded_specimen.h5\"";
        out.replace(out.find(from), from.size(), "specimen = \"" + (dir / "out" / "small_specimen.h5").string() + "\"");
        out.replace(out.find("max_speed = 0.1"), 15, "max_speed = 0.1\ngain = 0.5\narea = 7.0e-4");
        out.erase(out.find("[[schedule]]               # recovery"));   // one entry: one line per mistake
        return out + "[output]\ndirectory = \"out\"\n";
    }();
    return text;
}

// A [specimen] scene with clumps, for the keys of [specimen.clumps].
std::string with_clumps(const std::string& dense_graded)
{
    toml::table t = toml::parse(dense_graded);
    t["specimen"].as_table()->insert("clumps", toml::table{{"fraction", 0.2}, {"aspect_ratio", 1.5}});
    return text_of(t);
}

// A Burger's bond scene with per-contact constants of the normal channel in place of the
// mastic's moduli (theory.md §6.2), for those keys of [bonds].
std::string with_per_contact_constants(const std::string& burgers_scene)
{
    toml::table t = toml::parse(burgers_scene);
    toml::table& bonds = *t["bonds"].as_table();
    for (const char* key : {"maxwell_modulus", "maxwell_viscosity", "kelvin_modulus", "kelvin_viscosity"})
        bonds.erase(key);
    for (auto [key, value] : {std::pair{"contact_k_maxwell", 4.0e4}, std::pair{"contact_c_maxwell", 4.0e4},
                              std::pair{"contact_k_kelvin", 2.0e4}, std::pair{"contact_c_kelvin", 1.0e4}})
        bonds.insert(key, value);
    return text_of(t);
}

// A bonded scene whose bonds replace the ball-ball contact law (theory.md §6.3), for that key.
std::string with_bond_only(const std::string& bonded_scene)
{
    toml::table t = toml::parse(bonded_scene);
    t["bonds"].as_table()->insert("coupling", "bond_only");
    return text_of(t);
}

TEST(InputFuzz, TheBaseScenesAreValid)
{
    const std::string rate = read_input_file(test::source_path("verification/scenes/two_ball_burgers_rate.toml"));
    const std::string stretch = read_input_file(test::source_path("verification/scenes/two_ball_stretch.toml"));
    for (const std::string& text :
         {every_key, every_lab_key, start_scene(), with_per_contact_constants(rate), with_bond_only(stretch)}) {
        const Outcome o = check_text(text);
        EXPECT_TRUE(o.accepted) << o.other << (o.problems.empty() ? "" : o.problems[0].field + ": " + o.problems[0].allowed)
                                << "\n" << text.substr(0, 80);
    }
}

const char* const hostile[] = {"\"text\"", "{ a = 1 }", "[1, 2]", "nan", "inf", "-inf", "0", "-1", "4294967296", "1e300"};

// The scenes fuzzed: between them, every key of scene_schema() (InputFuzz.EveryKeyOfSceneHelpIsFuzzed).
std::vector<std::pair<std::string, std::string>> fuzzed_scenes()
{
    std::vector<std::pair<std::string, std::string>> scenes = {
        {"every_key", every_key}, {"every_lab_key", every_lab_key}, {"creep_recovery on a small specimen", start_scene()}};
    for (const char* scene : {"verification/scenes/two_ball_stretch.toml", "verification/scenes/two_ball_burgers_rate.toml",
                              "verification/scenes/bonded_block_compression.toml", "verification/scenes/oblique_impact.toml",
                              "paper/scenes/dense_graded.toml"})
        scenes.emplace_back(scene, read_input_file(test::source_path(scene)));
    scenes.emplace_back("dense_graded with clumps", with_clumps(scenes.back().second));
    const std::string rate = read_input_file(test::source_path("verification/scenes/two_ball_burgers_rate.toml"));
    scenes.emplace_back("two_ball_burgers_rate with per-contact constants", with_per_contact_constants(rate));
    scenes.emplace_back("two_ball_stretch with coupling = bond_only",
                        with_bond_only(read_input_file(test::source_path("verification/scenes/two_ball_stretch.toml"))));
    return scenes;
}

// `scene-help --keys` lists scene_schema(), the keys the reader checks against; the fuzzed
// scenes hold every one of them, and no key that it does not list.
TEST(InputFuzz, EveryKeyOfSceneHelpIsFuzzed)
{
    std::set<std::pair<std::string, std::string>> listed, fuzzed;
    for (const SceneTable& t : scene_schema())
        for (const std::string& k : t.keys) listed.emplace(t.table, k);
    for (const auto& [scene, text] : fuzzed_scenes()) {
        const toml::table base = parse_toml(text, scene);
        std::vector<std::string> keys;
        keys_of(base, "", keys, true);
        for (const std::string& key : keys) {
            const auto entry = schema_entry(base, key);
            EXPECT_TRUE(listed.count(entry)) << scene << ": " << key << " is (" << entry.first << ", " << entry.second
                                             << "), which scene-help --keys does not list";
            fuzzed.insert(entry);
        }
    }
    for (const auto& [table, key] : listed)
        EXPECT_TRUE(fuzzed.count({table, key})) << "scene-help --keys lists " << (table.empty() ? "(top level)" : table)
                                                << ": " << key << ", which no fuzzed scene holds";
    const test::CliResult keys = test::run_cli("scene-help --keys", test::scratch_dir("InputFuzz.Keys"));
    EXPECT_EQ(keys.exit_code, 0);
    std::size_t lines = 0;
    for (const SceneTable& t : scene_schema()) {
        std::string line = (t.table.empty() ? "(top level)" : t.table) + ":";
        for (const std::string& k : t.keys) line += " " + k;
        EXPECT_NE(keys.output.find(line + "\n"), std::string::npos) << line;
        ++lines;
    }
    EXPECT_EQ(static_cast<std::size_t>(std::count(keys.output.begin(), keys.output.end(), '\n')), lines);
}

TEST(InputFuzz, EveryKeyOfTheShippedScenesRefusesHostileValuesWithOneLine)
{
    std::size_t cases = 0;
    const std::string reference = scene_reference();   // scene-help: every key fuzzed is listed there
    for (const auto& [scene, text] : fuzzed_scenes()) {
        const toml::table base = parse_toml(text, scene);
        std::vector<std::string> keys;
        keys_of(base, "", keys, true);
        for (const std::string& key : keys) {
            const std::string last = key.substr(key.rfind('.') + 1);
            if (!key.starts_with("materials.")) {
                EXPECT_NE(reference.find(last), std::string::npos) << key << " is not in scene-help";
            }
            const std::string entry = key.substr(0, key.rfind('.'));
            const toml::node* old = base.at_path(key).node();
            const bool table = old && (old->is_table() || old->is_array_of_tables());
            for (const char* value : hostile) {
                if (table && value[0] == '{') continue;   // a table for a table: its keys are fuzzed one by one
                const toml::table v = toml::parse(std::string("v = ") + value);
                toml::table edited = base;
                ASSERT_EQ(set_at(edited, key, *v.get("v"), false), "") << key;
                const Outcome o = check_text(text_of(edited));
                ++cases;
                const std::string what = scene + ": " + key + " = " + value;
                ASSERT_TRUE(o.other.empty()) << what << ": " << o.other;
                const bool number = old && (old->is_integer() || old->is_floating_point());
                const bool wrong_type = value[0] == '"' || value[0] == '{' || value[0] == '[';
                const bool non_finite = std::string(value).find("inf") != std::string::npos || std::string(value) == "nan";
                if (number && (wrong_type || non_finite)) {
                    EXPECT_FALSE(o.accepted) << what;
                }
                if (o.accepted) continue;
                std::string all;
                for (const Problem& p : o.problems) all += " | " + p.field + " = " + p.value + ": " + p.allowed;
                EXPECT_EQ(o.problems.size(), 1u) << what << all;
                if (o.problems.size() != 1) continue;
                const Problem& p = o.problems[0];
                // A boundary that selects every ball fixes them all: then no ball moves and
                // run.dt_safety has no estimate, which is the key that message names.
                if (key.starts_with("boundary[") && p.field == "run.dt_safety") continue;
                const bool named = p.field.find(key) != std::string::npos || p.field.find(entry) != std::string::npos
                                || p.value.find(entry) != std::string::npos
                                || p.value.find(key.substr(key.rfind('.') + 1)) != std::string::npos
                                || p.allowed.find(entry) != std::string::npos;   // "... (servo[0] holds ...)"
                EXPECT_TRUE(named) << what << ": " << p.field << " = " << p.value << ": " << p.allowed;
            }
        }
    }
    EXPECT_GT(cases, 500u);
}

TEST(InputFuzz, HostileValuesThroughTheProgramExitTwoAndWriteNothing)
{
    const fs::path dir = test::scratch_dir("InputFuzz.Program");
    const std::string scene = test::quoted(test::source_path("verification/scenes/two_ball_stretch.toml"));
    for (const char* set : {"run.dt=nan", "output.history_every=4294967296", "run.steps=20000000000", "balls[0].radius=inf",
                            "bonds.modulus='\"text\"'", "materials.stone.density=-1", "run.steps=1e300"}) {
        const test::CliResult r = test::run_cli("run " + scene + " -o out --set " + set, dir);
        EXPECT_EQ(r.exit_code, 2) << set << "\n" << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << set << "\n" << r.output;
        EXPECT_FALSE(fs::exists(dir / "out")) << set << ": " << test::list_files(dir);
    }
    const test::CliResult ok = test::run_cli("run " + scene + " -o out --set run.steps=3", dir);
    EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

}  // namespace
}  // namespace adem
