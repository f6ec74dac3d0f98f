// The closed form a two-ball Burger's scene follows (verification/cases/burgers/scene_reference.hpp)
// is refused for a load history it cannot describe (theory.md §5.2): the constant-rate form
// follows one reversal at the same speed, the creep form a constant pull, both a tracked
// Burger's bond; each refusal names the [[schedule]] entry or key. The scene is that of
// tests/app/schedule_input_test.cpp: ball 0 pulled from the held ball 1 and reversed at t1.
#include "cases/burgers/scene_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace adem::verify {
namespace {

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

std::vector<Problem> refusals(const std::string& text, BondReference::Load load)
{
    try {
        bond_reference(parse_scene(text, "case.toml"), load, 2.5e-3);
    } catch (const InputError& e) {
        return e.problems();
    }
    return {};
}

const std::string reversal = "at = 2.0\nboundary = 0\nvelocity = [1.0e-6, 0.0, 0.0]";

struct Refused {
    std::string from, to;         // one edit of the valid scene
    BondReference::Load load;
    std::string field, value;     // what the refusal must name
};

class BurgersSceneReferenceRefuses : public ::testing::TestWithParam<Refused> {};

TEST_P(BurgersSceneReferenceRefuses, NamesTheEntry)
{
    const Refused& c = GetParam();
    const auto problems = refusals(replaced(c.from, c.to), c.load);
    ASSERT_EQ(problems.size(), 1u) << "exactly one refusal expected for " << c.to;
    EXPECT_EQ(problems[0].field, c.field);
    EXPECT_EQ(problems[0].value, c.value);
    EXPECT_FALSE(problems[0].allowed.empty());
}

INSTANTIATE_TEST_SUITE_P(
    Schedule, BurgersSceneReferenceRefuses,
    ::testing::Values(
        // What the constant-rate form cannot follow: another speed, a second change, a spin.
        Refused{"velocity = [1.0e-6, 0.0, 0.0]", "velocity = [2.0e-6, 0.0, 0.0]", BondReference::Load::rate,
                "schedule[0].velocity", "[2e-06, 0, 0]"},
        Refused{"velocity = [1.0e-6, 0.0, 0.0]", "velocity = [1.0e-6, 1.0e-7, 0.0]", BondReference::Load::rate,
                "schedule[0].velocity", "[1e-06, 1e-07, 0]"},
        Refused{reversal, reversal + "\n\n[[schedule]]\nat = 3.0\nboundary = 0\nvelocity = [-1.0e-6, 0.0, 0.0]",
                BondReference::Load::rate, "schedule[1]", ""},
        Refused{reversal, reversal + "\nspin = [0.0, 0.0, 1.0e-3]", BondReference::Load::rate, "schedule[0]", ""},
        // The creep form follows a constant pull: no change of the bond's balls.
        Refused{"track_bonds = [[0, 1]]", "track_bonds = [[0, 1]]", BondReference::Load::creep, "schedule[0]", ""},
        // Both need a tracked Burger's bond.
        Refused{"track_bonds = [[0, 1]]\n", "", BondReference::Load::rate, "output.track_bonds", ""},
        Refused{"law = \"burgers_bond\"\nmaxwell_modulus = 1.0e8\nmaxwell_viscosity = 1.0e8\n"
                "kelvin_modulus = 5.0e7\nkelvin_viscosity = 2.5e7",
                "law = \"parallel_bond\"\nmodulus = 1.0e9", BondReference::Load::rate, "output.track_bonds", ""}));

// The valid scene is one the constant-rate form follows: v = (v_0 - v_1) . n = -1e-6 m/s,
// reversed at the step boundary of t = 2 s; constants from the [bonds] moduli (theory.md
// §6.2: E/(R_a + R_b) over A = pi (0.5 mm)^2), to round-off.
TEST(BurgersSceneReference, FollowsTheValidSceneFromItsOwnConstants)
{
    const BondReference r = bond_reference(parse_scene(valid_scene, "case.toml"), BondReference::Load::rate, 2.5e-3);
    const double a_over_l = std::numbers::pi * 0.25e-6 / 2.0e-3;
    EXPECT_NEAR(r.normal.k_maxwell, 1.0e8 * a_over_l, 1e-14 * 1.0e8 * a_over_l);
    EXPECT_NEAR(r.normal.c_kelvin, 2.5e7 * a_over_l, 1e-14 * 2.5e7 * a_over_l);
    EXPECT_NEAR(r.rate, -1.0e-6, 1e-20);
    ASSERT_TRUE(r.reversal.has_value());
    EXPECT_NEAR(*r.reversal, 2.0, 1e-12);
    EXPECT_NEAR(r.stretch(3.0), 1.0e-6, 1e-18);   // -v (2 t1 - t)
    EXPECT_TRUE(refusals(valid_scene, BondReference::Load::rate).empty());
}

}  // namespace
}  // namespace adem::verify
