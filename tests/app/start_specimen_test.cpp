// A plain scene that starts from a saved specimen ([start], io/scene.cpp read_start): the
// shipped creep-recovery scene on a small specimen made here holds its servo platen at the
// scheduled stresses, the other platen stays put, and walls are named by name or index;
// bad [start], [[servo]] and [[schedule]] input is one problem each.
#include "io/scene.hpp"
#include "lab/lab_tests.hpp"
#include "support/cli.hpp"
#include "support/scene_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

namespace adem {
namespace {

namespace fs = std::filesystem;

// The small specimen of tests/support/scene_support.hpp, made only (no test).
std::string specimen_scene()
{
    std::string text = test::small_specimen_scene();
    text.erase(text.find("[[test]]"), text.find("[output]") - text.find("[[test]]"));
    return text.replace(text.find("[output]"), 8, "[[test]]\nkind = \"none\"\n[output]");
}

// The shipped scene with the specimen made here; the rest as shipped.
std::string shipped_on(const std::string& specimen)
{
    std::ifstream in(test::source_path("paper/scenes/creep_recovery.toml"));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string from = "specimen = \"results/dense_graded_specimen.h5\"";
    text.replace(text.find(from), from.size(), "specimen = \"" + specimen + "\"");
    text.replace(text.find("directory = \"results\""), 21, "directory = \"out\"");
    return text;
}

fs::path made_specimen(const fs::path& dir)
{
    std::ofstream(dir / "small.toml") << specimen_scene();
    const test::CliResult r = test::run_cli("run -q small.toml", dir);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return dir / "out" / "small_specimen.h5";
}

// The value of `column` in the history row nearest to time t.
double at_time(const test::Columns& h, const std::string& column, double t)
{
    const auto& time = h.at("time");
    std::size_t best = 0;
    for (std::size_t k = 0; k < time.size(); ++k)
        if (std::abs(time[k] - t) < std::abs(time[best] - t)) best = k;
    return h.at(column)[best];
}

TEST(StartFromSpecimen, CreepRecoveryHoldsTheServoStressesAndKeepsTheBottomPlaten)
{
    const fs::path dir = test::scratch_dir("start_creep_recovery");
    made_specimen(dir);
    std::ofstream(dir / "cr.toml") << shipped_on("out/small_specimen.h5");
    const test::CliResult r = test::run_cli("run cr.toml", dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const test::Columns h = test::read_history(dir / "out" / "creep_recovery.csv");
    ASSERT_TRUE(h.count("servo.top_platen.stress")) << r.output;
    // Held within 1 % at the end of the creep hold (t = 29 ms) and of the recovery (55 ms):
    // the servo of the creep test holds 2 % RMS on a creeping specimen, this one is elastic.
    EXPECT_NEAR(at_time(h, "servo.top_platen.stress", 0.029), 2.0e5, 2.0e3);
    EXPECT_EQ(at_time(h, "servo.top_platen.target_stress", 0.029), 2.0e5);
    EXPECT_NEAR(at_time(h, "servo.top_platen.stress", 0.055), 1.0e4, 1.0e2);
    // Halfway through the recovery ramp (5 ms from 30 ms) the target is halfway.
    EXPECT_NEAR(at_time(h, "servo.top_platen.target_stress", 0.0325), 1.05e5, 0.05e5);
    // The bottom platen is not a servo and has no scheduled motion: it does not move.
    const auto& z = h.at("wall.bottom_platen.position_z");
    EXPECT_EQ(z.front(), z.back());
    // The top platen went down under 200 kPa and came back up (elastic bonds).
    const double z0 = at_time(h, "wall.top_platen.position_z", 0.0);
    const double z_creep = at_time(h, "wall.top_platen.position_z", 0.029);
    EXPECT_LT(z_creep, z0);
    EXPECT_GT(at_time(h, "wall.top_platen.position_z", 0.055), z_creep);
}

TEST(StartFromSpecimenInput, WallsByNameOrIndexAndEachBadValueIsOneProblem)
{
    const fs::path dir = test::scratch_dir("start_input");
    const fs::path specimen = made_specimen(dir);
    const std::string good = shipped_on(specimen.string());
    const Scene s = parse_scene(good, "case.toml");
    ASSERT_EQ(s.servos.size(), 1u);
    const int top = s.servos[0].wall;
    EXPECT_EQ(s.world.walls[top].name, "top_platen");
    ASSERT_EQ(s.schedule.changes.size(), 2u);
    EXPECT_EQ(s.schedule.changes[0].wall, top);
    EXPECT_GT(s.world.balls.size(), 20u);   // the saved specimen's balls
    std::string by_index = good;
    by_index.replace(by_index.find("wall = \"top_platen\"\nstress = 2.0e5"), 19, "wall = " + std::to_string(top));
    EXPECT_EQ(parse_scene(by_index, "case.toml").schedule.changes[0].wall, top);

    struct Case {
        std::string from, to, field, says;
    };
    const Case cases[] = {
        {specimen.string(), "nowhere_specimen.h5", "start.specimen", "no such file"},
        {"wall = \"top_platen\"\nstress = 2.0e5", "wall = \"top\"\nstress = 2.0e5", "schedule[0].wall", "\"top_platen\""},
        {"wall = \"top_platen\"\nstress = 2.0e5", "wall = 7\nstress = 2.0e5", "schedule[0].wall", "0 to 1"},
        {"wall = \"top_platen\"\nstress = 2.0e5", "wall = \"bottom_platen\"\nstress = 2.0e5", "schedule[0].stress",
         "no [[servo]]"},
        {"stress = 2.0e5", "stress = 2.0e5\nvelocity = [0.0, 0.0, 0.0]", "schedule[0].stress", "not both"},
        {"max_speed = 0.1", "max_speed = -0.1", "servo[0].max_speed", "> 0"},
        {"ramp_time = 5.0e-3", "ramp_time = 5.0e-3\ngain = 1.5", "servo[0].gain", "(0, 1)"},
        {"[run]", "[materials.x]\ndensity = 1.0\n[run]", "materials", "not used with [start]"},
        {"duration = 5.5e-2", "", "run.steps", "exactly one"},
    };
    for (const Case& c : cases) {
        std::string text = good;
        const auto at = text.find(c.from);
        ASSERT_NE(at, std::string::npos) << c.from;
        text.replace(at, c.from.size(), c.to);
        const auto problems = test::problems_of(text);
        ASSERT_EQ(problems.size(), 1u) << c.to << ": " << (problems.empty() ? "" : problems[0].field + " " + problems[1].field);
        EXPECT_EQ(problems[0].field, c.field) << c.to;
        EXPECT_NE(problems[0].allowed.find(c.says), std::string::npos) << c.to << ": " << problems[0].allowed;
    }
}

TEST(StartFromSpecimen, AScheduledVelocityTurnsTheServoOff)
{
    std::vector<WallServo> servos(1);
    servos[0].wall = 1;
    servos[0].stress = 1.0e4;
    servos[0].ramp_from = 1.0e4;
    servos[0].ramp_time = 1.0e-3;
    ScheduledChange up;
    up.wall = 1;
    up.time = 2.0e-3;
    up.stress = 3.0e4;
    retarget(servos, up, 1.0e-6);
    EXPECT_TRUE(servos[0].active);
    // Linear from 1e4 to 3e4 over 1 ms from the scheduled time (the step's end: t + dt).
    EXPECT_NEAR(servo_target(servos[0], 2.5e-3 - 1.0e-6, 1.0e-6), 2.0e4, 1e-6);   // round-off of a few flops
    EXPECT_EQ(servo_target(servos[0], 5.0e-3, 1.0e-6), 3.0e4);
    ScheduledChange stop;
    stop.wall = 1;
    stop.velocity = Vec3::Zero();
    retarget(servos, stop, 1.0e-6);
    EXPECT_FALSE(servos[0].active);
    ScheduledChange other = up;
    other.wall = 0;
    retarget(servos, other, 1.0e-6);
    EXPECT_FALSE(servos[0].active);   // a change of another wall leaves it alone
}

}  // namespace
}  // namespace adem
