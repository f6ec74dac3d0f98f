// [specimen] scenes through the program: a small specimen is made, tested in
// loading/unloading and creep, its files written and its specimen reused by a second
// run with the same numbers; bad grading, mould, solid fraction and test input are one
// clear problem each, exit 2, nothing written.
#include "io/scene.hpp"
#include "io/csv.hpp"
#include "support/cli.hpp"
#include "support/scene_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

namespace adem {
namespace {

// A small specimen of the PTF dense design grading above 4.75 mm (tests/support/scene_support.hpp).
const std::string small_scene = test::small_specimen_scene();

// The summary table through the program's own CSV reader (io/csv.hpp): test.quantity -> value.
std::map<std::string, double> read_summary(const std::filesystem::path& csv)
{
    const CsvTable t = read_csv(csv);
    EXPECT_EQ(t.header, (std::vector<std::string>{"test", "quantity", "value", "unit"}));
    std::map<std::string, double> out;
    for (const auto& row : t.rows) {
        EXPECT_EQ(row.size(), 4u);
        out[row[0] + "." + row[1]] = std::stod(row[2]);
    }
    return out;
}

TEST(LabScene, MakesTestsAndReusesTheSpecimen)
{
    const auto dir = test::scratch_dir("lab_scene");
    std::ofstream(dir / "small.toml") << small_scene;
    const test::CliResult first = test::run_cli("run small.toml", dir);
    ASSERT_EQ(first.exit_code, 0) << first.output;
    // Loose at 0.50: nothing touches after growth, and the report says so rather than print
    // a bare "ratio 0" and "from 0 Pa" that read like a failure.
    EXPECT_NE(first.output.find("unbalanced ratio 0: no contact touches after growth"), std::string::npos) << first.output;
    EXPECT_NE(first.output.find("seated from 0 Pa (the top platen touched no particle after packing)"), std::string::npos)
        << first.output;
    const test::CliResult checked = test::run_cli("check small.toml", dir);
    EXPECT_EQ(checked.exit_code, 0) << checked.output;
    EXPECT_NE(checked.output.find("unbalanced ratio 0 (no contact touches after growth)"), std::string::npos)
        << checked.output;
    for (const char* f : {"small_specimen.h5", "small_uniaxial.h5", "small_uniaxial.csv", "small_uniaxial.xdmf",
                          "small_uniaxial.png", "small_creep.h5", "small_creep.csv", "small_creep.png",
                          "small_summary.csv"})
        EXPECT_TRUE(std::filesystem::exists(dir / "out" / f)) << f;
    const auto a = read_summary(dir / "out" / "small_summary.csv");
    // The packing reached its target within the last particle's share (specimen/packing.hpp).
    EXPECT_NEAR(a.at("specimen.solid_fraction"), 0.50, 0.03);
    EXPECT_GT(a.at("uniaxial.youngs_modulus"), 0.0);
    // Seated to its stress within the seating rule's 5 %.
    EXPECT_NEAR(a.at("specimen.seated_stress"), 1.0e4, 0.05e4);
    // The uniaxial test: loading and unloading records, E from the fit, the CSV has units.
    const test::Columns u = test::read_history(dir / "out" / "small_uniaxial.csv");
    ASSERT_TRUE(u.count("axial_stress"));
    double max_strain = 0.0;
    for (double e : u.at("axial_strain")) max_strain = std::max(max_strain, e);
    EXPECT_NEAR(max_strain, 2.0e-4, 2.0e-6);   // turns at the target, within one step's 1e-6 s x 1/s

    // Python reads the results as a user's script would (h5py, csv, pandas): the HDF5 history
    // equals the CSV's numbers and units, snapshots and the breakage log have their shapes,
    // every dataset says what it holds, and the example of paper/output-format.md runs.
    for (const char* t : {"small_uniaxial", "small_creep"}) {
        const std::string cmd = "/usr/bin/python3 '" + test::source_path("tests/io/python_read_check.py").string()
                                + "' out/" + t + ".h5 out/" + t + ".csv out/small_summary.csv";
        const test::CliResult py = test::run_shell(cmd, dir);
        EXPECT_EQ(py.exit_code, 0) << py.output;
    }

    // A second run reuses the specimen and gives the same numbers (same operations on the
    // same stored doubles).
    const test::CliResult second = test::run_cli("run small.toml", dir);
    ASSERT_EQ(second.exit_code, 0) << second.output;
    EXPECT_NE(second.output.find("reused"), std::string::npos) << second.output;
    const auto b = read_summary(dir / "out" / "small_summary.csv");
    EXPECT_EQ(a.at("uniaxial.youngs_modulus"), b.at("uniaxial.youngs_modulus"));
    EXPECT_EQ(a.at("creep.strain_at_end"), b.at("creep.strain_at_end"));

    // A changed specimen table with the old file named is refused, not silently reused.
    std::string changed = small_scene;
    changed.replace(changed.find("solid_fraction = 0.50"), 21, "solid_fraction = 0.45");
    changed.replace(changed.find("[specimen]\n"), 11, "[specimen]\nfile = \"out/small_specimen.h5\"\n");
    std::ofstream(dir / "changed.toml") << changed;
    const test::CliResult refused = test::run_cli("run changed.toml", dir);
    EXPECT_EQ(refused.exit_code, 2) << refused.output;
    EXPECT_NE(refused.output.find("specimen.file"), std::string::npos) << refused.output;
}

// How many snapshots an XDMF index lists (one "step N" grid each, io/xdmf.hpp).
std::size_t snapshot_count(const std::filesystem::path& xdmf)
{
    std::ifstream in(xdmf);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::size_t n = 0;
    for (auto at = text.find("<Grid Name=\"step "); at != std::string::npos; at = text.find("<Grid Name=\"step ", at + 1)) ++n;
    return n;
}

TEST(LabScene, SnapshotEveryIsHonouredByEachTest)
{
    const auto dir = test::scratch_dir("lab_scene_snapshots");
    std::string text = small_scene;
    text.replace(text.find("[output]\n"), 9, "[output]\nsnapshot_every = 100\n");
    std::ofstream(dir / "small.toml") << text;
    const test::CliResult r = test::run_cli("run small.toml", dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto a = read_summary(dir / "out" / "small_summary.csv");
    // Creep: the start (step 0), every 100th step and the end.
    const auto creep_steps = static_cast<std::size_t>(a.at("creep.steps"));
    ASSERT_GT(creep_steps, 300u);
    const std::size_t creep_expected = 1 + creep_steps / 100 + (creep_steps % 100 != 0);
    EXPECT_EQ(snapshot_count(dir / "out" / "small_creep.xdmf"), creep_expected);
    // Uniaxial: the same, and the turn to unloading when it is not a multiple of 100.
    const auto uniaxial_steps = static_cast<std::size_t>(a.at("uniaxial.steps"));
    const std::size_t uniaxial_at_least = 1 + uniaxial_steps / 100 + (uniaxial_steps % 100 != 0);
    const std::size_t uniaxial_count = snapshot_count(dir / "out" / "small_uniaxial.xdmf");
    EXPECT_GE(uniaxial_count, uniaxial_at_least);
    EXPECT_LE(uniaxial_count, uniaxial_at_least + 1);
}

// [contacts] shear_carry = "project" reaches the tests (theory.md §0.4): the same specimen,
// reused, tested with the projected carry gives other numbers than with the exact one (the
// contacts of a loaded specimen turn), and the exact carry again gives the first numbers.
TEST(LabScene, ShearCarryProjectReachesTheTests)
{
    const auto dir = test::scratch_dir("lab_scene_carry");
    std::ofstream(dir / "small.toml") << small_scene;
    std::map<std::string, std::map<std::string, double>> summary;
    for (const char* carry : {"rotate", "project", "rotate"}) {
        const test::CliResult r = test::run_cli(std::string("run small.toml --set contacts.shear_carry='\"") + carry + "\"'", dir);
        ASSERT_EQ(r.exit_code, 0) << r.output;
        const auto now = read_summary(dir / "out" / "small_summary.csv");
        if (summary.count(carry)) {
            EXPECT_EQ(now.at("uniaxial.youngs_modulus"), summary[carry].at("uniaxial.youngs_modulus"));
        }
        summary[carry] = now;
    }
    EXPECT_NE(summary["project"].at("uniaxial.peak_stress"), summary["rotate"].at("uniaxial.peak_stress"));
}

// A [[test]] whose length in steps is known only once the specimen's time step is: a
// creep hold of 1e300 s, or a uniaxial strain rate of 1e-300 /s, is refused before any test
// runs (exit 2, one line per test naming its key), not run until max_steps ends it.
TEST(LabScene, ATestOfTooManyStepsIsRefusedBeforeAnyTestRuns)
{
    const auto dir = test::scratch_dir("lab_scene_test_length");
    std::string text = small_scene;
    text.replace(text.find("duration = 1.0e-3"), 17, "duration = 1.0e300");
    text.replace(text.find("strain_rate = 1.0"), 17, "strain_rate = 1.0e-300");
    std::ofstream(dir / "small.toml") << text;
    const test::CliResult r = test::run_cli("run -q small.toml", dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("test[0].strain_rate"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("test[1].duration"), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 2) << r.output;
    for (const char* f : {"small_uniaxial.h5", "small_uniaxial.csv", "small_creep.h5", "small_summary.csv"})
        EXPECT_FALSE(std::filesystem::exists(dir / "out" / f)) << f;
}

using test::problems_of;

TEST(LabSceneInput, EachBadValueIsOneProblemNamingItsField)
{
    struct Case {
        std::string from, to, field;
    };
    const Case cases[] = {
        {"passing = [100.0, 90.0, 64.0, 41.0]", "passing = [100.0, 64.0, 90.0, 41.0]", "specimen.grading.passing"},   // not monotonic
        {"passing = [100.0, 90.0, 64.0, 41.0]", "passing = [100.0, 90.0, 64.0, -1.0]", "specimen.grading.passing"},   // outside 0-100
        {"passing = [100.0, 90.0, 64.0, 41.0]", "passing = [120.0, 90.0, 64.0, 41.0]", "specimen.grading.passing"},
        {"cutoff = 0.00475", "cutoff = 0.02", "specimen.grading.cutoff"},                 // above the largest sieve
        {"diameter = 0.03", "diameter = 0.01", "specimen.diameter"},                     // mould below the top size
        {"solid_fraction = 0.50", "solid_fraction = 0.8", "specimen.solid_fraction"},    // unreachable
        {"strain_rate = 1.0", "strain_rate = -1.0", "test[0].strain_rate"},
        {"stress = 2.0e4", "stress = 0.0", "test[1].stress"},
        {"kind = \"creep\"", "kind = \"fatigue\"", "test[1].kind"},
        {"gap_tolerance = 1.0e-4\n", "", "bonds.gap_tolerance"},
        {"[run]\n", "[run]\nsteps = 10\n", "run.steps"},
        {"[output]\n", "[[balls]]\nposition = [0.0, 0.0, 0.0]\nradius = 1.0e-3\nmaterial = \"aggregate\"\n[output]\n", "balls"},
    };
    for (const Case& c : cases) {
        std::string text = small_scene;
        const auto at = text.find(c.from);
        ASSERT_NE(at, std::string::npos) << c.from;
        text.replace(at, c.from.size(), c.to);
        const auto problems = problems_of(text);
        ASSERT_FALSE(problems.empty()) << c.to;
        bool named = false;
        for (const Problem& p : problems) named = named || p.field.find(c.field) != std::string::npos;
        EXPECT_TRUE(named) << c.to << ": first problem " << problems[0].field << " " << problems[0].allowed;
    }
}

TEST(LabSceneInput, RunTableSettingsReachTheSpecimenAndTheTests)
{
    // [run] seed seeds the packing and the strength draws; local_damping is the tests'.
    std::string text = small_scene;
    text.replace(text.find("seed = 3"), 8, "seed = 3\nlocal_damping = 0.3");
    const Scene s = parse_scene(text, "case.toml");
    ASSERT_TRUE(s.specimen && s.specimen->bonds);
    EXPECT_EQ(s.specimen->packing.seed, 3u);
    EXPECT_EQ(s.specimen->bonds->seed, 3u);
    EXPECT_EQ(s.world.settings.local_damping, 0.3);
}

TEST(LabSceneInput, EveryNumberKeepsTheUnitItWasReadIn)
{
    // Studies label their x axis with these (drivers/study.cpp plot_study); the units are the
    // reader's own, named in scene-help.
    const Scene s = parse_scene(small_scene, "case.toml");
    const std::map<std::string, std::string> expected = {
        {"materials.aggregate.density", "kg/m^3"}, {"materials.aggregate.friction", "-"},
        {"specimen.diameter", "m"},                {"bonds.modulus", "Pa"},
        {"bonds.tensile_strength.value", "Pa"},    {"test[0].strain_rate", "1/s"},
        {"test[1].stress", "Pa"},                  {"test[1].ramp_time", "s"}};
    for (const auto& [key, unit] : expected) {
        const auto found = s.key_units.find(key);
        ASSERT_NE(found, s.key_units.end()) << key;
        EXPECT_EQ(found->second, unit) << key;
    }
    EXPECT_EQ(s.key_units.count("bonds.kelvin_modulus"), 0u);   // only keys the file has
}

TEST(LabSceneInput, BadInputThroughTheProgramWritesNothing)
{
    const auto dir = test::scratch_dir("lab_scene_bad");
    std::string text = small_scene;
    text.replace(text.find("solid_fraction = 0.50"), 21, "solid_fraction = 0.80");
    std::ofstream(dir / "bad.toml") << text;
    const test::CliResult r = test::run_cli("run bad.toml", dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("specimen.solid_fraction"), std::string::npos) << r.output;
    EXPECT_EQ(test::list_files(dir), "bad.toml\n");
}

}  // namespace
}  // namespace adem
