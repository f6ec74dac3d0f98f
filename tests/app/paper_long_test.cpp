// `asphalt-dem paper --quick` end to end (~2 min here): every figure listed in
// figures.md exists and is a non-empty PNG.
#include "support/cli.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>

namespace adem {
namespace {

namespace fs = std::filesystem;

TEST(PaperFigures, QuickRunWritesEveryListedFigure)
{
    const fs::path dir = test::scratch_dir("paper_quick");
    const test::CliResult r = test::run_cli("paper -q --quick -o out", dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(dir / "out" / "figures.md");
    ASSERT_TRUE(in);
    int figures = 0;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("| ", 0) != 0 || line.find(".png") == std::string::npos) continue;
        const std::string name = line.substr(2, line.find(' ', 2) - 2);
        const fs::path png = dir / "out" / name;
        ASSERT_TRUE(fs::exists(png)) << name;
        std::ifstream f(png, std::ios::binary);
        char magic[4] = {};
        f.read(magic, 4);
        EXPECT_EQ(std::string(magic + 1, 3), "PNG") << name;   // PNG signature \x89 P N G
        EXPECT_GT(fs::file_size(png), 1000u) << name;
        EXPECT_NE(r.output.find(name), std::string::npos) << name << " not printed";
        ++figures;
    }
    // one or two per study (13 studies), plus stress_strain_speeds, breakage_over_time, creep_curves
    EXPECT_GE(figures, 13 + 3);
    for (const char* name : {"stress_strain_speeds.png", "breakage_over_time.png", "creep_curves.png"})
        EXPECT_TRUE(fs::exists(dir / "out" / name)) << name;
    EXPECT_EQ(test::list_files(dir / "out").find(".partial"), std::string::npos);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace adem
