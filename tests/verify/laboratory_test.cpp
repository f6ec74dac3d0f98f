// The laboratory cases of the verification suite (verification/cases/laboratory/):
// each quick case passes and its teaching page shows a run of it, the real-data case is
// skipped with a reason when the data folder is not given or holds no such file, and passes
// when ../shared/data is present.
#include "support/cli.hpp"
#include "cases/laboratory/laboratory_cases.hpp"
#include "verify/page_check.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

namespace adem::verify {
namespace {

namespace fs = std::filesystem;

const Case& find_case(const std::vector<Case>& cases, const std::string& name)
{
    for (const Case& c : cases)
        if (c.name == name) return c;
    throw std::runtime_error("no case " + name);
}

CaseContext context(const std::string& name, fs::path data_dir)
{
    CaseContext ctx;
    ctx.output_dir = test::scratch_dir("laboratory_" + name);   // removed when every test passed
    ctx.source_dir = ADEM_SOURCE_DIR;
    ctx.data_dir = std::move(data_dir);
    return ctx;
}

void expect_passed(const CaseResult& r)
{
    ASSERT_FALSE(r.skipped) << *r.skipped;
    ASSERT_FALSE(r.checks.empty());
    for (const Check& c : r.checks)
        EXPECT_TRUE(c.passed) << c.quantity << ": reference " << c.reference << ", computed " << c.computed
                              << ", error " << c.error << " > " << c.tolerance;
    for (const fs::path& f : r.figures) EXPECT_TRUE(fs::exists(f)) << f;
}

TEST(LaboratoryCases, NamesArePrefixedAndQuick)
{
    const std::vector<Case> cases = laboratory_cases();
    ASSERT_EQ(cases.size(), 3u);
    for (const Case& c : cases) {
        EXPECT_EQ(c.name.rfind("laboratory_", 0), 0u) << c.name;
        EXPECT_TRUE(c.quick) << c.name;
        EXPECT_TRUE(fs::exists(fs::path(ADEM_SOURCE_DIR) / "verification/pages" / (c.name + ".md"))) << c.name;
    }
}

TEST(LaboratoryCases, ImportFitPasses)
{
    const std::vector<Case> cases = laboratory_cases();
    const Case& c = find_case(cases, "laboratory_curve_import_fit");
    const CaseResult r = c.run(context(c.name, {}));
    expect_passed(r);
    expect_page_shows(default_source_dir() / "verification" / "pages", c.name, r);
}

TEST(LaboratoryCases, AlignmentPasses)
{
    const std::vector<Case> cases = laboratory_cases();
    const Case& c = find_case(cases, "laboratory_curve_alignment");
    const CaseResult r = c.run(context(c.name, {}));
    expect_passed(r);
    expect_page_shows(default_source_dir() / "verification" / "pages", c.name, r);
}

TEST(LaboratoryCases, BinderSkippedWithoutData)
{
    const std::vector<Case> cases = laboratory_cases();
    const Case& c = find_case(cases, "laboratory_binder_dsr_burgers");
    const CaseResult none = c.run(context(c.name, {}));
    ASSERT_TRUE(none.skipped);
    EXPECT_NE(none.skipped->find("no data folder"), std::string::npos) << *none.skipped;
    EXPECT_TRUE(none.checks.empty());
    const CaseContext empty_dir = context(c.name + "_empty", {});
    const CaseResult absent = c.run(context(c.name, empty_dir.output_dir));   // a folder without the file
    ASSERT_TRUE(absent.skipped);
    EXPECT_NE(absent.skipped->find("binder_frequency_sweep_lane1_rep1.csv"), std::string::npos) << *absent.skipped;
}

TEST(LaboratoryCases, BinderPassesWithTheSharedData)
{
    const fs::path data = fs::path(ADEM_SOURCE_DIR).parent_path() / "shared" / "data";
    if (!fs::exists(data / "binder_frequency_sweep_lane1_rep1.csv")) GTEST_SKIP() << "no " << data;
    const std::vector<Case> cases = laboratory_cases();
    const Case& c = find_case(cases, "laboratory_binder_dsr_burgers");
    const CaseResult r = c.run(context(c.name, data));
    expect_passed(r);
    EXPECT_EQ(r.checks.size(), 8u);   // the column consistency and one per temperature (7)
    expect_page_shows(default_source_dir() / "verification" / "pages", c.name, r);
    std::cout << r.summary << "\n";
}

}  // namespace
}  // namespace adem::verify
