// `asphalt-dem study`: a parametric study of a tiny bonded specimen through the command
// line gives one tidy table with a row per (value, seed, test, quantity), the stiffness
// rises with the bond radius multiplier, two runs give the same table, and bad study
// input is refused (exit 2) before anything is written.
#include "io/hdf5_file.hpp"
#include "io/csv.hpp"
#include "support/cli.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <set>
#include <sstream>

namespace adem {
namespace {

namespace fs = std::filesystem;

// A 40 mm specimen in the file (~160 balls above 4.75 mm); --quick shrinks it to 30 mm x
// 30 mm (~70 balls) and loads it elastically (parallel bonds) to 2e-4 at 0.2/s
// (solid fraction 0.54: 0.58 jams in these small moulds).
const char* scene_text = R"(
[scene]
name = "tiny"
[run]
dt_safety = 0.8
seed = 1
[materials.aggregate]
density = 2650.0
contact_modulus = 1.0e9
stiffness_ratio = 2.5
friction = 0.5
[specimen]
material = "aggregate"
diameter = 0.04
height = 0.04
solid_fraction = 0.54
seating_stress = 1.0e4
[specimen.grading]
sieve = [0.0125, 0.0095, 0.00475, 0.00236, 0.0006, 0.0003, 0.000075]
passing = [100.0, 90.0, 64.0, 41.0, 21.0, 16.0, 6.6]
cutoff = 0.00475
[contacts]
ball_ball = "linear"
[bonds]
law = "parallel_bond"
modulus = 1.0e9
stiffness_ratio = 2.5
radius_multiplier = 0.5
gap_tolerance = 5.0e-4
tensile_strength = { distribution = "constant", value = 1.0e12 }
shear_strength = { distribution = "constant", value = 1.0e12 }
[[test]]
kind = "uniaxial"
strain_rate = 0.2
target_strain = 2.0e-4
record_every = 5
[output]
directory = "unused"
)";

std::string study_text(const std::string& parameter, const std::string& values, const std::string& seeds)
{
    return "[study]\nname = \"lambda\"\nscene = \"scene/tiny.toml\"\nparameter = " + parameter + "\nvalues = " + values +
           "\n" + seeds +
           "quick = { values = [0.3, 0.6, 1.0], seeds = [1], set = { \"specimen.diameter\" = 0.03, "
           "\"specimen.height\" = 0.03 } }\n"
           "[output]\ndirectory = \"out\"\n";
}

fs::path write_study(const fs::path& dir, const std::string& text)
{
    fs::create_directories(dir / "scene");
    std::ofstream(dir / "scene" / "tiny.toml") << scene_text;
    std::ofstream(dir / "lambda.toml") << text;
    return dir / "lambda.toml";
}

using Table = std::vector<std::vector<std::string>>;

// Header and rows of a CSV file, through the program's own reader (io/csv.hpp).
Table read_table(const fs::path& p)
{
    const CsvTable c = read_csv(p);
    Table t{c.header};
    t.insert(t.end(), c.rows.begin(), c.rows.end());
    return t;
}

// Everything but the study files themselves.
std::string outputs(const fs::path& dir)
{
    std::string out;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file() && e.path().extension() != ".toml") out += e.path().string() + "\n";
    return out;
}

