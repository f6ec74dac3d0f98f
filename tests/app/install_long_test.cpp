// `asphalt-dem paper --quick` from an installed copy (`cmake --install`), away from the
// source tree: every study of PREFIX/share/asphalt-dem/paper/studies runs and figures.md
// lists the figures (about 2 min here).
#include "support/cli.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace adem {
namespace {

namespace fs = std::filesystem;

TEST(InstallLong, TheInstalledProgramMakesThePaperFigures)
{
    const fs::path root = test::scratch_dir("install_paper");
    const fs::path prefix = root / "prefix";
    const test::CliResult i =
        test::run_shell(test::quoted(ADEM_CMAKE) + " --install " + test::quoted(ADEM_BUILD_DIR) + " --prefix " + test::quoted(prefix), root);
    ASSERT_EQ(i.exit_code, 0) << i.output;
    const test::CliResult r =
        test::run_shell(std::string("CI=true ") + test::quoted(prefix / "bin" / "asphalt-dem") + " paper -q --quick -o out", root);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(fs::exists(root / "out" / "figures.md"));
    EXPECT_TRUE(fs::exists(root / "out" / "stress_strain_speeds.png"));
    EXPECT_EQ(r.output.find(ADEM_SOURCE_DIR), std::string::npos) << "the installed program read the source tree";
}

}  // namespace
}  // namespace adem
