// Every shipped study of paper/studies/ runs with --quick through `asphalt-dem study`
// (~5 s each here) and writes its table, HDF5 file and figures.
#include "support/cli.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>

namespace adem {
namespace {

namespace fs = std::filesystem;

TEST(StudyShipped, EveryShippedStudyRunsQuick)
{
    const fs::path dir = test::scratch_dir("studies_quick");
    for (const auto& e : fs::directory_iterator(test::source_path("paper/studies"))) {
        if (e.path().extension() != ".toml") continue;
        const std::string name = e.path().stem().string();
        const test::CliResult r = test::run_cli("study -q --quick '" + e.path().string() + "' -o out", dir);
        ASSERT_EQ(r.exit_code, 0) << name << "\n" << r.output;
        EXPECT_TRUE(fs::exists(dir / "out" / (name + "_quick.h5"))) << name;
        std::ifstream in(dir / "out" / (name + "_quick.csv"));
        int youngs = 0;   // one youngs_modulus row per variant; every quick study has >= 2 variants
        for (std::string line; std::getline(in, line);) youngs += line.find(",uniaxial,youngs_modulus,") != std::string::npos;
        EXPECT_GE(youngs, 2) << name;
        EXPECT_TRUE(fs::exists(dir / "out" / (name + "_quick_uniaxial_youngs_modulus.png"))) << name;
    }
    EXPECT_EQ(test::list_files(dir).find(".partial"), std::string::npos);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace adem
