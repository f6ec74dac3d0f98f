// The elastic verification cases (verification/cases/elastic/, one file per case): every
// quick case passes against its closed form (theory.md §1-4, §7, §21-22; the tolerances are
// the cases' own, each justified in the case and its page), writes the figures it lists and
// is shown by its teaching page; and every case of the whole table has a unique name and a
// teaching page with the four sections.
#include "cases/elastic/elastic_cases.hpp"
#include "suite/suite.hpp"
#include "support/cli.hpp"
#include "verify/page_check.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

namespace adem::verify {
namespace {

namespace fs = std::filesystem;

class ElasticCase : public ::testing::TestWithParam<std::string> {};

TEST_P(ElasticCase, PassesItsChecks)
{
    for (const Case& c : elastic_cases()) {
        if (c.name != GetParam()) continue;
        ASSERT_TRUE(c.quick) << "every elastic case is in the quick set";
        CaseContext ctx;
        ctx.output_dir = test::scratch_dir("elastic_case_" + c.name);
        ctx.source_dir = default_source_dir();
        const CaseResult r = c.run(ctx);
        EXPECT_FALSE(r.skipped) << *r.skipped;
        ASSERT_FALSE(r.checks.empty());
        for (const Check& k : r.checks) EXPECT_TRUE(k.passed) << describe_check(k) << " computed " << k.computed
                                                                << " reference " << k.reference;
        for (const fs::path& f : r.figures) {
            EXPECT_TRUE(fs::exists(f)) << f;
            EXPECT_GT(fs::file_size(f), 1000u) << f;   // a drawn PNG, not an empty file
        }
        expect_page_shows(default_source_dir() / "verification" / "pages", c.name, r);
        return;
    }
    FAIL() << "no case " << GetParam();
}

std::vector<std::string> elastic_names()
{
    std::vector<std::string> names;
    for (const Case& c : elastic_cases()) names.push_back(c.name);
    return names;
}

INSTANTIATE_TEST_SUITE_P(Verify, ElasticCase, ::testing::ValuesIn(elastic_names()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

TEST(VerifyTable, ElasticGroupIsInTheTableInOrder)
{
    const std::vector<Case> all = all_cases();
    std::vector<std::string> in_table;
    for (const Case& c : all)
        if (c.name.rfind("elastic_", 0) == 0) in_table.push_back(c.name);
    EXPECT_EQ(in_table, elastic_names());
    EXPECT_GE(in_table.size(), 12u);
}

TEST(VerifyTable, NamesUniqueAndEveryCaseHasItsPage)
{
    std::set<std::string> seen;
    const fs::path pages = default_source_dir() / "verification" / "pages";
    std::ifstream index_file(pages / "README.md");
    ASSERT_TRUE(index_file) << "verification/pages/README.md";
    std::stringstream index;
    index << index_file.rdbuf();
    for (const Case& c : all_cases()) {
        EXPECT_TRUE(seen.insert(c.name).second) << "duplicate case name " << c.name;
        EXPECT_FALSE(c.title.empty()) << c.name;
        EXPECT_FALSE(c.reference.empty()) << c.name;
        for (const char ch : c.name) EXPECT_TRUE((ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_') << c.name;
        std::ifstream in(pages / (c.name + ".md"));
        ASSERT_TRUE(in) << "no page verification/pages/" << c.name << ".md";
        std::stringstream s;
        s << in.rdbuf();
        const std::string text = s.str();
        EXPECT_EQ(text.rfind("# ", 0), 0u) << c.name << ": the page starts with its title";
        for (const char* h : {"\n## Theory", "\n## The scene", "\n## Expected result", "\n## What the plot shows",
                              "\n## Results of a run", "\n## Try this"})
            EXPECT_NE(text.find(h), std::string::npos) << c.name << ".md lacks " << h + 1;
        if (c.name.rfind("elastic_", 0) == 0) {
            EXPECT_NE(index.str().find("(" + c.name + ".md)"), std::string::npos) << c.name << " not in pages/README.md";
        }
    }
}

}  // namespace
}  // namespace adem::verify
