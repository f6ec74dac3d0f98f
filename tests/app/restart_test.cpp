// Restart from a checkpoint through the program (drivers/run.hpp): `asphalt-dem run --restart`
// continues a run saved by `--checkpoint-every` with bitwise the numbers of the run that
// was never stopped. The history CSV is written with 17 significant digits, so equal
// files mean equal doubles; the final snapshot and the breakage log are read from HDF5.
#include "io/hdf5_file.hpp"
#include "support/cli.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>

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

std::vector<double> last_snapshot(const fs::path& h5, const std::string& dataset)
{
    h5::Id file = h5::open_file_read_only(h5);
    h5::Id snaps = h5::open_group(file.get(), "snapshots");
    H5G_info_t info;
    h5::check_status(H5Gget_info(snaps.get(), &info), "H5Gget_info", h5.string());
    std::int64_t last = -1;   // snapshots are named by their step
    for (hsize_t i = 0; i < info.nlinks; ++i) {
        char name[64];
        H5Lget_name_by_idx(snaps.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name, H5P_DEFAULT);
        last = std::max<std::int64_t>(last, std::stoll(name));
    }
    return h5::read_dataset<double>(snaps.get(), std::to_string(last) + "/" + dataset);
}

// Runs `scene` once uninterrupted and once with checkpoints every `every` steps, then
// continues from the last checkpoint; returns the directory of the continued run.
struct Pair {
    fs::path full, part;
    std::string stem;
};
Pair run_both(const std::string& tag, const fs::path& scene, const std::string& stem, int every)
{
    const fs::path dir = test::scratch_dir("restart_" + tag);
    const std::string s = test::quoted(scene);
    const test::CliResult full = test::run_cli("run -q " + s + " -o full", dir);
    EXPECT_EQ(full.exit_code, 0) << full.output;
    const test::CliResult saved = test::run_cli("run -q " + s + " -o part --checkpoint-every " + std::to_string(every), dir);
    EXPECT_EQ(saved.exit_code, 0) << saved.output;
    const fs::path checkpoint = dir / "part" / (stem + "_checkpoint.h5");
    EXPECT_TRUE(fs::exists(checkpoint));
    const test::CliResult cont = test::run_cli("run -q " + s + " -o part --restart '" + checkpoint.string() + "'", dir);
    EXPECT_EQ(cont.exit_code, 0) << cont.output;
    return {dir / "full", dir / "part", stem};
}

// 222 balls, 1007 parallel bonds, contacts forming under a moving platen: the checkpoint
// must carry detection state, contact and bond histories and the energy ledger. The
// shipped scene shortened to 6000 steps (kept fast under the sanitizers).
TEST(RestartIdentity, BondedBlockContinuesBitwise)
{
    std::string text = file_text(test::source_path("verification/scenes/bonded_block_compression.toml"));
    const std::string steps = "steps = 20000";
    ASSERT_NE(text.find(steps), std::string::npos);
    text.replace(text.find(steps), steps.size(), "steps = 6000");
    const fs::path dir = test::scratch_dir("restart_block_scene");
    std::ofstream(dir / "block.toml") << text;
    const Pair p = run_both("block", dir / "block.toml", "bonded_block_compression", 2500);   // saved at 2500, 5000
    const std::string a = file_text(p.full / (p.stem + ".csv"));
    ASSERT_FALSE(a.empty());
    EXPECT_TRUE(a == file_text(p.part / (p.stem + ".csv"))) << "history differs after the restart";
    for (const char* d : {"balls/position", "balls/velocity", "balls/spin", "bonds/force_n", "bonds/moment_s"})
        EXPECT_EQ(last_snapshot(p.full / (p.stem + ".h5"), d), last_snapshot(p.part / (p.stem + ".h5"), d)) << d;
}

// The Burger's bond loaded then unloaded by a [[schedule]] reversal at step 800 (t1 = 2 s).
// A restart at step 700 must apply the reversal still to come and keep the four channels'
// Kelvin states; a restart at step 1400 must know the reversal is done (the schedule's
// position is saved, theory.md §5.2).
TEST(RestartIdentity, BurgersBondAcrossAScheduledReversal)
{
    const std::string text = file_text(test::source_path("verification/scenes/two_ball_burgers_rate.toml"));
    const std::string steps = "steps = 1600";
    ASSERT_NE(text.find(steps), std::string::npos);
    for (const auto& [total, every] : {std::pair{1200, 700}, std::pair{1600, 700}}) {   // last saves: 700, 1400
        std::string t = text;
        t.replace(t.find(steps), steps.size(), "steps = " + std::to_string(total));
        const fs::path dir = test::scratch_dir("restart_burgers_scene_" + std::to_string(total));
        const fs::path scene = dir / "rate.toml";
        std::ofstream(scene) << t;
        const Pair p = run_both("burgers_" + std::to_string(total), scene, "two_ball_burgers_rate", every);
        const std::string a = file_text(p.full / (p.stem + ".csv"));
        ASSERT_FALSE(a.empty());
        EXPECT_TRUE(a == file_text(p.part / (p.stem + ".csv"))) << "history differs after the restart, " << total;
    }
}

