// `cmake --install`: the program, its scenes, studies and teaching pages land under PREFIX,
// and the installed program runs `verify`, `check` and `study` from there, with no source
// tree (it finds PREFIX/share/asphalt-dem beside PREFIX/bin).
#include "support/cli.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace adem {
namespace {

namespace fs = std::filesystem;

fs::path install_into(const std::string& name)
{
    const fs::path prefix = test::scratch_dir(name) / "prefix";
    const test::CliResult r = test::run_shell(
        test::quoted(ADEM_CMAKE) + " --install " + test::quoted(ADEM_BUILD_DIR) + " --prefix " + test::quoted(prefix), prefix.parent_path());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return prefix;
}

std::string text_of(const fs::path& p)
{
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(Install, ProgramScenesStudiesAndPagesLandUnderThePrefix)
{
    const fs::path prefix = install_into("install_files");
    const fs::path share = prefix / "share" / "asphalt-dem";
    for (const fs::path& f : {prefix / "bin" / "asphalt-dem", share / "verification" / "scenes" / "two_ball_stretch.toml",
                              share / "verification" / "pages" / "README.md", share / "paper" / "scenes" / "dense_graded.toml",
                              share / "paper" / "studies" / "friction.toml", share / "paper" / "theory.md",
                              share / "paper" / "output-format.md", share / "paper" / "slurm" / "study_array.sh",
                              share / "README.md"})
        EXPECT_TRUE(fs::exists(f)) << f;
    const test::CliResult v = test::run_shell(test::quoted(prefix / "bin" / "asphalt-dem") + " --version", prefix);
    EXPECT_EQ(v.exit_code, 0) << v.output;
    EXPECT_EQ(v.output.rfind("asphalt-dem " ADEM_VERSION " (commit ", 0), 0u) << v.output;
}

TEST(Install, TheInstalledProgramVerifiesAndChecksFromItsOwnCopy)
{
    const fs::path prefix = install_into("install_verify");
    const fs::path exe = prefix / "bin" / "asphalt-dem";
    const fs::path share = prefix / "share" / "asphalt-dem";
    const fs::path work = prefix.parent_path() / "work";
    fs::create_directories(work);
    const test::CliResult r =
        test::run_shell(std::string("CI=true ") + test::quoted(exe) + " verify -q --only elastic_two_ball_stretch -o out", work);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // The report links the teaching page of the installed copy, not of the source tree.
    const std::string report = text_of(work / "out" / "report.md");
    EXPECT_NE(report.find("elastic_two_ball_stretch.md"), std::string::npos);
    EXPECT_EQ(report.find(ADEM_SOURCE_DIR), std::string::npos) << "the installed program read the source tree";
    const test::CliResult c =
        test::run_shell(test::quoted(exe) + " check " + test::quoted(share / "verification" / "scenes" / "cantilever.toml"), work);
    EXPECT_EQ(c.exit_code, 0) << c.output;
}

}  // namespace
}  // namespace adem
