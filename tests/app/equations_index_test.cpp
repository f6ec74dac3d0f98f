// paper/equations.md and the "// seed Eq. N" tags in src/ agree: every
// tag's file is listed under its equation, and every listed file carries the tag.
#include "support/cli.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace adem {
namespace {

// "seed Eq. 6", "seed Eqs. 6-7", "seed Eqs. 2, 4, 8" -> {6}, {6, 7}, {2, 4, 8}.
std::set<int> equations_in(const std::string& tag_numbers)
{
    std::set<int> out;
    std::smatch m;
    std::string rest = tag_numbers;
    const std::regex item(R"((\d+)(?:-(\d+))?)");
    while (std::regex_search(rest, m, item)) {
        const int first = std::stoi(m[1]);
        const int last = m[2].matched ? std::stoi(m[2]) : first;
        for (int k = first; k <= last; ++k) out.insert(k);
        rest = m.suffix();
    }
    return out;
}

std::map<int, std::set<std::string>> tags_in_sources()
{
    std::map<int, std::set<std::string>> out;
    const std::regex tag(R"(seed Eqs?\. (\d+(?:-\d+)?(?:, \d+(?:-\d+)?)*))");
    const auto root = test::source_path("");
    for (const auto& e : std::filesystem::recursive_directory_iterator(test::source_path("src"))) {
        if (!e.is_regular_file()) continue;
        std::ifstream in(e.path());
        std::stringstream text;
        text << in.rdbuf();
        const std::string s = text.str();
        const std::string rel = std::filesystem::relative(e.path(), root).string();
        for (std::sregex_iterator it(s.begin(), s.end(), tag), end; it != end; ++it)
            for (int k : equations_in((*it)[1])) out[k].insert(rel);
    }
    return out;
}

std::map<int, std::set<std::string>> files_in_index()
{
    std::map<int, std::set<std::string>> out;
    std::ifstream in(test::source_path("paper/equations.md"));
    const std::regex row(R"(^\| (\d+) \|[^|]*\| ([^|]*) \|)");
    const std::regex file(R"(src/[A-Za-z0-9_/]+\.[ch]pp)");
    for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (!std::regex_search(line, m, row)) continue;
        const std::string cell = m[2];
        for (std::sregex_iterator it(cell.begin(), cell.end(), file), end; it != end; ++it)
            out[std::stoi(m[1])].insert(it->str());
    }
    return out;
}

TEST(EquationIndex, EveryTagInSourceIsIndexed)
{
    const auto tags = tags_in_sources();
    const auto index = files_in_index();
    ASSERT_FALSE(tags.empty());
    for (const auto& [eq, files] : tags)
        for (const auto& f : files)
            EXPECT_TRUE(index.count(eq) && index.at(eq).count(f)) << "seed Eq. " << eq << " in " << f
                                                                  << " is missing from paper/equations.md";
}

TEST(EquationIndex, EveryIndexedFileCarriesTheTag)
{
    const auto tags = tags_in_sources();
    for (const auto& [eq, files] : files_in_index())
        for (const auto& f : files)
            EXPECT_TRUE(tags.count(eq) && tags.at(eq).count(f)) << f << " is listed for seed Eq. " << eq
                                                                << " but does not carry the tag";
}

}  // namespace
}  // namespace adem
