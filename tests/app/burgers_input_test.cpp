// Bad input for the Burger's bond keys (theory.md §6.2): a non-positive,
// non-finite or missing mastic modulus or viscosity, or n_b <= 0, is one clear problem
// naming the field and its value. The per-contact alternative (contact_k_maxwell, ...):
// read into the bond's normal channel as given; both sets, or part of one, refused key by key.
#include "io/scene.hpp"
#include "support/cli.hpp"
#include "support/law_support.hpp"
#include "support/scene_support.hpp"

#include <algorithm>
#include <fstream>
#include <gtest/gtest.h>
#include <set>
#include <variant>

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

// ---- the per-contact constants of the normal channel (theory.md §6.2) ----------------

const std::string mastic_lines = "maxwell_modulus = 1.0e8\nmaxwell_viscosity = 1.0e8\nkelvin_modulus = 5.0e7\n"
                                 "kelvin_viscosity = 2.5e7\n";
const std::string per_contact_lines = "contact_k_maxwell = 4.0e4\ncontact_c_maxwell = 4.0e4\n"
                                      "contact_k_kelvin = 2.0e4\ncontact_c_kelvin = 1.0e4\n";   // tau_m = 1 s, tau_k = 0.5 s

// The valid scene with the per-contact constants in place of the mastic's moduli.
std::string per_contact_scene() { return replaced(mastic_lines, per_contact_lines); }

std::string per_contact_replaced(const std::string& from, const std::string& to)
{
    std::string s = per_contact_scene();
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    s.replace(at, from.size(), to);
    return s;
}

using test::rel;

TEST(InputBurgersPerContact, BondNormalChannelIsTheGivenConstants)
{
    const Scene s = parse_scene(per_contact_scene(), "case.toml");
    ASSERT_TRUE(s.bonds);
    ASSERT_TRUE(std::holds_alternative<PerContactBurgers>(s.bonds->burgers));
    ASSERT_EQ(s.world.burgers_bonds.size(), 1u);
    const BurgersBond::Params& p = s.world.burgers_bonds.front().params;
    const double k_m = 4.0e4, c_m = 4.0e4, k_k = 2.0e4, c_k = 1.0e4, n_b = 2.0;   // the scene's [bonds]
    const double r_bar = 0.5 * 1.0e-3;                                             // lambda min(R_a, R_b), seed Eq. 5
    // theory.md §6.2: normal = the constants, shear = normal / n_b, bending = normal I/A
    // = normal R_bar^2/4, twist = shear J/A = shear R_bar^2/2. (K/A) x (disk integral):
    // a few roundings of 1.1e-16 each, so 1e-14.
    const struct {
        const BurgersChannel::Params& got;
        double factor;
        const char* name;
    } channels[] = {{p.normal, 1.0, "normal"},
                    {p.shear, 1.0 / n_b, "shear"},
                    {p.bending, r_bar * r_bar / 4.0, "bending"},
                    {p.twist, r_bar * r_bar / 2.0 / n_b, "twist"}};
    for (const auto& c : channels) {
        EXPECT_LT(rel(c.got.k_maxwell, k_m * c.factor, k_m * c.factor), 1e-14) << c.name;
        EXPECT_LT(rel(c.got.c_maxwell, c_m * c.factor, c_m * c.factor), 1e-14) << c.name;
        EXPECT_LT(rel(c.got.k_kelvin, k_k * c.factor, k_k * c.factor), 1e-14) << c.name;
        EXPECT_LT(rel(c.got.c_kelvin, c_k * c.factor, c_k * c.factor), 1e-14) << c.name;
    }
    EXPECT_EQ(s.key_units.at("bonds.contact_c_maxwell"), "N s/m");
}

// Through the program: the scene runs and writes its results.
TEST(InputBurgersPerContact, SceneRuns)
{
    const auto dir = test::scratch_dir("burgers_per_contact_run");
    std::ofstream(dir / "per_contact.toml") << per_contact_scene();
    const test::CliResult r = test::run_cli("run -q per_contact.toml", dir);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / "valid_burgers.csv")) << test::list_files(dir);
}

class InputBurgersPerContactBadField : public ::testing::TestWithParam<BadField> {};

