// The include layers (README.md, "Layers"): every #include "..." under src/, verification/
// and benchmarks/ that names a file of the project points to the file's own layer or one
// below it, and the product (src/ but its entry point src/app, which hosts `verify`) never
// includes the code that judges it (verification/). The order is written here, once, and
// README.md must show the same line.
#include "support/cli.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace adem {
namespace {

namespace fs = std::filesystem;

// Bottom to top. verification/oracles sits right above src/core: an oracle may use the
// vector types, never a law, so it can disagree with the laws it judges.
const std::vector<std::string> layers = {
    "src/core",     "verification/oracles", "src/bodies",          "src/geometry",       "src/laws",
    "src/world",    "src/detect",           "src/engine",          "src/lab",            "src/specimen",
    "src/io",       "src/drivers",          "verification/suite",  "verification/cases", "benchmarks",
    "src/app",
};

// The layer of a path relative to the source tree ("src/io/scene.cpp" -> index of src/io), or -1.
int layer_of(const std::string& relative)
{
    for (std::size_t k = 0; k < layers.size(); ++k)
        if (relative.rfind(layers[k] + "/", 0) == 0) return static_cast<int>(k);
    return -1;
}

// A quoted include resolves against the include directories src/ and verification/, or the
// including file's own folder; "" when it names no file of the project (a library header).
std::string resolve(const std::string& included, const fs::path& from)
{
    const fs::path root = test::source_path("");
    for (const fs::path& dir : {root / "src", root / "verification", from.parent_path()})
        if (fs::exists(dir / included)) return fs::relative(fs::weakly_canonical(dir / included), root).string();
    return "";
}

struct Include {
    std::string file, line_text, target;
    int line = 0;
};

std::vector<Include> project_includes()
{
    std::vector<Include> out;
    const fs::path root = test::source_path("");
    const std::regex include(R"re(^\s*#\s*include\s*"([^"]+)")re");
    for (const char* top : {"src", "verification", "benchmarks"})
        for (const auto& e : fs::recursive_directory_iterator(root / top)) {
            const std::string ext = e.path().extension().string();
            if (!e.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
            std::ifstream in(e.path());
            int n = 0;
            for (std::string line; std::getline(in, line);) {
                ++n;
                std::smatch m;
                if (!std::regex_search(line, m, include)) continue;
                const std::string target = resolve(m[1], e.path());
                if (!target.empty())
                    out.push_back({fs::relative(e.path(), root).string(), line, target, n});
            }
        }
    return out;
}

TEST(IncludeLayers, EveryIncludeLooksDown)
{
    const auto includes = project_includes();
    ASSERT_GT(includes.size(), 200u);   // the scan found the tree
    for (const Include& i : includes) {
        const int from = layer_of(i.file), to = layer_of(i.target);
        ASSERT_GE(from, 0) << i.file << " is in no layer: add its folder to the list";
        ASSERT_GE(to, 0) << i.target << " is in no layer: add its folder to the list";
        EXPECT_LE(to, from) << i.file << ":" << i.line << " includes " << i.target << ", a layer above its own ("
                            << layers[from] << " < " << layers[to] << ")";
        const bool product = i.file.rfind("src/", 0) == 0 && i.file.rfind("src/app/", 0) != 0;
        EXPECT_FALSE(product && i.target.rfind("verification/", 0) == 0)
            << i.file << ":" << i.line << " includes " << i.target
            << ": the product does not depend on the code that judges it";
    }
}

TEST(IncludeLayers, EveryFolderIsInALayer)
{
    const fs::path root = test::source_path("");
    for (const char* top : {"src", "verification", "benchmarks"})
        for (const auto& e : fs::recursive_directory_iterator(root / top)) {
            const std::string ext = e.path().extension().string();
            if (e.is_regular_file() && (ext == ".cpp" || ext == ".hpp")) {
                EXPECT_GE(layer_of(fs::relative(e.path(), root).string()), 0) << e.path();
            }
        }
}

TEST(IncludeLayers, TheReadmeShowsTheSameOrder)
{
    std::ifstream in(test::source_path("README.md"));
    std::stringstream text;
    text << in.rdbuf();
    std::string line;
    for (std::size_t k = 0; k < layers.size(); ++k) line += (k ? " → " : "") + layers[k];
    EXPECT_NE(text.str().find(line), std::string::npos) << "README.md should show the layers as\n" << line;
}

// No two files share a name in different folders (README.md and CMakeLists.txt are the
// conventional names of a folder's index and build file), and no two C++ sources share a
// stem in different folders (a .hpp and its .cpp sit in one folder; a case's .cpp and the
// scene .toml it runs may share one).
TEST(IncludeLayers, NoTwoFilesShareAName)
{
    const fs::path root = test::source_path("");
    std::map<std::string, std::string> seen, stems;
    for (const char* top : {"src", "verification", "benchmarks", "tests", "paper"})
        for (const auto& e : fs::recursive_directory_iterator(root / top)) {
            if (!e.is_regular_file()) continue;
            const std::string name = e.path().filename().string();
            if (name == "README.md" || name == "CMakeLists.txt") continue;
            const std::string where = fs::relative(e.path(), root).string();
            const auto [it, fresh] = seen.emplace(name, where);
            EXPECT_TRUE(fresh) << where << " and " << it->second << " share a name";
            const std::string ext = e.path().extension().string();
            if (ext == ".cpp" || ext == ".hpp") {
                const std::string folder = e.path().parent_path().string();
                const auto [s, first] = stems.emplace(e.path().stem().string(), folder);
                EXPECT_TRUE(first || s->second == folder)
                    << where << " shares its stem with a source in " << fs::relative(s->second, root).string();
            }
        }
}

}  // namespace
}  // namespace adem
