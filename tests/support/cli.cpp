#include "support/cli.hpp"

#include "io/history.hpp"

#include <array>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <cstdio>
#include <cstdlib>
#include <vector>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace adem::test {

CliResult run_cli(const std::string& args, const std::filesystem::path& dir)
{
    return run_shell("CI=true '" ADEM_CLI "' " + args, dir);
}

CliResult run_shell(const std::string& command, const std::filesystem::path& dir)
{
    const std::string cmd = "cd '" + dir.string() + "' && " + command + " 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) throw std::runtime_error("popen failed: " + cmd);
    CliResult r;
    std::array<char, 4096> buf;
    std::size_t n;
    while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
    const int status = pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

namespace {

// The scratch directories this test program made; removed when it ends with every test
// passed (kept for inspection after a failure, or with ADEM_KEEP_SCRATCH set).
std::vector<std::filesystem::path>& scratch_dirs()
{
    static std::vector<std::filesystem::path> dirs;
    return dirs;
}

void remove_scratch_dirs()
{
    const ::testing::UnitTest* t = ::testing::UnitTest::GetInstance();
    const bool keep = std::getenv("ADEM_KEEP_SCRATCH") != nullptr || !t->Passed();
    for (const auto& dir : scratch_dirs()) {
        std::error_code ec;
        if (keep) std::fprintf(stderr, "scratch directory kept: %s\n", dir.c_str());
        else std::filesystem::remove_all(dir, ec);
    }
}

}  // namespace

std::filesystem::path scratch_dir(const std::string& name)
{
    const auto dir = std::filesystem::temp_directory_path() / ("adem_test_" + name + "_" + std::to_string(getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    if (scratch_dirs().empty()) std::atexit(remove_scratch_dirs);
    scratch_dirs().push_back(dir);
    return dir;
}

std::string quoted(const std::filesystem::path& p)
{
    std::string s = "'";   // built up: GCC 12 warns (-Wrestrict, a false alarm) on "'" + std::string&&
    s += p.string();
    s += '\'';
    return s;
}

std::filesystem::path source_path(const std::string& relative) { return std::filesystem::path(ADEM_SOURCE_DIR) / relative; }

Columns read_history(const std::filesystem::path& csv)
{
    const History h = read_history_csv(csv);
    Columns out;
    for (const HistoryColumn& c : h.columns) out[c.name] = h.values(c.name);
    return out;
}

Columns run_shipped_scene(const std::string& name)
{
    const auto dir = scratch_dir("scene_" + name);
    const auto scene = source_path("verification/scenes/" + name + ".toml");
    const CliResult r = run_cli("run -q '" + scene.string() + "' -o out", dir);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    for (const char* ext : {".h5", ".csv", ".xdmf"})
        EXPECT_TRUE(std::filesystem::exists(dir / "out" / (name + ext))) << name << ext << "\n" << list_files(dir);
    EXPECT_EQ(list_files(dir).find(".partial"), std::string::npos);
    return read_history(dir / "out" / (name + ".csv"));
}

std::string list_files(const std::filesystem::path& dir)
{
    std::string out;
    if (!std::filesystem::exists(dir)) return out;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
        if (e.is_regular_file()) out += std::filesystem::relative(e.path(), dir).string() + "\n";
    return out;
}

}  // namespace adem::test
