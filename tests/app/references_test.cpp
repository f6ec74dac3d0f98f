// Every document the code cites is in the repository: each "theory.md §N.M" (and the
// further §s of a list or range after it) names a section of paper/theory.md by its anchor
// <a id="sN.M">, and nothing cites a file that a clone does not hold.
#include "support/cli.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace adem {
namespace {

namespace fs = std::filesystem;

std::string text_of(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::set<std::string> theory_anchors()
{
    std::set<std::string> out;
    const std::string t = text_of(test::source_path("paper/theory.md"));
    const std::regex anchor(R"re(<a id="s([0-9.]+)"></a>)re");
    for (std::sregex_iterator it(t.begin(), t.end(), anchor), end; it != end; ++it) out.insert((*it)[1]);
    return out;
}

// The text files of the repository that cite: sources, tests, pages, scenes, documents.
std::vector<fs::path> citing_files()
{
    std::vector<fs::path> out{test::source_path("README.md")};
    for (const char* top : {"src", "verification", "tests", "benchmarks", "paper"})
        for (const auto& e : fs::recursive_directory_iterator(test::source_path(top))) {
            const std::string ext = e.path().extension().string();
            if (e.is_regular_file() && (ext == ".cpp" || ext == ".hpp" || ext == ".md" || ext == ".toml" || ext == ".py"))
                out.push_back(e.path());
        }
    return out;
}

TEST(TheoryCitations, EveryCitedSectionExists)
{
    const std::set<std::string> anchors = theory_anchors();
    ASSERT_GT(anchors.size(), 50u);
    // "theory.md §5.2", "theory.md §5.2, §6", "theory.md §1-2", "theory.md\n// §7.3"
    const std::regex citation(R"(theory\.md\s*(?://\s*)?((?:§[0-9]+(?:\.[0-9]+)*(?:-[0-9]+(?:\.[0-9]+)*)?(?:,\s*|\s+and\s+)?)+))");
    const std::regex section(R"(§([0-9]+(?:\.[0-9]+)*)(?:-([0-9]+(?:\.[0-9]+)*))?)");
    std::size_t cited = 0;
    for (const fs::path& p : citing_files()) {
        const std::string t = text_of(p);
        for (std::sregex_iterator it(t.begin(), t.end(), citation), end; it != end; ++it) {
            const std::string list = (*it)[1];
            for (std::sregex_iterator s(list.begin(), list.end(), section), e; s != e; ++s)
                for (int k : {1, 2}) {
                    if (!(*s)[k].matched) continue;
                    std::string id = (*s)[k];
                    if (!id.empty() && id.back() == '.') id.pop_back();
                    ++cited;
                    EXPECT_TRUE(anchors.count(id)) << p << " cites theory.md §" << id << ", which has no anchor s" << id;
                }
        }
    }
    EXPECT_GT(cited, 500u);
}

// Documents outside the repository (the specification the project was written from, its
// style guide) are not cited: a clone would not find them.
TEST(TheoryCitations, NothingCitesADocumentOutsideTheRepository)
{
    for (const fs::path& p : citing_files()) {
        const std::string t = text_of(p);
        // Spelled in pieces, so that this file does not cite them itself.
        for (const std::string& outside : {std::string("physics") + ".md", std::string("style") + ".md",
                                           std::string("shared/") + "design"})
            EXPECT_EQ(t.find(outside), std::string::npos) << p << " cites " << outside << ", not in the repository";
    }
}

}  // namespace
}  // namespace adem
