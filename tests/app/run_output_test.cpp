// What `asphalt-dem run` leaves on disk when it is refused, interrupted or fails
// (io/output_files.hpp, io/results.hpp): never a result outside -o, never two runs' files
// mixed, never a partial file, never an earlier complete result lost.
#include "support/cli.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace adem {
namespace {

namespace fs = std::filesystem;

std::string file_text(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The shipped two-ball stretch with each `from` replaced by its `to` (one occurrence, which must exist).
fs::path edited_stretch(const fs::path& dir, const std::string& file,
                        const std::vector<std::pair<std::string, std::string>>& edits)
{
    std::string text = file_text(test::source_path("verification/scenes/two_ball_stretch.toml"));
    for (const auto& [from, to] : edits) {
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos) text.replace(at, from.size(), to);
    }
    std::ofstream(dir / file) << text;
    return dir / file;
}

constexpr const char* stem = "two_ball_stretch";

// A run writing into DIR/STEM holds DIR/STEM.lock: a second run there is refused with exit 2
// naming the lock file; Ctrl-C removes the first run's partial files, says so in one line and
// leaves the earlier complete result untouched.
TEST(RunOutput, SecondRunIntoTheSameStemIsRefusedAndCtrlCSaysWhatIsLeft)
{
    const fs::path dir = test::scratch_dir("run_output_lock");
    edited_stretch(dir, "long.toml", {{"steps = 1500", "steps = 100000000"}});   // minutes: stopped long before
    const fs::path shipped = test::source_path("verification/scenes/two_ball_stretch.toml");
    ASSERT_EQ(test::run_cli("run -q " + test::quoted(shipped) + " -o L", dir).exit_code, 0);
    const std::string earlier_h5 = file_text(dir / "L" / (std::string(stem) + ".h5"));
    const std::string earlier_csv = file_text(dir / "L" / (std::string(stem) + ".csv"));

    const std::string exe = std::string("CI=true '") + ADEM_CLI + "'";
    const test::CliResult r = test::run_shell(   // "true;": run_shell's cd is not part of the background job
        "true; " + exe + " run -q long.toml -o L > first.log 2>&1 & first=$!; "
              "i=0; while [ ! -e L/" + stem + ".lock ] && [ $i -lt 400 ]; do sleep 0.05; i=$((i+1)); done; "
              "sleep 0.3; " + exe + " run -q long.toml -o L 2>&1; echo \"second exit $?\"; "
              "kill -INT $first; wait $first; echo \"first exit $?\"; cat first.log", dir);
    EXPECT_NE(r.output.find("second exit 2"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("L/" + std::string(stem) + ".lock"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("first exit 130"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("interrupted by SIGINT: removed the partial files"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("earlier complete results kept: L/" + std::string(stem) + ".h5"), std::string::npos)
        << r.output;
    const std::string files = test::list_files(dir / "L");
    EXPECT_EQ(files.find(".partial"), std::string::npos) << files;
    EXPECT_EQ(files.find(".lock"), std::string::npos) << files;
    EXPECT_TRUE(file_text(dir / "L" / (std::string(stem) + ".h5")) == earlier_h5) << "the earlier NAME.h5 changed";
    EXPECT_TRUE(file_text(dir / "L" / (std::string(stem) + ".csv")) == earlier_csv) << "the earlier NAME.csv changed";
}

// A lock file left by a killed run (no process holds it) is taken over, and removed at the end.
TEST(RunOutput, StaleLockOfAKilledRunIsTakenOver)
{
    const fs::path dir = test::scratch_dir("run_output_stale_lock");
    fs::create_directories(dir / "out");
    std::ofstream(dir / "out" / (std::string(stem) + ".lock")) << "999999\n";
    const fs::path shipped = test::source_path("verification/scenes/two_ball_stretch.toml");
    const test::CliResult r = test::run_cli("run -q " + test::quoted(shipped) + " -o out", dir);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(fs::exists(dir / "out" / (std::string(stem) + ".h5")));
    EXPECT_FALSE(fs::exists(dir / "out" / (std::string(stem) + ".lock")));
}

// output.stem "/abs/path" or "../x" never writes outside -o: exit 2, nothing written.
TEST(RunOutput, StemOutsideTheOutputDirectoryIsRefused)
{
    const fs::path dir = test::scratch_dir("run_output_stem");
    for (const std::string& bad : {(dir / "elsewhere").string(), std::string("../escaped")}) {
        edited_stretch(dir, "s.toml", {{"history_every = 10", "history_every = 10\nstem = \"" + bad + "\""}});
        const test::CliResult r = test::run_cli("run -q s.toml -o out/deeper", dir);
        EXPECT_EQ(r.exit_code, 2) << bad << "\n" << r.output;
        EXPECT_NE(r.output.find("stem"), std::string::npos) << r.output;
    }
    EXPECT_FALSE(fs::exists(dir / "elsewhere.h5"));
    EXPECT_FALSE(fs::exists(dir / "out" / "escaped.h5"));
    EXPECT_FALSE(fs::exists(dir / "out" / "deeper"));
}

// A bond of radius 1e-300 m has rim stresses of NaN: the run stops with exit 3 naming the
// step and the column, and writes no result.
TEST(RunOutput, NonFiniteBondStressStopsTheRunWithExit3)
{
    const fs::path dir = test::scratch_dir("run_output_nan");
    edited_stretch(dir, "nan.toml", {{"radius_multiplier = 0.5", "radius_multiplier = 1e-300"}});
    const test::CliResult r = test::run_cli("run -q nan.toml -o out", dir);
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("step 0: NaN in history column bond.0-1.sigma_max"), std::string::npos) << r.output;
    EXPECT_EQ(test::list_files(dir / "out"), "");
}

// A full disk (here: a file-size limit, SIGXFSZ ignored so that writes fail with EFBIG) is
// an error with exit 1 and the message; no partial file remains and the earlier complete
// result is kept. With one snapshot per step the HDF5 file hits the limit first.
TEST(RunOutput, FullDiskExits1AndKeepsTheEarlierResult)
{
    const fs::path dir = test::scratch_dir("run_output_full_disk");
    edited_stretch(dir, "snaps.toml", {{"history_every = 10", "history_every = 10\nsnapshot_every = 5"},
                                       {"steps = 1500", "steps = 300"}});
    ASSERT_EQ(test::run_cli("run -q snaps.toml -o out", dir).exit_code, 0);
    const std::string earlier = file_text(dir / "out" / (std::string(stem) + ".h5"));
    ASSERT_GT(earlier.size(), 400u * 1024u);
    const std::string exe = std::string("CI=true '") + ADEM_CLI + "'";
    const test::CliResult r =
        test::run_shell("trap '' XFSZ; ulimit -f 200; " + exe + " run -q snaps.toml -o out 2>&1; echo \"exit $?\"", dir);
    EXPECT_NE(r.output.find("exit 1\n"), std::string::npos) << r.output;   // not 139 (SIGSEGV)
    EXPECT_NE(r.output.find("File too large"), std::string::npos) << r.output;
    const std::string files = test::list_files(dir / "out");
    EXPECT_EQ(files.find(".partial"), std::string::npos) << files;
    EXPECT_TRUE(file_text(dir / "out" / (std::string(stem) + ".h5")) == earlier) << "the earlier result changed";
}

}  // namespace
}  // namespace adem