// The snapshots of NAME.h5 (by their step) in file order.
std::vector<std::string> snapshot_names(const fs::path& h5)
{
    h5::Id file = h5::open_file_read_only(h5);
    h5::Id snaps = h5::open_group(file.get(), "snapshots");
    H5G_info_t info;
    h5::check_status(H5Gget_info(snaps.get(), &info), "H5Gget_info", h5.string());
    std::vector<std::string> out;
    for (hsize_t i = 0; i < info.nlinks; ++i) {
        char name[64];
        H5Lget_name_by_idx(snaps.get(), ".", H5_INDEX_CRT_ORDER, H5_ITER_INC, i, name, sizeof name, H5P_DEFAULT);
        out.emplace_back(name);
    }
    return out;
}

// A run stopped after its checkpoint and restarted has the snapshots of the run that never
// stopped, those before the checkpoint included, bitwise, and the same XDMF index.
TEST(RestartIdentity, RestartedRunKeepsTheSnapshotsBeforeTheCheckpoint)
{
    std::string text = file_text(test::source_path("verification/scenes/two_ball_burgers_rate.toml"));
    const std::string every = "history_every = 1";
    ASSERT_NE(text.find(every), std::string::npos);
    text.replace(text.find(every), every.size(), "history_every = 1\nsnapshot_every = 300");
    const fs::path dir = test::scratch_dir("restart_snapshots_scene");
    std::ofstream(dir / "rate.toml") << text;
    const Pair p = run_both("snapshots", dir / "rate.toml", "two_ball_burgers_rate", 700);   // saved at 700, 1400
    const std::vector<std::string> full = snapshot_names(p.full / (p.stem + ".h5"));
    EXPECT_EQ(full, (std::vector<std::string>{"0", "300", "600", "900", "1200", "1500", "1600"}));
    EXPECT_EQ(snapshot_names(p.part / (p.stem + ".h5")), full);
    EXPECT_TRUE(file_text(p.full / (p.stem + ".xdmf")) == file_text(p.part / (p.stem + ".xdmf")));
    for (const std::string& step : full) {
        h5::Id a = h5::open_file_read_only(p.full / (p.stem + ".h5"));
        h5::Id b = h5::open_file_read_only(p.part / (p.stem + ".h5"));
        for (const char* d : {"balls/position", "balls/velocity", "bonds/force_n", "bonds/sigma_max"})
            EXPECT_EQ(h5::read_dataset<double>(a.get(), "snapshots/" + step + "/" + d),
                      h5::read_dataset<double>(b.get(), "snapshots/" + step + "/" + d))
                << step << " " << d;
    }
}

// An unreadable or damaged checkpoint is bad input: exit 2, one line naming the file.
TEST(RestartInput, DamagedCheckpointIsRefusedInOneLine)
{
    const fs::path dir = test::scratch_dir("restart_damaged");
    const std::string rate = test::quoted(test::source_path("verification/scenes/two_ball_burgers_rate.toml"));
    ASSERT_EQ(test::run_cli("run -q " + rate + " -o a --checkpoint-every 1000", dir).exit_code, 0);
    std::ofstream(dir / "junk.h5") << "not a checkpoint\n";
    const test::CliResult junk = test::run_cli("run -q " + rate + " -o b --restart junk.h5", dir);
    EXPECT_EQ(junk.exit_code, 2) << junk.output;
    EXPECT_NE(junk.output.find("junk.h5"), std::string::npos) << junk.output;
    EXPECT_EQ(std::count(junk.output.begin(), junk.output.end(), '\n'), 1) << junk.output;

    const fs::path saved = dir / "a" / "two_ball_burgers_rate_checkpoint.h5";
    std::string bytes = file_text(saved);
    ASSERT_GT(bytes.size(), 10000u);
    bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 1);
    std::ofstream(dir / "flipped.h5", std::ios::binary) << bytes;
    fs::copy_file(dir / "a" / "two_ball_burgers_rate_checkpoint.history", dir / "two_ball_burgers_rate_checkpoint.history");
    const test::CliResult flipped = test::run_cli("run -q " + rate + " -o b --restart flipped.h5", dir);
    EXPECT_EQ(flipped.exit_code, 2) << flipped.output;
    EXPECT_NE(flipped.output.find("damaged"), std::string::npos) << flipped.output;
    EXPECT_EQ(std::count(flipped.output.begin(), flipped.output.end(), '\n'), 1) << flipped.output;
    EXPECT_FALSE(fs::exists(dir / "b" / "two_ball_burgers_rate.h5"));
}

