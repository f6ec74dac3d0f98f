// Scene input refused before anything is built or written: integers beyond what their field
// holds, runs and specimens beyond the stated limits (io/scene.hpp), names that would leave
// the output directory, keys a table ignores, initial overlaps; every problem of a scene in
// one pass, one line each; command-line misuse (exit 2, one line) and --set overrides.
#include "io/hdf5_file.hpp"
#include "io/scene.hpp"
#include "io/study_file.hpp"
#include "io/text_file.hpp"
#include "support/cli.hpp"
#include "support/scene_support.hpp"

#include <algorithm>
#include <fstream>
#include <gtest/gtest.h>
#include <hdf5.h>

namespace adem {
namespace {

namespace fs = std::filesystem;
using test::problems_of;

// Two bonded balls above a plane (tests/support); each test changes one line of it.
const std::string& base_scene = test::valid_scene;

std::string with(const std::string& from, const std::string& to, std::string text = base_scene)
{
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

std::string fields(const std::vector<Problem>& problems)
{
    std::string out;
    for (const Problem& p : problems) out += p.field + " = " + p.value + ": " + p.allowed + "\n";
    return out;
}

std::string read_text(const fs::path& p)
{
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), {}};
}

std::size_t lines_of(const std::string& text)
{
    std::size_t n = 0;
    for (char c : text) n += c == '\n';
    return n + (!text.empty() && text.back() != '\n');
}

// ---- 1. integers and sizes ---------------------------------------------------------------

TEST(InputLimits, HistoryEveryBeyondAnIntIsRefused)
{
    const auto p = problems_of(with("directory = \"out\"", "directory = \"out\"\nhistory_every = 4294967296"));
    ASSERT_EQ(p.size(), 1u) << fields(p);
    EXPECT_EQ(p[0].field, "output.history_every");
    EXPECT_EQ(p[0].value, "4294967296");
}

TEST(InputLimits, ChainCountBeyondAnIntIsRefused)
{
    const std::string chain = with("[[balls]]\nposition = [2.0e-3, 0.0, 0.0]\nradius = 1.0e-3\nmaterial = \"stone\"\n",
                                   "[[generate]]\nkind = \"chain\"\nmaterial = \"stone\"\nradius = 1.0e-3\n"
                                   "count = 4294967306\norigin = [1.0, 0.0, 0.0]\n");
    const auto p = problems_of(chain);
    ASSERT_EQ(p.size(), 1u) << fields(p);
    EXPECT_EQ(p[0].field, "generate[0].count");
}

TEST(InputLimits, LatticeBeyondTheBallLimitIsRefusedBeforeItIsMade)
{
    // 1 um balls in a 1 m box: about 1e18 balls; refused from the count, nothing allocated.
    const std::string hcp = with("[[balls]]\nposition = [2.0e-3, 0.0, 0.0]\nradius = 1.0e-3\nmaterial = \"stone\"\n",
                                 "[[generate]]\nkind = \"hcp\"\nmaterial = \"stone\"\nradius = 1.0e-6\n"
                                 "box_min = [1.0, 0.0, 0.0]\nbox_max = [2.0, 1.0, 1.0]\n");
    const auto p = problems_of(with("pairs = [[0, 1]]", "gap_tolerance = 0.0", hcp));
    ASSERT_EQ(p.size(), 1u) << fields(p);
    EXPECT_EQ(p[0].field, "generate[0].radius");
    EXPECT_NE(p[0].allowed.find("at most"), std::string::npos) << p[0].allowed;
}

TEST(InputLimits, MouldBeyondTheBallLimitIsRefusedByCheck)
{
    const std::string scene = read_text(test::source_path("paper/scenes/dense_graded.toml"));
    const auto p = problems_of(with("diameter = 0.05 ", "diameter = 10.0 ", with("height = ", "height = 10.0 #", scene)));
    ASSERT_EQ(p.size(), 1u) << fields(p);
    EXPECT_EQ(p[0].field, "specimen");
    EXPECT_NE(p[0].value.find("diameter = 10 m"), std::string::npos) << p[0].value;
}

TEST(InputLimits, DurationThatMakesTooManyStepsIsRefusedNamingIt)
{
    const fs::path dir = test::scratch_dir("InputLimits.Duration");
    std::ofstream(dir / "long.toml") << with("steps = 10\ndt = 1.0e-7", "duration = 1e300\ndt = 1.0e-10");
    for (const char* command : {"check long.toml", "run long.toml -o out"}) {
        const test::CliResult r = test::run_cli(command, dir);
        EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
        EXPECT_EQ(lines_of(r.output), 1u) << r.output;
        EXPECT_NE(r.output.find("run.duration"), std::string::npos) << r.output;
    }
    EXPECT_FALSE(fs::exists(dir / "out"));
}

// ---- 2. names that become file names ----------------------------------------------------

TEST(InputFileNames, NamesThatWouldLeaveTheOutputDirectoryAreRefused)
{
    const std::string long_name(201, 'a');
    for (const std::string& bad : {std::string("../../x"), std::string("/tmp/x"), std::string("a\\u0000b"),
                                   std::string(".."), std::string("."), std::string("a:b"), std::string("a\\\\b"),
                                   std::string("a\\nb"), std::string(""), long_name}) {
        const auto stem = problems_of(with("directory = \"out\"", "directory = \"out\"\nstem = \"" + bad + "\""));
        ASSERT_EQ(stem.size(), 1u) << bad << "\n" << fields(stem);
        EXPECT_EQ(stem[0].field, "output.stem");
        EXPECT_EQ(stem[0].value.find('\n'), std::string::npos) << "one line: " << stem[0].value;
        const auto name = problems_of(with("name = \"valid\"", "name = \"" + bad + "\""));
        ASSERT_EQ(name.size(), 1u) << bad << "\n" << fields(name);
        EXPECT_EQ(name[0].field, "scene.name");
    }
    EXPECT_TRUE(problems_of(with("directory = \"out\"", "directory = \"out\"\nstem = \"run-1_b.c\"")).empty());
}

TEST(InputFileNames, TestNamesAreOneFileName)
{
    const std::string scene = read_text(test::source_path("paper/scenes/dense_graded.toml"));
    const auto p = problems_of(with("kind = \"creep\"", "kind = \"creep\"\nname = \"/../../x\"", scene));
    ASSERT_EQ(p.size(), 1u) << fields(p);
    EXPECT_EQ(p[0].field, "test[1].name");
}

TEST(InputFileNames, StudyNameIsOneFileName)
{
    const fs::path dir = test::scratch_dir("InputFileNames.Study");
    std::ofstream(dir / "s.toml") << "[study]\nname = \"../x\"\nscene = \"" << test::source_path("paper/scenes/sma.toml").string()
                                  << "\"\nparameter = \"bonds.radius_multiplier\"\nvalues = [0.5]\n";
    const test::CliResult r = test::run_cli("study s.toml -o out", dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("study.name"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out"));
}

// ---- 3. every problem in one pass; ignored keys; overlaps --------------------------------

TEST(InputOnePass, NanInsideAnArrayIsOneLine)
{
    const fs::path dir = test::scratch_dir("InputOnePass.Nan");
    std::ofstream(dir / "nan.toml") << with("position = [0.0, 0.0, 0.0]", "position = [nan, 0.0, 0.0]");
    const test::CliResult r = test::run_cli("check nan.toml", dir);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(lines_of(r.output), 1u) << r.output;
    EXPECT_NE(r.output.find("balls[0].position"), std::string::npos) << r.output;
}

TEST(InputOnePass, FiveIndependentProblemsAreAllListed)
{
    std::string s = with("density = 2650.0", "density = -1.0");
    s = with("radius = 1.0e-3\nmaterial = \"stone\"\n\n[[walls]]", "radius = -1.0e-3\nmaterial = \"stone\"\n\n[[walls]]", s);
    s = with("friction = 0.3", "friction = -0.3", s);
    s = with("ball_ball = \"linear\"", "ball_ball = \"lin\"", s);
    s = with("\nmodulus = 1.0e9", "\nmodulus = -1.0", s);
    s = with("directory = \"out\"", "directory = \"out\"\nhistory_every = 0", s);
    const auto p = problems_of(s);
    ASSERT_EQ(p.size(), 6u) << fields(p);
    for (const char* f : {"materials.stone.density", "balls[1].radius", "walls[0].friction", "contacts.ball_ball",
                          "bonds.modulus", "output.history_every"})
        EXPECT_NE(fields(p).find(std::string(f) + " = "), std::string::npos) << f << "\n" << fields(p);
}

TEST(InputOnePass, ADirectoryIsNotASceneFile)
{
    const fs::path dir = test::scratch_dir("InputOnePass.Directory");
    fs::create_directory(dir / "d");
    const test::CliResult r = test::run_cli("check d", dir);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(lines_of(r.output), 1u) << r.output;
    EXPECT_NE(r.output.find("is a directory"), std::string::npos) << r.output;
}

TEST(InputIgnoredKeys, BoundaryIdsWithAxisIsRefused)
{
    const auto p = problems_of(with("[contacts]", "[[boundary]]\nids = [0]\naxis = \"z\"\nbelow = 1.0\nfixed = true\n\n[contacts]"));
    ASSERT_EQ(p.size(), 2u) << fields(p);
    EXPECT_EQ(p[0].field, "boundary[0].axis");
    EXPECT_EQ(p[1].field, "boundary[0].below");
    EXPECT_NE(p[0].allowed.find("ids"), std::string::npos) << p[0].allowed;
}

TEST(InputIgnoredKeys, BondKeysWithLawNoneAreRefused)
{
    const auto p = problems_of(with("law = \"parallel_bond\"", "law = \"none\""));
    EXPECT_EQ(p.size(), 6u) << fields(p);   // every key but law
    EXPECT_NE(fields(p).find("bonds.modulus = "), std::string::npos) << fields(p);
}

TEST(InputOverlap, ARadiusInTheWrongUnitIsRefusedNamingBothBalls)
{
    // 1 m typed for 1 mm: the balls 2 mm apart overlap by 1.998 m, and ball 1 the plane too:
    // one line, naming the pair and counting the rest.
    const auto p = problems_of(with("radius = 1.0e-3\nmaterial = \"stone\"\n\n[[walls]]", "radius = 1.0\nmaterial = \"stone\"\n\n[[walls]]"));
    ASSERT_EQ(p.size(), 1u) << fields(p);
    EXPECT_EQ(p[0].field, "balls[0], balls[1]");
    EXPECT_NE(p[0].value.find("ball 0"), std::string::npos) << p[0].value;
    EXPECT_NE(p[0].value.find("ball 1"), std::string::npos) << p[0].value;
    EXPECT_NE(p[0].value.find("1 ball pair(s), 1 ball-wall overlap(s)"), std::string::npos) << p[0].value;
    EXPECT_NE(p[0].allowed.find("5 %"), std::string::npos) << p[0].allowed;
    const auto wall = problems_of(with("point = [0.0, 0.0, -1.0e-3]", "point = [0.0, 0.0, -0.5e-3]"));
    ASSERT_EQ(wall.size(), 1u) << fields(wall);
    EXPECT_EQ(wall[0].field, "balls[0], walls[0]");
    const std::string intended = with("dt = 1.0e-7", "dt = 1.0e-7\nallow_initial_overlap = true",
                                      with("radius = 1.0e-3\nmaterial = \"stone\"\n\n[[walls]]",
                                           "radius = 1.0\nmaterial = \"stone\"\n\n[[walls]]"));
    EXPECT_TRUE(problems_of(intended).empty()) << fields(problems_of(intended));
}

TEST(InputOverlap, ASmallOverlapIsAccepted)
{
    // 4e-5 m of 1e-3 m: 4 %, below the 5 % allowed.
    EXPECT_TRUE(problems_of(with("position = [2.0e-3, 0.0, 0.0]", "position = [1.96e-3, 0.0, 0.0]")).empty());
    EXPECT_EQ(problems_of(with("position = [2.0e-3, 0.0, 0.0]", "position = [1.94e-3, 0.0, 0.0]")).size(), 1u);
}

TEST(InputOverlap, EveryShippedSceneChecks)
{
    const fs::path dir = test::scratch_dir("InputOverlap.Shipped");
    for (const char* folder : {"verification/scenes", "paper/scenes"})
        for (const auto& e : fs::directory_iterator(test::source_path(folder))) {
            const test::CliResult r = test::run_cli("check " + test::quoted(e.path()), dir);
            if (read_input_file(e.path()).find("\n[start]\n") != std::string::npos) {
                // A scene that starts from a saved specimen (results/..._specimen.h5 of the main
                // job) checks in a fresh directory with that file as its one problem.
                EXPECT_EQ(r.exit_code, 2) << e.path() << "\n" << r.output;
                EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
                EXPECT_NE(r.output.find("start.specimen"), std::string::npos) << r.output;
                EXPECT_NE(r.output.find("no such file"), std::string::npos) << r.output;
                continue;
            }
            EXPECT_EQ(r.exit_code, 0) << e.path() << "\n" << r.output;
        }
}

// ---- 4. command-line misuse ---------------------------------------------------------------

TEST(InputCommandLine, MisuseExitsTwoWithOneLine)
{
    const fs::path dir = test::scratch_dir("InputCommandLine.Misuse");
    const std::string scene = test::quoted(test::source_path("verification/scenes/two_ball_stretch.toml"));
    for (const std::string& args : {std::string("run"), std::string("frob"), std::string(""),
                                    "run " + scene + " --checkpoint-every abc", "run " + scene + " --checkpoint-every 0",
                                    "run " + scene + " --restart nothing_here.h5", "check " + scene + " --set"}) {
        const test::CliResult r = test::run_cli(args, dir);
        EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
        EXPECT_EQ(lines_of(r.output), 1u) << args << "\n" << r.output;
        EXPECT_LT(r.output.size(), 200u) << args << "\n" << r.output;
    }
    EXPECT_EQ(test::run_cli("--help", dir).exit_code, 0);
    EXPECT_EQ(test::run_cli("run --help", dir).exit_code, 0);
    EXPECT_EQ(test::run_cli("--version", dir).exit_code, 0);
}

// ---- 5. Burger's bonds counted ------------------------------------------------------------

TEST(InputCommandLine, CheckCountsBurgersBonds)
{
    const fs::path dir = test::scratch_dir("InputCommandLine.Burgers");
    const test::CliResult r =
        test::run_cli("check " + test::quoted(test::source_path("verification/scenes/two_ball_burgers_rate.toml")), dir);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find(" 1 bonds"), std::string::npos) << r.output;
}

// ---- 6. --set ---------------------------------------------------------------------------------

std::string h5_attribute(const fs::path& file, const std::string& object, const std::string& name)
{
    const h5::Id f = h5::open_file_read_only(file);
    const hid_t o = H5Oopen(f.get(), object.c_str(), H5P_DEFAULT);
    if (o < 0) return "(no " + object + ")";
    const std::string v = H5Aexists(o, name.c_str()) > 0 ? h5::read_string_attribute(o, name) : "(no " + name + ")";
    H5Oclose(o);
    return v;
}

TEST(InputSet, OverridesChangeTheRunAndAreRecorded)
{
    const fs::path dir = test::scratch_dir("InputSet.Recorded");
    const std::string scene = test::quoted(test::source_path("verification/scenes/two_ball_stretch.toml"));
    const test::CliResult r =
        test::run_cli("run " + scene + " -o out --set run.steps=7 --set output.stem='\"stretch_7\"'", dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const fs::path h5 = dir / "out" / "stretch_7.h5";
    ASSERT_TRUE(fs::exists(h5)) << test::list_files(dir);
    EXPECT_EQ(h5_attribute(h5, "/provenance", "overrides"), "run.steps=7\noutput.stem=\"stretch_7\"");
    const std::string stored = h5_attribute(h5, "/", "scene");
    EXPECT_NE(stored.find("steps = 7"), std::string::npos) << stored;
    EXPECT_NE(stored.find("--set run.steps=7"), std::string::npos) << stored;
    // The stored text is a scene: checking it gives the same run.
    std::ofstream(dir / "stored.toml") << stored;
    const test::CliResult again = test::run_cli("check stored.toml", dir);
    EXPECT_EQ(again.exit_code, 0) << again.output;
    EXPECT_NE(again.output.find(", 7 steps"), std::string::npos) << again.output;
}

TEST(InputSet, AnUnknownKeyOrBadValueNamesSet)
{
    const fs::path dir = test::scratch_dir("InputSet.Bad");
    const std::string scene = test::quoted(test::source_path("verification/scenes/two_ball_burgers_rate.toml"));
    for (const auto& [set, named] : {std::pair<std::string, std::string>{"bonds.kelvin_modulos=5e7", "--set bonds.kelvin_modulos"},
                                     {"bonds.kelvin_modulus=-1", "--set bonds.kelvin_modulus"},
                                     {"bonds.kelvin_modulus=abc", "--set bonds.kelvin_modulus"},
                                     {"balls[9].radius=1", "--set balls[9].radius"},
                                     {"=1", "--set"}}) {
        const test::CliResult r = test::run_cli("run " + scene + " -o out --set '" + set + "'", dir);
        EXPECT_EQ(r.exit_code, 2) << set << "\n" << r.output;
        EXPECT_EQ(lines_of(r.output), 1u) << r.output;
        EXPECT_NE(r.output.find(named), std::string::npos) << set << "\n" << r.output;
    }
    EXPECT_FALSE(fs::exists(dir / "out"));
    const test::CliResult ok = test::run_cli("check " + scene + " --set bonds.kelvin_modulus=5e7", dir);
    EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

TEST(InputSet, AStudyTakesOverridesOfItsBaseScene)
{
    const std::string study = test::source_path("paper/studies/friction.toml").string();
    const Study st = read_study(study, true, {"specimen.settle_ratio=2e-3"});
    ASSERT_FALSE(st.variants.empty());
    for (const StudyVariant& v : st.variants) {
        EXPECT_EQ(v.scene.overrides, std::vector<std::string>{"specimen.settle_ratio=2e-3"});
        EXPECT_NE(v.scene.text.find("settle_ratio = 0.002"), std::string::npos) << v.scene.text;
    }
    const fs::path dir = test::scratch_dir("InputSet.Study");
    const test::CliResult r = test::run_cli("study " + test::quoted(study) + " --quick -o out --set specimen.settle_ration=1", dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(lines_of(r.output), 1u) << r.output;
    EXPECT_NE(r.output.find("--set specimen.settle_ration"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace adem
