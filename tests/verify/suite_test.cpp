// The runner of `asphalt-dem verify` (verification/suite/suite.hpp): selection, pass/fail
// rules, verification.json and report.md, atomic writes, and the command's exit codes.
#include "core/check.hpp"
#include "suite/suite.hpp"
#include "support/cli.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace adem::verify {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p)
{
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// One passing case (with a figure), one failing check, one skipped, one throwing, one
// not quick, one with an odd name that needs escaping in its title.
std::vector<Case> synthetic_cases()
{
    std::vector<Case> cases;
    cases.push_back({"synthetic_pass", "A case that passes", "closed form 1 + 1 = 2", true, [](const CaseContext& ctx) {
                         CaseResult r;
                         r.checks.push_back(relative_check("sum [-]", 2.0, 1.0 + 1.0, 1e-15));
                         r.checks.push_back(at_most_check("bound [-]", 1.0, 0.5));
                         std::ofstream(ctx.output_dir / "figure.png") << "png";
                         r.figures.push_back(ctx.output_dir / "figure.png");
                         r.summary = "sum of two ones";
                         return r;
                     }});
    cases.push_back({"synthetic_fail", "A case with a \"quoted\" title\tand a tab", "nothing", true, [](const CaseContext&) {
                         CaseResult r;
                         r.checks.push_back(relative_check("good [-]", 1.0, 1.0, 1e-12));
                         r.checks.push_back(absolute_check("bad [N]", 1.0, 1.5, 0.1, "N"));
                         r.checks.push_back(absolute_check("nan [N]", 1.0, std::numeric_limits<double>::quiet_NaN(), 0.1, "N"));
                         return r;
                     }});
    cases.push_back({"synthetic_skip", "A case without its data", "lab data", true, [](const CaseContext&) {
                         CaseResult r;
                         r.skipped = "no data folder";
                         return r;
                     }});
    cases.push_back({"synthetic_throw", "A case that throws", "none", true, [](const CaseContext&) -> CaseResult {
                         throw std::runtime_error("boom \\ backslash");
                     }});
    cases.push_back({"synthetic_slow", "A case of the full set only", "none", false, [](const CaseContext&) {
                         CaseResult r;
                         r.checks.push_back(relative_check("x [-]", 1.0, 1.0, 0.0));
                         return r;
                     }});
    return cases;
}

SuiteOptions options_in(const fs::path& dir)
{
    SuiteOptions o;
    o.output_dir = dir / "out";
    o.source_dir = dir / "src";
    fs::create_directories(o.source_dir / "verification" / "pages");
    return o;
}

TEST(VerifySuite, TotalsAndPassRules)
{
    const fs::path dir = test::scratch_dir("verify_suite_totals");
    const SuiteResult r = run_suite(synthetic_cases(), options_in(dir));
    // quick set: 4 cases; pass needs every check passed; a skip is neither; a throw fails
    ASSERT_EQ(r.cases.size(), 4u);
    EXPECT_EQ(r.passed, 1u);
    EXPECT_EQ(r.failed, 2u);
    EXPECT_EQ(r.skipped, 1u);
    EXPECT_TRUE(r.cases[0].passed);
    EXPECT_FALSE(r.cases[1].passed);
    EXPECT_FALSE(r.cases[2].passed);
    EXPECT_FALSE(r.cases[3].passed);
    EXPECT_EQ(r.cases[3].error, "boom \\ backslash");
    for (const auto& c : r.cases) EXPECT_TRUE(fs::is_directory(dir / "out" / c.meta.name)) << c.meta.name;
    EXPECT_FALSE(fs::exists(dir / "out" / "synthetic_slow"));
    EXPECT_TRUE(fs::exists(r.json));
    EXPECT_TRUE(fs::exists(r.report));
    EXPECT_FALSE(fs::exists(dir / "out" / "verification.json.partial"));
    EXPECT_FALSE(fs::exists(dir / "out" / "report.md.partial"));
}

TEST(VerifySuite, FullAndOnlySelect)
{
    const fs::path dir = test::scratch_dir("verify_suite_select");
    SuiteOptions o = options_in(dir);
    o.full = true;
    EXPECT_EQ(run_suite(synthetic_cases(), o).cases.size(), 5u);
    o.only = "sl";   // synthetic_slow only
    const SuiteResult one = run_suite(synthetic_cases(), o);
    ASSERT_EQ(one.cases.size(), 1u);
    EXPECT_EQ(one.cases[0].meta.name, "synthetic_slow");
    o.only = "no_such_case";
    EXPECT_THROW(run_suite(synthetic_cases(), o), adem::InputError);   // 0 cases: an input error (exit 2)
}

TEST(VerifySuite, JsonHoldsEveryCaseAndCheck)
{
    const fs::path dir = test::scratch_dir("verify_suite_json");
    const SuiteResult r = run_suite(synthetic_cases(), options_in(dir));
    const std::string j = read_text(r.json);
    EXPECT_TRUE(contains(j, "\"totals\": {\"cases\": 4, \"passed\": 1, \"failed\": 2, \"skipped\": 1")) << j;
    EXPECT_TRUE(contains(j, "\"passed\": false,\n  \"cases\""));   // the suite failed
    EXPECT_TRUE(contains(j, "\"name\": \"synthetic_pass\""));
    EXPECT_TRUE(contains(j, "\"skip_reason\": \"no data folder\""));
    // escaping: quotes, tab, backslash
    EXPECT_TRUE(contains(j, "\"title\": \"A case with a \\\"quoted\\\" title\\tand a tab\"")) << j;
    EXPECT_TRUE(contains(j, "\"error\": \"boom \\\\ backslash\""));
    // 17 significant digits: 1/3-like values round-trip; NaN is null
    EXPECT_TRUE(contains(j, "\"computed\": null"));
    EXPECT_TRUE(contains(j, "{\"quantity\": \"bad [N]\", \"reference\": 1, \"computed\": 1.5, \"error\": 0.5, "
                            "\"error_kind\": \"absolute [N]\", \"tolerance\": 0.10000000000000001, \"passed\": false}"))
        << j;
    EXPECT_TRUE(contains(j, "\"figures\": [\"synthetic_pass/figure.png\"]"));
    // balanced brackets and braces outside strings: a minimal well-formedness check
    int braces = 0, brackets = 0;
    bool in_string = false;
    for (std::size_t k = 0; k < j.size(); ++k) {
        const char ch = j[k];
        if (in_string) {
            if (ch == '\\') ++k;
            else if (ch == '"') in_string = false;
            else EXPECT_GE(static_cast<unsigned char>(ch), 0x20) << "raw control character in a string";
            continue;
        }
        if (ch == '"') in_string = true;
        braces += ch == '{' ? 1 : ch == '}' ? -1 : 0;
        brackets += ch == '[' ? 1 : ch == ']' ? -1 : 0;
        EXPECT_GE(braces, 0);
        EXPECT_GE(brackets, 0);
    }
    EXPECT_EQ(braces, 0);
    EXPECT_EQ(brackets, 0);
    EXPECT_FALSE(in_string);
}

TEST(VerifySuite, ReportHasSummarySectionsFiguresAndPageLinks)
{
    const fs::path dir = test::scratch_dir("verify_suite_report");
    const SuiteResult r = run_suite(synthetic_cases(), options_in(dir));
    const std::string m = read_text(r.report);
    EXPECT_TRUE(contains(m, "**FAILED**: 4 case(s), 1 passed, 2 failed, 1 skipped")) << m;
    EXPECT_TRUE(contains(m, "| [synthetic_pass](#synthetic_pass) | PASS |"));
    EXPECT_TRUE(contains(m, "| [synthetic_skip](#synthetic_skip) | SKIP |"));
    EXPECT_TRUE(contains(m, "| [synthetic_throw](#synthetic_throw) | FAIL |"));
    EXPECT_TRUE(contains(m, "## A case that passes"));
    EXPECT_TRUE(contains(m, "| bad [N] | 1 | 1.5 | 0.5 | absolute [N] | 0.1 | **no** |"));
    EXPECT_TRUE(contains(m, "![figure.png](synthetic_pass/figure.png)"));
    // DIR = scratch/out, pages in scratch/src/verification/pages: one level up, then down
    EXPECT_TRUE(contains(m, "(../src/verification/pages/synthetic_pass.md)")) << m;
    EXPECT_TRUE(contains(m, "Skipped: no data folder"));
    EXPECT_TRUE(contains(m, "boom \\ backslash"));
    EXPECT_FALSE(contains(m, "20" "26-"));   // date-free
}

TEST(VerifySuite, RerunReplacesStaleCaseFiles)
{
    const fs::path dir = test::scratch_dir("verify_suite_rerun");
    const SuiteOptions o = options_in(dir);
    fs::create_directories(o.output_dir / "synthetic_pass");
    std::ofstream(o.output_dir / "synthetic_pass" / "stale.png") << "old";
    run_suite(synthetic_cases(), o);
    EXPECT_FALSE(fs::exists(o.output_dir / "synthetic_pass" / "stale.png"));
    EXPECT_TRUE(fs::exists(o.output_dir / "synthetic_pass" / "figure.png"));
}

TEST(VerifySuite, WorstCheckPrefersFailures)
{
    const std::vector<Check> checks = {relative_check("a", 1.0, 1.0 + 5e-13, 1e-12), absolute_check("b", 0.0, 2.0, 1.0, "m"),
                                       relative_check("c", 1.0, 1.0 + 9e-13, 1e-12)};
    ASSERT_NE(worst_check(checks), nullptr);
    EXPECT_EQ(worst_check(checks)->quantity, "b");
    const std::vector<Check> ok = {checks[0], checks[2]};
    EXPECT_EQ(worst_check(ok)->quantity, "c");   // 0.9 of its tolerance beats 0.5
    EXPECT_EQ(worst_check({}), nullptr);
}

TEST(VerifyCommand, ExitCodes)
{
    const fs::path dir = test::scratch_dir("verify_command");
    // 0 cases selected: exit 2, nothing written
    test::CliResult r = test::run_cli("verify --only no_case_has_this_name -o out", dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out" / "verification.json"));
    // a passing case: exit 0, both files, one line for the case
    r = test::run_cli("verify --only elastic_bond_disk -o out", dir);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "elastic_bond_disk")) << r.output;
    EXPECT_TRUE(contains(r.output, "PASS")) << r.output;
    EXPECT_TRUE(fs::exists(dir / "out" / "verification.json"));
    EXPECT_TRUE(fs::exists(dir / "out" / "report.md"));
    // a failing case (its scene is missing from a wrong source tree): exit 4, still reported
    r = test::run_cli("verify --only elastic_two_ball_stretch --source nowhere -o out2 -q", dir);
    EXPECT_EQ(r.exit_code, 4) << r.output;
    EXPECT_TRUE(contains(r.output, "FAILED: 1 case(s), 0 passed, 1 failed")) << r.output;
    EXPECT_FALSE(contains(r.output, "elastic_two_ball_stretch ")) << r.output;   // -q: no line per case
    EXPECT_TRUE(contains(read_text(dir / "out2" / "verification.json"), "\"failed\": 1"));
}

}  // namespace
}  // namespace adem::verify
