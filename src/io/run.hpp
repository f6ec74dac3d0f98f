// io/run.hpp -- run a scene: prepare, step, record history and snapshots, write results.
#pragma once
#include "io/results.hpp"
#include "io/scene.hpp"

#include <filesystem>
#include <functional>

namespace adem {

struct RunOptions {
    std::filesystem::path output_directory;   // overrides scene.output.directory when not empty
    bool progress = false;                    // progress line on stderr (terminal only)
    bool verbose = false;                     // [specimen] scenes: what is made and measured, on stdout
};

struct RunSummary {
    std::filesystem::path h5, csv, xdmf;
    std::int64_t steps = 0;
    double simulated_time = 0.0;   // [s]
    double wall_seconds = 0.0;
    double dt = 0.0;               // [s]
    double dt_estimate = 0.0;      // at the start [s]
};

// The history columns of a scene, and one row of them for the world now.
std::vector<HistoryColumn> history_columns(const Scene& s);
std::vector<double> history_row(const Scene& s, const World& w);

// Throws InputError (bad scene), InstabilityError (the run went unstable; nothing is
// left on disk that looks complete) or std::runtime_error (I/O).
RunSummary run_scene(Scene& s, const RunOptions& options);

}  // namespace adem