TEST(StudyTable, RadiusMultiplierStudyGivesOneRowPerVariantQuantityAndStiffnessRisesWithLambda)
{
    const fs::path dir = test::scratch_dir("study_lambda");
    write_study(dir, study_text("\"bonds.radius_multiplier\"", "[0.2, 0.5, 0.8, 1.0]", "seeds = [1, 2]\n"));
    const test::CliResult r = test::run_cli("study -q --quick lambda.toml", dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Table t = read_table(dir / "out" / "lambda_quick.csv");
    ASSERT_FALSE(t.empty());
    EXPECT_EQ(t[0], (std::vector<std::string>{"study", "parameter", "parameter_value", "parameter_number", "seed",
                                              "test", "quantity", "value", "unit", "status", "error"}));
    // The quantities of one variant, from its own lab summary minus the wall-clock rows.
    std::set<std::pair<std::string, std::string>> quantities;
    for (const auto& row : read_table(dir / "out" / "lambda_quick" / "value_0_seed_1" / "tiny_summary.csv"))
        if (row[0] != "test" && row[1] != "seconds" && row[1] != "packing_seconds" && row[1] != "prepare_seconds")
            quantities.insert({row[0], row[1]});
    EXPECT_GT(quantities.size(), 20u);   // 15 specimen rows + 10 of the uniaxial test
    const std::vector<std::string> values{"0.3", "0.6", "1"};   // --quick: quick.values, quick.seeds = [1]
    ASSERT_EQ(t.size(), 1 + values.size() * quantities.size());
    std::map<std::string, double> youngs;
    std::map<std::string, double> particles;
    for (std::size_t k = 1; k < t.size(); ++k) {
        const auto& row = t[k];
        ASSERT_EQ(row.size(), 11u) << k;
        EXPECT_EQ(row[9], "ok") << k;
        EXPECT_EQ(row[10], "") << k;
        EXPECT_EQ(row[0], "lambda");
        EXPECT_EQ(row[1], "bonds.radius_multiplier");
        EXPECT_EQ(row[2], values[(k - 1) / quantities.size()]) << k;   // values outer, in file order
        EXPECT_EQ(std::stod(row[3]), std::stod(row[2]));
        EXPECT_EQ(row[4], "1");
        EXPECT_TRUE(quantities.count({row[5], row[6]})) << row[5] << " " << row[6];
        if (row[6] == "youngs_modulus") youngs[row[2]] = std::stod(row[7]);
        if (row[6] == "particles") particles[row[2]] = std::stod(row[7]);
    }
    // The quick set made the specimen small: ~70 balls in 30 mm x 30 mm; 40 mm would hold
    // (4/3)^3 = 2.4 times as many (~160).
    EXPECT_LT(particles.at("0.3"), 110.0);
    EXPECT_GT(particles.at("0.3"), 30.0);
    // theory.md §8.1: the bonds' share of E grows as lambda^2 (bond area pi (lambda R)^2,
    // the contacts' share does not change), so E rises strictly with lambda; the packing
    // is the same for every lambda (same seed), so the rise is lambda's alone.
    EXPECT_LT(youngs.at("0.3"), youngs.at("0.6"));
    EXPECT_LT(youngs.at("0.6"), youngs.at("1"));
    // E(1) - E(0.3) over E(0.6) - E(0.3) is (1 - 0.09) / (0.36 - 0.09) = 3.37 for an affine
    // response; non-affine relaxation changes it by tens of percent, not by a factor 2.
    const double ratio = (youngs.at("1") - youngs.at("0.3")) / (youngs.at("0.6") - youngs.at("0.3"));
    EXPECT_GT(ratio, 3.37 / 2.0);
    EXPECT_LT(ratio, 3.37 * 2.0);
    // The HDF5 table holds the same rows.
    {
        h5::Id f = h5::open_file_read_only(dir / "out" / "lambda_quick.h5");
        h5::Id g = h5::open_group(f.get(), "table");
        const auto q = h5::read_strings(g.get(), "quantity");
        const auto v = h5::read_dataset<double>(g.get(), "value");
        const auto x = h5::read_dataset<double>(g.get(), "parameter_number");
        ASSERT_EQ(q.size(), t.size() - 1);
        ASSERT_EQ(v.size(), t.size() - 1);
        for (std::size_t k = 1; k < t.size(); ++k) {
            EXPECT_EQ(q[k - 1], t[k][6]);
            EXPECT_EQ(v[k - 1], std::stod(t[k][7]));   // both shortest round-trip text / exact double
            EXPECT_EQ(x[k - 1], std::stod(t[k][3]));
        }
    }
    for (const char* png : {"lambda_quick_uniaxial_youngs_modulus.png", "lambda_quick_uniaxial_poisson_ratio.png"})
        EXPECT_TRUE(fs::exists(dir / "out" / png)) << png;
    EXPECT_EQ(outputs(dir).find(".partial"), std::string::npos);

    // Determinism: the same study again, from scratch in another directory, gives the same table.
    const fs::path again = test::scratch_dir("study_lambda_again");
    write_study(again, study_text("\"bonds.radius_multiplier\"", "[0.2, 0.5, 0.8, 1.0]", "seeds = [1, 2]\n"));
    ASSERT_EQ(test::run_cli("study -q --quick lambda.toml", again).exit_code, 0);
    EXPECT_EQ(read_table(again / "out" / "lambda_quick.csv"), t);
    // And rerun in place: every specimen is reused (with its saved packing rows): same table.
    ASSERT_EQ(test::run_cli("study -q --quick lambda.toml", dir).exit_code, 0);
    EXPECT_EQ(read_table(dir / "out" / "lambda_quick.csv"), t);
    fs::remove_all(dir);
    fs::remove_all(again);
}

// A solid fraction far above jamming (0.65 against ~0.54 in the 30 mm mould) stalls the
// packing (specimen/packing.hpp): the failing variant of a study.
const std::string jamming_study = "[study]\nname = \"lambda\"\nscene = \"scene/tiny.toml\"\n"
                                  "parameter = \"specimen.solid_fraction\"\nvalues = [0.54, 0.65]\nseeds = [1]\n"
                                  "quick = { values = [0.54, 0.65], seeds = [1], set = { \"specimen.diameter\" = 0.03, "
                                  "\"specimen.height\" = 0.03 } }\n[output]\ndirectory = \"out\"\n";

TEST(StudyKeepGoing, AFailedVariantIsARowWithItsErrorAndTheStudyGoesOn)
{
    const fs::path dir = test::scratch_dir("study_keep_going");
    write_study(dir, jamming_study);
    const test::CliResult r = test::run_cli("study -q --quick --keep-going lambda.toml", dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("variant 2/2: specimen.solid_fraction = 0.65, seed 1: failed"), std::string::npos) << r.output;
    const Table t = read_table(dir / "out" / "lambda_quick.csv");
    ASSERT_GT(t.size(), 2u);
    std::size_t ok = 0, failed = 0;
    for (std::size_t k = 1; k < t.size(); ++k) {
        ASSERT_EQ(t[k].size(), 11u) << k;
        if (t[k][9] == "ok") {
            ++ok;
            EXPECT_EQ(t[k][2], "0.54") << k;
        } else {
            ++failed;
            EXPECT_EQ(t[k][9], "failed") << k;
            EXPECT_EQ(t[k][2], "0.65") << k;
            EXPECT_NE(t[k][10].find("growth stalled"), std::string::npos) << t[k][10];
        }
    }
    EXPECT_GT(ok, 20u);       // the good variant's whole summary
    EXPECT_EQ(failed, 1u);    // one row for the failed one

    // Without --keep-going the study stops at the failure, naming the variant; no table.
    const fs::path stop = test::scratch_dir("study_stops");
    write_study(stop, jamming_study);
    const test::CliResult s = test::run_cli("study -q --quick lambda.toml", stop);
    EXPECT_EQ(s.exit_code, 1) << s.output;
    EXPECT_NE(s.output.find("variant 2/2: specimen.solid_fraction = 0.65, seed 1: failed: pack_specimen: growth stalled"),
              std::string::npos)
        << s.output;
    EXPECT_FALSE(fs::exists(stop / "out" / "lambda_quick.csv"));
}

TEST(StudyProgress, TheVariantLineStaysWholeOnATerminal)
{
    // `script` gives the program a terminal, where progress lines show (app/main.cpp).
    if (test::run_shell("command -v script", fs::temp_directory_path()).exit_code != 0)
        GTEST_SKIP() << "no `script` (util-linux) to run the program on a terminal";
    const fs::path dir = test::scratch_dir("study_progress");
    write_study(dir, study_text("\"bonds.radius_multiplier\"", "[0.5]", "seeds = [1]\n"));
    const test::CliResult r =
        test::run_shell("env -u CI script -qec \"'" ADEM_CLI "' study --quick lambda.toml\" /dev/null", dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string line = "variant 1/3: bonds.radius_multiplier = 0.3, seed 1";
    const auto at = r.output.find(line);
    ASSERT_NE(at, std::string::npos) << r.output;
    // Ended at once (a terminal shows "\r\n"); the progress line comes after, on its own.
    EXPECT_EQ(r.output.substr(at + line.size(), 2), "\r\n") << r.output;
    EXPECT_NE(r.output.find("\runiaxial: step "), std::string::npos) << r.output;
}

TEST(StudyInput, BadStudiesAreRefusedAndNothingIsWritten)
{
    struct Case {
        std::string name, text, expect;
    };
    const std::vector<Case> cases = {
        {"unknown_path", study_text("\"bonds.radius_multplier\"", "[0.3]", ""), "study.parameter"},
        {"unknown_table", study_text("\"test[3].strain_rate\"", "[0.3]", ""), "index 3 is out of range"},
        {"empty_values", study_text("\"bonds.radius_multiplier\"", "[]", ""), "study.values"},
        {"bad_seeds", study_text("\"bonds.radius_multiplier\"", "[0.3]", "seeds = [1, -2]\n"), "study.seeds"},
        {"repeated_seeds", study_text("\"bonds.radius_multiplier\"", "[0.3]", "seeds = [1, 1]\n"), "study.seeds"},
        {"bad_value", study_text("\"bonds.radius_multiplier\"", "[1.5]", ""), "bonds.radius_multiplier"},
        {"bad_set_key", study_text("\"bonds.radius_multiplier\"", "[0.3]", "set = { \"specimen.diametre\" = 0.03 }\n"),
         "study.set.specimen.diametre"},
        {"bad_set_value", study_text("\"bonds.radius_multiplier\"", "[0.3]", "set = { \"specimen.solid_fraction\" = 0.9 }\n"),
         "specimen.solid_fraction"},
        {"unreadable_scene",
         "[study]\nscene = \"nowhere.toml\"\nparameter = \"bonds.radius_multiplier\"\nvalues = [0.3]\n", "study.scene"},
    };
    for (const Case& c : cases) {
        const fs::path dir = test::scratch_dir("study_bad_" + c.name);
        write_study(dir, c.text);
        const test::CliResult r = test::run_cli("study -q lambda.toml", dir);
        EXPECT_EQ(r.exit_code, 2) << c.name << "\n" << r.output;
        EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.name << "\n" << r.output;
        EXPECT_EQ(outputs(dir), "") << c.name;   // nothing written
        fs::remove_all(dir);
    }
}

}  // namespace
}  // namespace adem