TEST_P(InputBurgersPerContactBadField, NamesFieldAndValue)
{
    const BadField& c = GetParam();
    const auto problems = problems_of(per_contact_replaced(c.from, c.to));
    ASSERT_EQ(problems.size(), 1u) << "exactly one problem expected for " << c.to;
    EXPECT_EQ(problems[0].field, c.field);
    EXPECT_EQ(problems[0].value, c.value);
    EXPECT_FALSE(problems[0].allowed.empty());
}

INSTANTIATE_TEST_SUITE_P(
    Burgers, InputBurgersPerContactBadField,
    ::testing::Values(
        // Non-positive or non-finite: as the mastic's moduli, every constant is a spring or a divisor.
        BadField{"contact_k_maxwell = 4.0e4", "contact_k_maxwell = 0.0", "bonds.contact_k_maxwell", "0"},
        BadField{"contact_c_maxwell = 4.0e4", "contact_c_maxwell = -4.0e4", "bonds.contact_c_maxwell", "-40000"},
        BadField{"contact_k_kelvin = 2.0e4", "contact_k_kelvin = inf", "bonds.contact_k_kelvin", "inf"},
        BadField{"contact_c_kelvin = 1.0e4", "contact_c_kelvin = nan", "bonds.contact_c_kelvin", "nan"},
        BadField{"contact_k_maxwell = 4.0e4", "contact_k_maxwell = \"4e4\"", "bonds.contact_k_maxwell", "\"4e4\""},
        // Part of the set: the missing key is named.
        BadField{"contact_k_maxwell = 4.0e4\n", "", "bonds.contact_k_maxwell", ""},
        BadField{"contact_c_maxwell = 4.0e4\n", "", "bonds.contact_c_maxwell", ""},
        BadField{"contact_k_kelvin = 2.0e4\n", "", "bonds.contact_k_kelvin", ""},
        BadField{"contact_c_kelvin = 1.0e4\n", "", "bonds.contact_c_kelvin", ""},
        // A mastic modulus beside the per-contact constants: that key is named.
        BadField{"contact_k_kelvin = 2.0e4\n", "contact_k_kelvin = 2.0e4\nkelvin_modulus = 5.0e7\n",
                 "bonds.kelvin_modulus", "5e+07"}));

// A per-contact constant beside the mastic's moduli: that key is named.
TEST(InputBurgersPerContactBadField, PerContactKeyBesideTheMasticIsNamed)
{
    const auto problems = problems_of(replaced(mastic_lines, mastic_lines + "contact_c_maxwell = 4.0e4\n"));
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].field, "bonds.contact_c_maxwell");
    EXPECT_EQ(problems[0].value, "40000");
    EXPECT_NE(problems[0].allowed.find("maxwell_modulus"), std::string::npos) << problems[0].allowed;
}

// Both sets whole: one line per key of the set given beside the other (the per-contact one on a tie).
TEST(InputBurgersPerContactBadField, BothSetsAreRefusedKeyByKey)
{
    const auto problems = problems_of(replaced(mastic_lines, mastic_lines + per_contact_lines));
    std::set<std::string> fields;
    for (const Problem& p : problems) fields.insert(p.field);
    EXPECT_EQ(problems.size(), 4u);
    EXPECT_EQ(fields, (std::set<std::string>{"bonds.contact_k_maxwell", "bonds.contact_c_maxwell",
                                             "bonds.contact_k_kelvin", "bonds.contact_c_kelvin"}));
}

// Half of the set: both missing keys are named, nothing else.
TEST(InputBurgersPerContactBadField, EveryMissingKeyIsNamed)
{
    const auto problems = problems_of(per_contact_replaced("contact_k_kelvin = 2.0e4\ncontact_c_kelvin = 1.0e4\n", ""));
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(problems[0].field, "bonds.contact_k_kelvin");
    EXPECT_EQ(problems[1].field, "bonds.contact_c_kelvin");
}

// Neither set: one line naming [bonds] and both ways to give the constants.
TEST(InputBurgersPerContactBadField, NeitherSetIsOneLineNamingBoth)
{
    const auto problems = problems_of(replaced(mastic_lines, ""));
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].field, "bonds");
    EXPECT_NE(problems[0].allowed.find("kelvin_viscosity"), std::string::npos) << problems[0].allowed;
    EXPECT_NE(problems[0].allowed.find("contact_c_kelvin"), std::string::npos) << problems[0].allowed;
}

TEST(InputBurgersPerContactBadField, TheValidSceneIsValid) { EXPECT_TRUE(problems_of(per_contact_scene()).empty()); }

}  // namespace
}  // namespace adem