// `text` with `from` replaced by `to` (which must be there).
std::string edited(std::string text, const std::string& from, const std::string& to)
{
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

// A checkpoint continues under a scene changed after it: more steps and a [[schedule]]
// entry still to come give the run that was never stopped, and the output names the change.
TEST(RestartTail, MoreStepsAndALaterScheduleEntryAreAccepted)
{
    const std::string text = file_text(test::source_path("verification/scenes/two_ball_burgers_rate.toml"));
    const fs::path dir = test::scratch_dir("restart_tail");
    std::ofstream(dir / "short.toml") << edited(edited(text, "steps = 1600", "steps = 1200"), "at = 2.0", "at = 2.5");
    std::ofstream(dir / "long.toml") << text;   // 1600 steps, the reversal at 2.0 s = step 800
    ASSERT_EQ(test::run_cli("run -q long.toml -o full", dir).exit_code, 0);
    ASSERT_EQ(test::run_cli("run -q short.toml -o part --checkpoint-every 700", dir).exit_code, 0);   // saved at 700
    const test::CliResult r =
        test::run_cli("run -q long.toml -o part --restart part/two_ball_burgers_rate_checkpoint.h5", dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string csv = "two_ball_burgers_rate.csv";
    EXPECT_TRUE(file_text(dir / "full" / csv) == file_text(dir / "part" / csv)) << "not the uninterrupted run";
    h5::Id file = h5::open_file_read_only(dir / "part" / "two_ball_burgers_rate.h5");
    h5::Id prov = h5::open_group(file.get(), "provenance");
    const std::string changes = h5::read_string_attribute(prov.get(), "restart_scene_changes");
    EXPECT_NE(changes.find("run.steps: 1200 -> 1600"), std::string::npos) << changes;
    EXPECT_NE(changes.find("schedule[0].at: 2.5 -> 2"), std::string::npos) << changes;
}

// A change to what happened before the checkpoint is refused naming the key: a law's
// parameter, or a [[schedule]] entry already applied.
TEST(RestartTail, ChangeOfThePastIsRefusedNamingTheKey)
{
    const std::string text = file_text(test::source_path("verification/scenes/two_ball_burgers_rate.toml"));
    const fs::path dir = test::scratch_dir("restart_past");
    std::ofstream(dir / "rate.toml") << text;
    ASSERT_EQ(test::run_cli("run -q rate.toml -o a --checkpoint-every 1000", dir).exit_code, 0);   // step 1000
    const std::string restart = " -o b --restart a/two_ball_burgers_rate_checkpoint.h5";
    std::ofstream(dir / "law.toml") << edited(text, "kelvin_modulus = 5.0e7", "kelvin_modulus = 6.0e7");
    const test::CliResult law = test::run_cli("run -q law.toml" + restart, dir);
    EXPECT_EQ(law.exit_code, 2) << law.output;
    EXPECT_NE(law.output.find("bonds.kelvin_modulus"), std::string::npos) << law.output;
    std::ofstream(dir / "past.toml") << edited(text, "at = 2.0", "at = 2.25");   // applied at step 800 < 1000
    const test::CliResult past = test::run_cli("run -q past.toml" + restart, dir);
    EXPECT_EQ(past.exit_code, 2) << past.output;
    EXPECT_NE(past.output.find("schedule"), std::string::npos) << past.output;
    EXPECT_FALSE(fs::exists(dir / "b" / "two_ball_burgers_rate.h5"));
}

// A checkpoint of another scene text, or of a specimen, is refused with the field named,
// and nothing is written.
TEST(RestartInput, ForeignCheckpointIsRefused)
{
    const fs::path dir = test::scratch_dir("restart_refused");
    const std::string rate = test::quoted(test::source_path("verification/scenes/two_ball_burgers_rate.toml"));
    const std::string stretch = test::quoted(test::source_path("verification/scenes/two_ball_stretch.toml"));
    ASSERT_EQ(test::run_cli("run -q " + rate + " -o a --checkpoint-every 1000", dir).exit_code, 0);
    const test::CliResult r =
        test::run_cli("run -q " + stretch + " -o b --restart a/two_ball_burgers_rate_checkpoint.h5", dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("restart"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("another scene text"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "b" / "two_ball_stretch.h5"));
    EXPECT_FALSE(fs::exists(dir / "b" / "two_ball_stretch.csv"));

    // A [specimen] scene's tests start from its saved specimen; --restart is refused there.
    const std::string lab = test::quoted(test::source_path("paper/scenes/dense_graded.toml"));
    const test::CliResult s = test::run_cli("run -q " + lab + " -o c --restart a/two_ball_burgers_rate_checkpoint.h5", dir);
    EXPECT_EQ(s.exit_code, 2) << s.output;
    EXPECT_NE(s.output.find("--restart"), std::string::npos) << s.output;
    EXPECT_FALSE(fs::exists(dir / "c"));
}

}  // namespace
}  // namespace adem
