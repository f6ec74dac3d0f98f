// Bad input for the Burger's bond keys (theory.md §6.2): a non-positive,
// non-finite or missing mastic modulus or viscosity, or n_b <= 0, is one clear problem
// naming the field and its value.
#include "io/scene.hpp"
#include "support/cli.hpp"
#include "support/scene_support.hpp"

#include <fstream>
#include <gtest/gtest.h>

namespace adem {
namespace {

// A valid Burger's bond scene; each test breaks one line of it.
const std::string valid_scene = R"(
[scene]
name = "valid_burgers"

[run]
steps = 10
dt = 1.0e-7

[materials.stone]
density = 2650.0
contact_modulus = 1.0e9
stiffness_ratio = 2.0
friction = 0.5

[[balls]]
position = [0.0, 0.0, 0.0]
radius = 1.0e-3
material = "stone"

[[balls]]
position = [2.0e-3, 0.0, 0.0]
radius = 1.0e-3
material = "stone"
fixed = true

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
tensile_strength = { distribution = "constant", value = 1.0e6 }
shear_strength = { distribution = "constant", value = 1.0e6 }

[output]
directory = "out"
track_bonds = [[0, 1]]
)";

std::string replaced(const std::string& from, const std::string& to)
{
    const auto at = valid_scene.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    std::string s = valid_scene;
    s.replace(at, from.size(), to);
    return s;
}

using test::problems_of;

struct BadField {
    std::string from, to;   // one edit of the valid scene
    std::string field;      // the field the error must name
    std::string value;      // the value it must quote ("" for a missing field)
};

class InputBurgersBadField : public ::testing::TestWithParam<BadField> {};

TEST_P(InputBurgersBadField, NamesFieldAndValue)
{
    const BadField& c = GetParam();
    const auto problems = problems_of(replaced(c.from, c.to));
    ASSERT_EQ(problems.size(), 1u) << "exactly one problem expected for " << c.to;
    EXPECT_EQ(problems[0].field, c.field);
    EXPECT_EQ(problems[0].value, c.value);
    EXPECT_FALSE(problems[0].allowed.empty());
}

INSTANTIATE_TEST_SUITE_P(
    Burgers, InputBurgersBadField,
    ::testing::Values(
        // Non-positive: every constant of theory.md §5 is a divisor or a spring (> 0).
        BadField{"maxwell_modulus = 1.0e8", "maxwell_modulus = 0.0", "bonds.maxwell_modulus", "0"},
        BadField{"maxwell_modulus = 1.0e8", "maxwell_modulus = -1.0e8", "bonds.maxwell_modulus", "-1e+08"},
        BadField{"maxwell_viscosity = 1.0e8", "maxwell_viscosity = 0.0", "bonds.maxwell_viscosity", "0"},
        BadField{"maxwell_viscosity = 1.0e8", "maxwell_viscosity = -5", "bonds.maxwell_viscosity", "-5"},
        BadField{"kelvin_modulus = 5.0e7", "kelvin_modulus = 0.0", "bonds.kelvin_modulus", "0"},
        BadField{"kelvin_modulus = 5.0e7", "kelvin_modulus = -5.0e7", "bonds.kelvin_modulus", "-5e+07"},
        BadField{"kelvin_viscosity = 2.5e7", "kelvin_viscosity = 0.0", "bonds.kelvin_viscosity", "0"},
        BadField{"kelvin_viscosity = 2.5e7", "kelvin_viscosity = -2.5e7", "bonds.kelvin_viscosity", "-2.5e+07"},
        // Non-finite: K_k = inf is inf/inf in the update (laws/burgers_channel.hpp); NaN passes no test.
        BadField{"kelvin_modulus = 5.0e7", "kelvin_modulus = inf", "bonds.kelvin_modulus", "inf"},
        BadField{"maxwell_viscosity = 1.0e8", "maxwell_viscosity = nan", "bonds.maxwell_viscosity", "nan"},
        BadField{"maxwell_modulus = 1.0e8", "maxwell_modulus = \"1e8\"", "bonds.maxwell_modulus", "\"1e8\""},
        // n_b <= 0: shear and twist channels are the normal ones divided by n_b (theory.md §6.1).
        BadField{"stiffness_ratio = 2.0\nradius_multiplier", "stiffness_ratio = 0.0\nradius_multiplier",
                 "bonds.stiffness_ratio", "0"},
        BadField{"stiffness_ratio = 2.0\nradius_multiplier", "stiffness_ratio = -2.0\nradius_multiplier",
                 "bonds.stiffness_ratio", "-2"},
        // Missing.
        BadField{"maxwell_modulus = 1.0e8\n", "", "bonds.maxwell_modulus", ""},
        BadField{"maxwell_viscosity = 1.0e8\n", "", "bonds.maxwell_viscosity", ""},
        BadField{"kelvin_modulus = 5.0e7\n", "", "bonds.kelvin_modulus", ""},
        BadField{"kelvin_viscosity = 2.5e7\n", "", "bonds.kelvin_viscosity", ""},
        BadField{"stiffness_ratio = 2.0\nradius_multiplier", "radius_multiplier", "bonds.stiffness_ratio", ""},
        // A parallel-bond key in a Burger's bond table is unknown there.
        BadField{"maxwell_modulus = 1.0e8", "maxwell_modulus = 1.0e8\nmodulus = 1.0e9", "bonds.modulus", "1e+09"},
        // The closed-form columns are gone from the product (verification computes them):
        // an old scene's [output] reference is an unknown key, not silently ignored.
        BadField{"track_bonds = [[0, 1]]\n", "track_bonds = [[0, 1]]\nreference = \"burgers_creep\"\n",
                 "output.reference", "\"burgers_creep\""}));

TEST(InputBurgersBadField, TheValidSceneIsValid) { EXPECT_TRUE(problems_of(valid_scene).empty()); }

TEST(InputBurgersBadField, EveryBadConstantIsReportedAtOnce)
{
    std::string s = replaced("maxwell_modulus = 1.0e8", "maxwell_modulus = 0.0");
    s.replace(s.find("kelvin_viscosity = 2.5e7"), 24, "kelvin_viscosity = -1.0");
    EXPECT_EQ(problems_of(s).size(), 2u);
}

// Through the program: message format, exit code, nothing written.
TEST(InputBurgersCli, BadViscosityExitsNonZeroAndWritesNothing)
{
    const auto dir = test::scratch_dir("burgers_input_cli");
    {
        std::ofstream f(dir / "bad.toml");
        f << replaced("kelvin_viscosity = 2.5e7", "kelvin_viscosity = -2.5e7");
    }
    const test::CliResult r = test::run_cli("run bad.toml", dir);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("input error: bad.toml: bonds.kelvin_viscosity = -2.5e+07: must be > 0"), std::string::npos)
        << r.output;
    EXPECT_EQ(test::list_files(dir), "bad.toml\n") << "no output may be written on bad input";
}

}  // namespace
}  // namespace adem
