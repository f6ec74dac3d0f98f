// support/scene_support.cpp
#include "support/scene_support.hpp"

#include "io/scene.hpp"

namespace adem::test {

const std::string valid_scene = R"(
[scene]
name = "valid"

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

[[walls]]
kind = "plane"
point = [0.0, 0.0, -1.0e-3]
normal = [0.0, 0.0, 1.0]
friction = 0.3

[contacts]
ball_ball = "linear"

[bonds]
law = "parallel_bond"
modulus = 1.0e9
stiffness_ratio = 2.0
radius_multiplier = 0.5
pairs = [[0, 1]]
tensile_strength = { distribution = "constant", value = 1.0e6 }
shear_strength = { distribution = "weibull", shape = 3.0, scale = 1.0e6 }

[output]
directory = "out"
)";


std::vector<Problem> problems_of(const std::string& text)
{
    try {
        parse_scene(text, "case.toml");
    } catch (const InputError& e) {
        return e.problems();
    }
    return {};
}

std::string small_specimen_scene()
{
    return R"(
[scene]
name = "small"
[run]
seed = 3
[materials.aggregate]
density = 2650.0
contact_modulus = 1.0e9
stiffness_ratio = 2.0
friction = 0.5
[specimen]
material = "aggregate"
diameter = 0.03
height = 0.03
solid_fraction = 0.50
[specimen.grading]
sieve = [0.0125, 0.0095, 0.00475, 0.00236]
passing = [100.0, 90.0, 64.0, 41.0]
cutoff = 0.00475
[contacts]
ball_ball = "linear"
[bonds]
law = "parallel_bond"
modulus = 1.0e9
stiffness_ratio = 2.0
radius_multiplier = 0.5
gap_tolerance = 1.0e-4
tensile_strength = { distribution = "constant", value = 1.0e12 }
shear_strength = { distribution = "constant", value = 1.0e12 }
[[test]]
kind = "uniaxial"
strain_rate = 1.0
target_strain = 2.0e-4
record_every = 10
[[test]]
kind = "creep"
stress = 2.0e4
ramp_time = 5.0e-4
duration = 1.0e-3
record_every = 10
[output]
directory = "out"
)";
}

}  // namespace adem::test
