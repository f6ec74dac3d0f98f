// Bad scene input (core/check.hpp, InputError): every invalid field gives one clear line naming the
// file, the field, the value and what is allowed; the program exits non-zero and
// writes no output file.
#include "io/scene.hpp"
#include "support/cli.hpp"
#include "support/scene_support.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <regex>

namespace adem {
namespace {

using test::valid_scene;

std::string replaced(const std::string& from, const std::string& to)
{
    const auto at = valid_scene.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    std::string s = valid_scene;
    s.replace(at, from.size(), to);
    return s;
}

// The problems of a scene text, as "field = value: allowed" lines.
using test::problems_of;

struct BadField {
    std::string from, to;   // one edit of the valid scene
    std::string field;      // the field the error must name
    std::string value;      // the value it must quote ("" for a missing field)
};

class InputBadField : public ::testing::TestWithParam<BadField> {};

TEST_P(InputBadField, NamesFieldAndValue)
{
    const BadField& c = GetParam();
    const auto problems = problems_of(replaced(c.from, c.to));
    ASSERT_EQ(problems.size(), 1u) << "exactly one problem expected for " << c.to;
    EXPECT_EQ(problems[0].field, c.field);
    EXPECT_EQ(problems[0].value, c.value);
    EXPECT_FALSE(problems[0].allowed.empty());
}

INSTANTIATE_TEST_SUITE_P(
    Scene, InputBadField,
    ::testing::Values(
        BadField{"radius = 1.0e-3\nmaterial = \"stone\"\n\n[[balls]]", "radius = -1.0e-3\nmaterial = \"stone\"\n\n[[balls]]",
                 "balls[0].radius", "-0.001"},
        BadField{"contact_modulus = 1.0e9", "contact_modulus = 0.0", "materials.stone.contact_modulus", "0"},
        BadField{"stiffness_ratio = 2.0\nfriction", "stiffness_ratio = 0.0\nfriction", "materials.stone.stiffness_ratio", "0"},
        BadField{"stiffness_ratio = 2.0\nfriction", "stiffness_ratio = -1\nfriction", "materials.stone.stiffness_ratio", "-1"},
        BadField{"density = 2650.0", "density = -2650.0", "materials.stone.density", "-2650"},
        BadField{"friction = 0.5", "friction = -0.5", "materials.stone.friction", "-0.5"},
        BadField{"ball_ball = \"linear\"", "ball_ball = \"hertz\"", "contacts.ball_ball", "\"hertz\""},
        BadField{"law = \"parallel_bond\"", "law = \"paralel_bond\"", "bonds.law", "\"paralel_bond\""},
        BadField{"\nmodulus = 1.0e9", "\nmodulus = 0.0", "bonds.modulus", "0"},
        BadField{"stiffness_ratio = 2.0\nradius_multiplier", "stiffness_ratio = 0.0\nradius_multiplier",
                 "bonds.stiffness_ratio", "0"},
        BadField{"radius_multiplier = 0.5", "radius_multiplier = 0.0", "bonds.radius_multiplier", "0"},
        BadField{"radius_multiplier = 0.5", "radius_multiplier = 1.5", "bonds.radius_multiplier", "1.5"},
        BadField{"value = 1.0e6", "value = 0.0", "bonds.tensile_strength.value", "0"},
        BadField{"scale = 1.0e6", "scale = -1.0e6", "bonds.shear_strength.scale", "-1e+06"},
        BadField{"shape = 3.0", "shape = 0.0", "bonds.shear_strength.shape", "0"},
        BadField{"{ distribution = \"constant\"", "{ distribution = \"uniform\"", "bonds.tensile_strength.distribution",
                 "\"uniform\""},
        BadField{"dt = 1.0e-7", "dt = 0.0", "run.dt", "0"},
        BadField{"dt = 1.0e-7", "dt = -1.0e-7", "run.dt", "-1e-07"},
        BadField{"steps = 10", "steps = 0", "run.steps", "0"},
        BadField{"friction = 0.3", "friction = -0.3", "walls[0].friction", "-0.3"},
        BadField{"normal = [0.0, 0.0, 1.0]", "normal = [0.0, 0.0]", "walls[0].normal", "[ 0.0, 0.0 ]"},
        BadField{"kind = \"plane\"", "kind = \"sphere\"", "walls[0].kind", "\"sphere\""},
        BadField{"material = \"stone\"\n\n[[balls]]", "material = \"granite\"\n\n[[balls]]", "balls[0].material",
                 "\"granite\""},
        BadField{"pairs = [[0, 1]]", "pairs = [[0, 7]]", "bonds.pairs", "[ [ 0, 7 ] ]"},
        // Missing fields.
        BadField{"contact_modulus = 1.0e9\n", "", "materials.stone.contact_modulus", ""},
        BadField{"steps = 10\n", "", "run.steps", ""},
        BadField{"radius_multiplier = 0.5\n", "", "bonds.radius_multiplier", ""},
        BadField{"tensile_strength = { distribution = \"constant\", value = 1.0e6 }\n", "", "bonds.tensile_strength", ""},
        // Unknown keys.
        BadField{"dt = 1.0e-7", "dt = 1.0e-7\ntime_step = 1.0e-7", "run.time_step", "1e-07"}));

TEST(InputBadField, UnknownKeySuggestsTheNearestKnownOne)
{
    // A misspelt required key is two problems: the unknown key (with a hint) and the missing one.
    const auto problems = problems_of(replaced("density = 2650.0", "densty = 2650.0"));
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(problems[0].field, "materials.stone.densty");
    EXPECT_EQ(problems[0].value, "2650");
    EXPECT_NE(problems[0].allowed.find("did you mean \"density\""), std::string::npos) << problems[0].allowed;
    EXPECT_EQ(problems[1].field, "materials.stone.density");
}

TEST(InputBadField, EveryProblemIsReportedAtOnce)
{
    std::string s = replaced("density = 2650.0", "density = -1.0");
    s.replace(s.find("friction = 0.5"), 14, "friction = -1.0");
    EXPECT_EQ(problems_of(s).size(), 2u);
}

TEST(InputBadField, TheValidSceneIsValid) { EXPECT_TRUE(problems_of(valid_scene).empty()); }

TEST(InputBadField, SyntaxErrorNamesLineAndColumn)
{
    const auto problems = problems_of(replaced("steps = 10", "steps = = 10"));
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_NE(problems[0].value.find("line "), std::string::npos);
}

// Through the program: message format, exit code, nothing written.
TEST(InputCli, BadSceneExitsNonZeroAndWritesNothing)
{
    const auto dir = test::scratch_dir("input_cli");
    {
        std::ofstream f(dir / "bad.toml");
        f << replaced("radius_multiplier = 0.5", "radius_multiplier = 1.5");
    }
    const test::CliResult r = test::run_cli("run bad.toml", dir);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("input error: bad.toml: bonds.radius_multiplier = 1.5: must be in (0, 1]"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(test::list_files(dir), "bad.toml\n") << "no output may be written on bad input";
}

TEST(InputCli, MissingFileIsAnError)
{
    const auto dir = test::scratch_dir("input_missing");
    const test::CliResult r = test::run_cli("run nothing_here.toml", dir);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("nothing_here.toml"), std::string::npos) << r.output;
    EXPECT_EQ(test::list_files(dir), "");
}

TEST(InputCli, TimeStepAboveTheLimitIsRefused)
{
    // One ball on one bond to a held ball: the estimate is sqrt(m / (K_nb A + K_sb A)) or the
    // rotational one, both below 1e-5 s (theory.md §7.3); 1e-4 s must be refused.
    const auto dir = test::scratch_dir("input_dt");
    std::string s = replaced("dt = 1.0e-7", "dt = 1.0e-4");
    s.replace(s.find("radius = 1.0e-3\nmaterial = \"stone\"\n\n[[walls]]"), 0, "fixed = true\n");
    {
        std::ofstream f(dir / "fast.toml");
        f << s;
    }
    const test::CliResult r = test::run_cli("run fast.toml", dir);
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("exceeds the estimated stable limit"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("ball 0"), std::string::npos) << r.output;
    EXPECT_EQ(test::list_files(dir), "fast.toml\n");
}

TEST(InputCli, HelpExplainsEverySubcommand)
{
    const auto dir = test::scratch_dir("input_help");
    const test::CliResult r = test::run_cli("--help", dir);
    EXPECT_EQ(r.exit_code, 0);
    for (const char* sub : {"run", "check", "scene-help"}) EXPECT_NE(r.output.find(sub), std::string::npos) << sub;
}

}  // namespace
}  // namespace adem
