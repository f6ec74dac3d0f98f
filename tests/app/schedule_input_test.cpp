// Bad [[schedule]] input (core/check.hpp, InputError): each invalid entry is one problem naming the field
// and its value; through the program it exits 2 and writes nothing. (What a [[schedule]]
// may do to a bond whose closed form a verification case follows is refused by that case:
// tests/verify/scene_reference_test.cpp.)
#include "io/scene.hpp"
#include "support/cli.hpp"
#include "support/scene_support.hpp"

#include <fstream>
#include <gtest/gtest.h>

namespace adem {
namespace {

// Valid: ball 0 pulled from the held ball 1 and reversed at t1 = 2 s; a free ball 2 gets a
// new applied force; the wall a new velocity. Entries out of time order on purpose.
const std::string valid_scene = R"(
[scene]
name = "valid_schedule"

[run]
steps = 10
dt = 2.5e-3

[materials.stone]
density = 2650.0
contact_modulus = 1.0e9
stiffness_ratio = 2.0
friction = 0.5

[[balls]]
position = [0.0, 0.0, 0.0]
radius = 1.0e-3
material = "stone"
fixed = true
velocity = [-1.0e-6, 0.0, 0.0]

[[balls]]
position = [2.0e-3, 0.0, 0.0]
radius = 1.0e-3
material = "stone"
fixed = true

[[balls]]
position = [0.0, 1.0e-2, 0.0]
radius = 1.0e-3
material = "stone"

[[boundary]]
ids = [0]

[[boundary]]
ids = [2]
force = [0.0, 1.0e-6, 0.0]

[[walls]]
kind = "plane"
point = [0.0, 0.0, -1.0e-2]
normal = [0.0, 0.0, 1.0]
friction = 0.3

[[schedule]]
at = 2.0
boundary = 0
velocity = [1.0e-6, 0.0, 0.0]

[[schedule]]
at = 1.0
wall = 0
velocity = [0.0, 0.0, 1.0e-3]

[[schedule]]
at = 0.5
boundary = 1
force = [0.0, -1.0e-6, 0.0]
moment = [0.0, 0.0, 1.0e-9]

[contacts]
ball_ball = "none"

[bonds]
law = "burgers_bond"
maxwell_modulus = 1.0e8
maxwell_viscosity = 1.0e8
kelvin_modulus = 5.0e7
kelvin_viscosity = 2.5e7
stiffness_ratio = 2.0
radius_multiplier = 0.5
pairs = [[0, 1]]
tensile_strength = { distribution = "constant", value = 1.0e9 }
shear_strength = { distribution = "constant", value = 1.0e9 }

[output]
directory = "out"
track_bonds = [[0, 1]]
)";

std::string replaced(const std::string& from, const std::string& to)
{
    const auto at = valid_scene.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    std::string s = valid_scene;
    if (at != std::string::npos) s.replace(at, from.size(), to);
    return s;
}

using test::problems_of;

const std::string reversal = "at = 2.0\nboundary = 0\nvelocity = [1.0e-6, 0.0, 0.0]";
const std::string wall_entry = "at = 1.0\nwall = 0\nvelocity = [0.0, 0.0, 1.0e-3]";
const std::string load_entry = "at = 0.5\nboundary = 1\nforce";

struct BadEntry {
    std::string from, to;   // one edit of the valid scene
    std::string field;      // the field the error must name
    std::string value;      // the value it must quote ("" for a missing field or a whole entry)
};

class InputScheduleBadEntry : public ::testing::TestWithParam<BadEntry> {};

TEST_P(InputScheduleBadEntry, NamesFieldAndValue)
{
    const BadEntry& c = GetParam();
    const auto problems = problems_of(replaced(c.from, c.to));
    ASSERT_EQ(problems.size(), 1u) << "exactly one problem expected for " << c.to;
    EXPECT_EQ(problems[0].field, c.field);
    EXPECT_EQ(problems[0].value, c.value);
    EXPECT_FALSE(problems[0].allowed.empty());
}

// Through the program: exit code 2, the field in the message, no output written.
TEST_P(InputScheduleBadEntry, CliExitsTwoAndWritesNothing)
{
    const BadEntry& c = GetParam();
    const auto dir = test::scratch_dir("schedule_input_cli");
    {
        std::ofstream f(dir / "bad.toml");
        f << replaced(c.from, c.to);
    }
    const test::CliResult r = test::run_cli("run bad.toml", dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("input error: bad.toml: " + c.field), std::string::npos) << r.output;
    EXPECT_EQ(test::list_files(dir), "bad.toml\n") << "no output may be written on bad input";
}

INSTANTIATE_TEST_SUITE_P(
    Schedule, InputScheduleBadEntry,
    ::testing::Values(
        // at: a time on the run's clock, >= 0 and finite.
        BadEntry{"at = 2.0\n", "at = -1.0\n", "schedule[0].at", "-1"},
        BadEntry{"at = 2.0\n", "at = inf\n", "schedule[0].at", "inf"},
        BadEntry{"at = 2.0\n", "at = \"2 s\"\n", "schedule[0].at", "\"2 s\""},
        BadEntry{"at = 2.0\n", "", "schedule[0].at", ""},
        // Exactly one target, in range.
        BadEntry{reversal, reversal + "\nwall = 0", "schedule[0].boundary", ""},
        BadEntry{"boundary = 0\nvelocity = [1.0e-6", "velocity = [1.0e-6", "schedule[0].boundary", ""},
        BadEntry{"boundary = 0\nvelocity = [1.0e-6", "boundary = 2\nvelocity = [1.0e-6", "schedule[0].boundary", "2"},
        BadEntry{"boundary = 0\nvelocity = [1.0e-6", "boundary = -1\nvelocity = [1.0e-6", "schedule[0].boundary", "-1"},
        BadEntry{"wall = 0\n", "wall = 1\n", "schedule[1].wall", "1"},
        // At least one quantity; known keys; three numbers.
        BadEntry{"velocity = [0.0, 0.0, 1.0e-3]", "", "schedule[1]", ""},
        BadEntry{"velocity = [0.0, 0.0, 1.0e-3]", "velocity = [0.0, 0.0, 1.0e-3]\nvelocty = [0.0, 0.0, 1.0e-3]",
                 "schedule[1].velocty",
                 "[ 0.0, 0.0, 0.001 ]"},
        BadEntry{"velocity = [0.0, 0.0, 1.0e-3]", "velocity = [0.0, 1.0e-3]", "schedule[1].velocity",
                 "[ 0.0, 0.001 ]"},
        // A wall takes a velocity only.
        BadEntry{wall_entry, wall_entry + "\nforce = [1.0, 0.0, 0.0]", "schedule[1].force", "[ 1.0, 0.0, 0.0 ]"},
        // Velocity and spin only on prescribed balls (ball 2 is free).
        BadEntry{load_entry, "at = 0.5\nboundary = 1\nspin = [0.0, 0.0, 1.0]\nforce", "schedule[2].spin",
                 "[ 0.0, 0.0, 1.0 ]"}));

TEST(InputScheduleBadEntry, TheValidSceneIsValid) { EXPECT_TRUE(problems_of(valid_scene).empty()); }

// Entries are sorted by at (stable), resolved to the balls of their [[boundary]] entry.
TEST(InputSchedule, EntriesAreSortedByTimeAndResolved)
{
    const Scene s = parse_scene(valid_scene, "case.toml");
    ASSERT_EQ(s.schedule.changes.size(), 3u);
    EXPECT_EQ(s.schedule.changes[0].time, 0.5);
    EXPECT_EQ(s.schedule.changes[0].balls, std::vector<BallId>{2});
    EXPECT_EQ(s.schedule.changes[0].force, Vec3(0.0, -1.0e-6, 0.0));
    EXPECT_EQ(s.schedule.changes[1].time, 1.0);
    EXPECT_EQ(s.schedule.changes[1].wall, 0);
    EXPECT_EQ(s.schedule.changes[2].time, 2.0);
    EXPECT_EQ(s.schedule.changes[2].balls, std::vector<BallId>{0});
    EXPECT_EQ(s.schedule.next, 0u);
}

// Several bad entries are all reported at once.
TEST(InputSchedule, EveryBadEntryIsReportedAtOnce)
{
    std::string s = replaced("at = 2.0\n", "at = -1.0\n");
    s.replace(s.find("wall = 0\n"), 9, "wall = 4\n");
    EXPECT_EQ(problems_of(s).size(), 2u);
}

}  // namespace
}  // namespace adem