namespace adem {
namespace {

// The shipped stiffness-ratio study, --quick (3 variants, ~5 s): E falls and Poisson's
// ratio rises with n = n_bar (theory.md §8.1, affine: alpha = 1/n; tests/lab LabVoigt).
TEST(StudyShipped, QuickStiffnessRatioStudyGivesFallingEAndRisingPoisson)
{
    const fs::path dir = test::scratch_dir("study_shipped");
    const test::CliResult r =
        test::run_cli("study -q --quick '" + test::source_path("paper/studies/stiffness_ratio.toml").string() + "' -o out", dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::map<double, double> youngs, poisson;
    for (const auto& row : read_table(dir / "out" / "stiffness_ratio_quick.csv")) {
        if (row[6] == "youngs_modulus") youngs[std::stod(row[3])] = std::stod(row[7]);
        if (row[6] == "poisson_ratio") poisson[std::stod(row[3])] = std::stod(row[7]);
    }
    ASSERT_EQ(youngs.size(), 3u);
    for (auto a = youngs.begin(), b = std::next(a); b != youngs.end(); ++a, ++b) EXPECT_GT(a->second, b->second);
    for (auto a = poisson.begin(), b = std::next(a); b != poisson.end(); ++a, ++b) EXPECT_LT(a->second, b->second);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace adem

namespace adem {
namespace {

// A seeds-only study (parameter run.seed): each seed packs its own specimen, so the
// particle positions differ and so do the measured moduli; the seed column is the value.
TEST(StudySeeds, EachSeedPacksItsOwnSpecimen)
{
    const fs::path dir = test::scratch_dir("study_seeds");
    write_study(dir, "[study]\nname = \"lambda\"\nscene = \"scene/tiny.toml\"\nparameter = \"run.seed\"\nvalues = [1, 2]\n"
                     "quick = { set = { \"specimen.diameter\" = 0.03, \"specimen.height\" = 0.03 } }\n"
                     "[output]\ndirectory = \"out\"\n");
    ASSERT_EQ(test::run_cli("study -q --quick lambda.toml", dir).exit_code, 0);
    std::map<std::string, std::string> youngs, seed;
    for (const auto& row : read_table(dir / "out" / "lambda_quick.csv"))
        if (row[6] == "youngs_modulus") youngs[row[2]] = row[7], seed[row[2]] = row[4];
    ASSERT_EQ(youngs.size(), 2u);
    EXPECT_EQ(seed.at("1"), "1");
    EXPECT_EQ(seed.at("2"), "2");
    // Two random packings of ~70 balls: equal moduli to all 17 digits only if the seed was ignored.
    EXPECT_NE(youngs.at("1"), youngs.at("2"));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace adem

namespace adem {
namespace {

// Many variants at once (drivers/study.hpp): the strain rate of the test varies, so
// specimens are shared (one per seed) by variants that run on other threads or in other
// processes; two seeds, so two specimens.
std::string shared_specimen_study(const std::string& values, const std::string& seeds)
{
    return "[study]\nname = \"lambda\"\nscene = \"scene/tiny.toml\"\nparameter = \"test[0].strain_rate\"\n"
           "values = [0.2]\nquick = { values = " + values + ", seeds = " + seeds + ", set = { \"specimen.diameter\" "
           "= 0.03, \"specimen.height\" = 0.03 } }\n[output]\ndirectory = \"out\"\n";
}

std::string bytes_of(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The shard runs of `study -q --quick lambda.toml`, K = 1..n, at the same time (as
// `parallel ... --shard {}/n ::: 1 .. n` runs them) into one output directory.
test::CliResult run_shards_at_once(const fs::path& dir, std::size_t n)
{
    std::string command;
    for (std::size_t k = 1; k <= n; ++k)
        command += "CI=true '" ADEM_CLI "' study -q --quick lambda.toml --shard " + std::to_string(k) + "/" +
                   std::to_string(n) + " & p" + std::to_string(k) + "=$!; ";
    for (std::size_t k = 1; k <= n; ++k) command += std::string(k > 1 ? " && " : "") + "wait $p" + std::to_string(k);
    return test::run_shell("{ " + command + "; }", dir);   // braces: all in `dir` (run_shell cds first)
}

// The HDF5 table's columns, every double by its bits (NaN too).
std::map<std::string, std::string> h5_table(const fs::path& p)
{
    std::map<std::string, std::string> out;
    h5::Id f = h5::open_file_read_only(p);
    h5::Id g = h5::open_group(f.get(), "table");
    for (const char* c : {"study", "parameter", "parameter_value", "test", "quantity", "unit", "status", "error"})
        for (const std::string& s : h5::read_strings(g.get(), c)) out[c] += s + '\n';
    for (const char* c : {"parameter_number", "value"}) {
        const std::vector<double> v = h5::read_dataset<double>(g.get(), c);
        out[c].assign(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
    }
    const std::vector<std::int64_t> seed = h5::read_dataset<std::int64_t>(g.get(), "seed");
    out["seed"].assign(reinterpret_cast<const char*>(seed.data()), seed.size() * sizeof(std::int64_t));
    return out;
}

TEST(StudyShards, MergedShardsJobsTwoAndSerialGiveTheSameTableByteForByte)
{
    const std::string text = shared_specimen_study("[0.2, 0.4]", "[1, 3]");   // 4 variants, 2 specimens
    const fs::path serial = test::scratch_dir("study_serial"), jobs = test::scratch_dir("study_jobs"),
                   shards = test::scratch_dir("study_shards");
    for (const fs::path& d : {serial, jobs, shards}) write_study(d, text);
    const test::CliResult s = test::run_cli("study -q --quick lambda.toml", serial);
    ASSERT_EQ(s.exit_code, 0) << s.output;
    const test::CliResult j = test::run_cli("study -q --quick lambda.toml --jobs 2", jobs);
    ASSERT_EQ(j.exit_code, 0) << j.output;
    // Shard 1 of 3 holds variants 0 and 3, shard 2 variant 1, shard 3 variant 2 (i mod 3 = K - 1):
    // seed 1 (variants 0, 2) is packed by shards 1 and 3 at the same time, seed 3 by 1 and 2.
    const test::CliResult sh = run_shards_at_once(shards, 3);
    ASSERT_EQ(sh.exit_code, 0) << sh.output;
    for (std::size_t k = 1; k <= 3; ++k)
        EXPECT_TRUE(fs::exists(shards / "out" / ("lambda_quick.shard-" + std::to_string(k) + "-of-3.csv"))) << k;
    EXPECT_FALSE(fs::exists(shards / "out" / "lambda_quick.csv"));   // a shard writes no table
    const test::CliResult m = test::run_cli("study -q --quick lambda.toml --merge", shards);
    ASSERT_EQ(m.exit_code, 0) << m.output;

    const std::string table = bytes_of(serial / "out" / "lambda_quick.csv");
    const Table t = read_table(serial / "out" / "lambda_quick.csv");
    ASSERT_GT(t.size(), 4u * 20u);   // 4 variants of ~25 rows each
    std::set<std::string> rates, seeds;
    for (std::size_t k = 1; k < t.size(); ++k) {
        EXPECT_EQ(t[k][9], "ok") << k;
        // No wall-clock rows (the study leaves out *seconds): the table is compared whole.
        EXPECT_FALSE(t[k][6].ends_with("seconds")) << t[k][6];
        rates.insert(t[k][2]);
        seeds.insert(t[k][4]);
    }
    EXPECT_EQ(rates, (std::set<std::string>{"0.2", "0.4"}));
    EXPECT_EQ(seeds, (std::set<std::string>{"1", "3"}));
    EXPECT_EQ(bytes_of(jobs / "out" / "lambda_quick.csv"), table);
    EXPECT_EQ(bytes_of(shards / "out" / "lambda_quick.csv"), table);
    // The HDF5 tables hold the same bits (the files differ by HDF5's object times).
    const auto h5 = h5_table(serial / "out" / "lambda_quick.h5");
    EXPECT_EQ(h5_table(jobs / "out" / "lambda_quick.h5"), h5);
    EXPECT_EQ(h5_table(shards / "out" / "lambda_quick.h5"), h5);
    // And the same figures, by name.
    for (const char* png : {"lambda_quick_uniaxial_youngs_modulus.png", "lambda_quick_uniaxial_peak_stress.png"})
        for (const fs::path& d : {serial, jobs, shards}) EXPECT_TRUE(fs::exists(d / "out" / png)) << d << png;
    for (const fs::path& d : {serial, jobs, shards}) {
        EXPECT_EQ(outputs(d).find(".partial"), std::string::npos) << d;
        EXPECT_EQ(outputs(d).find(".lock"), std::string::npos) << d;
        fs::remove_all(d);
    }
}

// One line, exit 2, and no table: what every refused merge gives.
void expect_refused(const fs::path& dir, const std::string& args, const std::vector<std::string>& says)
{
    const test::CliResult r = test::run_cli(args, dir);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << args << "\n" << r.output;
    for (const std::string& s : says) EXPECT_NE(r.output.find(s), std::string::npos) << s << "\n" << r.output;
    EXPECT_FALSE(fs::exists(dir / "out" / "lambda_quick.csv")) << args;
    EXPECT_FALSE(fs::exists(dir / "out" / "lambda_quick.h5")) << args;
}

TEST(StudyShards, MergeRefusesAnotherStudyFileBuildOrSplitAndAMissingOrDuplicateShard)
{
    // One variant: shard 1 of 3 runs it, shards 2 and 3 hold none (their files have no row).
    const fs::path made = test::scratch_dir("study_shards_made");
    write_study(made, shared_specimen_study("[0.4]", "[1]"));
    const test::CliResult sh = run_shards_at_once(made, 3);
    ASSERT_EQ(sh.exit_code, 0) << sh.output;
    const auto shard = [](const fs::path& dir, int k, int n = 3) {
        return dir / "out" / ("lambda_quick.shard-" + std::to_string(k) + "-of-" + std::to_string(n) + ".csv");
    };
    // As the messages name it: relative to the working directory, like the output directory.
    const auto named = [](int k, int n = 3) {
        return "out/lambda_quick.shard-" + std::to_string(k) + "-of-" + std::to_string(n) + ".csv";
    };
    // A fresh copy of the three shard files and the study, for each case.
    int cases = 0;
    const auto copy = [&] {
        const fs::path d = test::scratch_dir("study_merge_" + std::to_string(++cases));
        write_study(d, shared_specimen_study("[0.4]", "[1]"));
        fs::create_directories(d / "out");
        for (int k = 1; k <= 3; ++k) fs::copy_file(shard(made, k), shard(d, k));
        return d;
    };
    const auto edit = [](const fs::path& p, const std::string& from, const std::string& to) {
        std::string text = bytes_of(p);
        const auto at = text.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        std::ofstream(p, std::ios::binary | std::ios::trunc) << text.replace(at, from.size(), to);
    };
    {   // The whole set merges (the check that the cases below fail for their one reason).
        const fs::path d = copy();
        const test::CliResult r = test::run_cli("study -q --quick lambda.toml --merge", d);
        EXPECT_EQ(r.exit_code, 0) << r.output;
        EXPECT_TRUE(fs::exists(d / "out" / "lambda_quick.csv"));
        fs::remove_all(d);
    }
    {   // Another study file: this one changed since the shards ran (its checksum differs).
        const fs::path d = copy();
        std::ofstream(d / "lambda.toml", std::ios::app) << "# edited after the shards ran\n";
        expect_refused(d, "study -q --quick lambda.toml --merge", {named(1), "study_fnv1a64", "another study file"});
        fs::remove_all(d);
    }
    {   // Other variants: the same study file with --set.
        const fs::path d = copy();
        expect_refused(d, "study -q --quick lambda.toml --merge --set 'test[0].target_strain=1e-4'",
                       {named(1), "variants_fnv1a64", "--set"});
        fs::remove_all(d);
    }
    {   // Another build: the build string faked in shard 2.
        const fs::path d = copy();
        edit(shard(d, 2), "# build ", "# build Clang 99.0.0, ");
        expect_refused(d, "study -q --quick lambda.toml --merge", {named(2), "build", "Clang 99.0.0"});
        fs::remove_all(d);
    }
    {   // A missing shard.
        const fs::path d = copy();
        fs::remove(shard(d, 3));
        expect_refused(d, "study -q --quick lambda.toml --merge", {named(3), "missing", "--shard 3/3"});
        fs::remove_all(d);
    }
    {   // A duplicate: shard 1 copied over shard 2's name.
        const fs::path d = copy();
        fs::copy_file(shard(d, 1), shard(d, 2), fs::copy_options::overwrite_existing);
        expect_refused(d, "study -q --quick lambda.toml --merge", {named(2), "duplicate", named(1)});
        fs::remove_all(d);
    }
    {   // Another N: a shard of a split in 4 beside the three of 3.
        const fs::path d = copy();
        fs::copy_file(shard(d, 2), shard(d, 2, 4));
        edit(shard(d, 2, 4), "# shard 2 of 3", "# shard 2 of 4");
        expect_refused(d, "study -q --quick lambda.toml --merge", {named(2, 4), "another split"});
        fs::remove_all(d);
    }
    {   // A cut file: fewer rows than its header says.
        const fs::path d = copy();
        std::string text = bytes_of(shard(d, 1));
        text.resize(text.rfind('\n', text.size() - 2) + 1);
        std::ofstream(shard(d, 1), std::ios::binary | std::ios::trunc) << text;
        expect_refused(d, "study -q --quick lambda.toml --merge", {named(1), "cut or damaged"});
        fs::remove_all(d);
    }
    fs::remove_all(made);
}

// paper/slurm/study_array.sh against a stand-in sbatch that logs its options and runs the
// --wrap command at once: each array task in turn with its SLURM_ARRAY_TASK_ID, then the merge.
const char* fake_sbatch = R"(#!/bin/bash
array=; wrap=
for a in "$@"; do
    echo "$a" >> sbatch.log
    case $a in --array=*) array=${a#--array=} ;; --wrap=*) wrap=${a#--wrap=} ;; esac
done
if [ -n "$array" ]; then
    for k in $(seq "${array%-*}" "${array#*-}"); do SLURM_ARRAY_TASK_ID=$k bash -c "$wrap" >> jobs.log 2>&1 || exit 1; done
else
    bash -c "$wrap" >> jobs.log 2>&1 || exit 1
fi
echo 4242
)";

TEST(StudyShards, SlurmArrayScriptRunsEveryShardThenADependentMerge)
{
    const fs::path dir = test::scratch_dir("study_slurm");
    write_study(dir, shared_specimen_study("[0.4]", "[1]"));
    fs::create_directories(dir / "bin");
    std::ofstream(dir / "bin" / "sbatch") << fake_sbatch;
    fs::permissions(dir / "bin" / "sbatch", fs::perms::owner_all);
    const test::CliResult r = test::run_shell("PATH=\"$PWD/bin:$PATH\" CI=true ASPHALT_DEM='" ADEM_CLI "' bash " +
                                                  test::quoted(test::source_path("paper/slurm/study_array.sh")) +
                                                  " lambda.toml 3 --quick -q",
                                              dir);
    ASSERT_EQ(r.exit_code, 0) << r.output << bytes_of(dir / "jobs.log");
    EXPECT_NE(r.output.find("job array 4242 (tasks 1-3)"), std::string::npos) << r.output;
    const std::string log = bytes_of(dir / "sbatch.log");
    EXPECT_NE(log.find("--array=1-3\n"), std::string::npos) << log;
    EXPECT_NE(log.find("--dependency=afterok:4242\n"), std::string::npos) << log;
    EXPECT_NE(log.find("--shard $SLURM_ARRAY_TASK_ID/3"), std::string::npos) << log;
    for (int k = 1; k <= 3; ++k)
        EXPECT_TRUE(fs::exists(dir / "out" / ("lambda_quick.shard-" + std::to_string(k) + "-of-3.csv"))) << k;
    EXPECT_GT(read_table(dir / "out" / "lambda_quick.csv").size(), 20u);   // merged: the one variant's rows
    EXPECT_EQ(bytes_of(dir / "jobs.log"), "");                             // -q: nothing but errors
    fs::remove_all(dir);
}

TEST(StudyShards, BadShardOrJobsIsAOneLineUsageErrorAndNothingIsWritten)
{
    const fs::path dir = test::scratch_dir("study_bad_shard");
    write_study(dir, shared_specimen_study("[0.4]", "[1]"));
    for (const std::string bad : {"0/3", "4/3", "3", "1/0", "-1/3", "a/b", "1/3x", "''"}) {
        const test::CliResult r = test::run_cli("study -q --quick lambda.toml --shard " + bad, dir);
        EXPECT_EQ(r.exit_code, 2) << bad << "\n" << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << bad << "\n" << r.output;
        EXPECT_TRUE(r.output.starts_with("usage error: --shard")) << bad << "\n" << r.output;
    }
    for (const std::string args : {"--jobs 0", "--jobs -2", "--jobs two", "--merge --shard 1/2", "--merge --jobs 2"}) {
        const test::CliResult r = test::run_cli("study -q --quick lambda.toml " + args, dir);
        EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << args << "\n" << r.output;
        EXPECT_TRUE(r.output.starts_with("usage error: ")) << args << "\n" << r.output;
    }
    EXPECT_EQ(outputs(dir), "");
    fs::remove_all(dir);
}

}  // namespace
}  // namespace adem
