#include "support/cli.hpp"

#include <array>
#include <cstdio>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace adem::test {

CliResult run_cli(const std::string& args, const std::filesystem::path& dir)
{
    const std::string cmd = "cd '" + dir.string() + "' && CI=true '" ADEM_CLI "' " + args + " 2>&1";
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

std::filesystem::path scratch_dir(const std::string& name)
{
    const auto dir = std::filesystem::temp_directory_path() / ("adem_test_" + name + "_" + std::to_string(getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

std::filesystem::path source_path(const std::string& relative) { return std::filesystem::path(ADEM_SOURCE_DIR) / relative; }

std::string list_files(const std::filesystem::path& dir)
{
    std::string out;
    if (!std::filesystem::exists(dir)) return out;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
        if (e.is_regular_file()) out += std::filesystem::relative(e.path(), dir).string() + "\n";
    return out;
}

}  // namespace adem::test
