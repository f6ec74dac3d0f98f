// support/cli.hpp -- run the asphalt-dem program as a user would, in a scratch directory.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace adem::test {

struct CliResult {
    int exit_code = -1;
    std::string output;   // stdout and stderr together
};

// Runs `asphalt-dem ARGS` with the working directory `dir`; CI=true keeps it quiet.
CliResult run_cli(const std::string& args, const std::filesystem::path& dir);

// Runs a shell command line with the working directory `dir` (stdout and stderr together).
CliResult run_shell(const std::string& command, const std::filesystem::path& dir);

// A fresh empty directory under the system temp dir, unique to this test; removed when the
// test program ends with every test passed (kept after a failure, or with ADEM_KEEP_SCRATCH).
std::filesystem::path scratch_dir(const std::string& name);

// The path in single quotes, for a shell command line.
std::string quoted(const std::filesystem::path& p);

// Path of a shipped file, e.g. source_path("verification/scenes/cantilever.toml").
std::filesystem::path source_path(const std::string& relative);

// A history CSV (header "name [unit]," per column) as columns keyed by name.
using Columns = std::map<std::string, std::vector<double>>;
Columns read_history(const std::filesystem::path& csv);

// Runs verification/scenes/NAME.toml through `asphalt-dem run -q` in a fresh scratch
// directory; checks the exit code and that NAME.h5, .csv and .xdmf were written and
// no .partial is left; returns the history.
Columns run_shipped_scene(const std::string& name);

// Every regular file below dir, as paths relative to it.
std::string list_files(const std::filesystem::path& dir);

}  // namespace adem::test
