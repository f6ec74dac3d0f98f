// drivers/run.hpp -- run a scene: prepare, step, record history and snapshots, write results.
#pragma once
#include "io/results.hpp"
#include "io/scene.hpp"

#include <filesystem>
#include <functional>

namespace adem {

struct RunOptions {
    std::filesystem::path output_directory;   // overrides scene.output.directory when not empty
    bool progress = false;                    // progress line on stderr (terminal only)
    bool verbose = false;                     // what is built, made and measured, on stdout
    // Scene runs only (not [specimen] scenes, whose tests start from the saved specimen):
    std::int64_t checkpoint_every = 0;        // > 0: save DIR/STEM_checkpoint.h5 every this many steps
    std::filesystem::path restart;            // continue the run saved in this checkpoint
};

struct RunSummary {
    std::filesystem::path h5, csv, xdmf;
    std::int64_t steps = 0;
    double simulated_time = 0.0;   // [s]
    double wall_seconds = 0.0;
    double dt = 0.0;               // [s]
    double dt_estimate = 0.0;      // at the start [s]
};

// Prepares the scene's World (engine/step.hpp: the time step from the scene's rule) and
// sets s.steps from run.duration when the scene gives one. InputError when run.dt_safety
// has no estimate to take a fraction of.
void prepare_scene(Scene& s);
// The steps of a run at time step dt: run.steps, or ceil(run.duration / dt).
std::int64_t steps_of(const Scene& s, double dt);

// Steps a prepared scene from step `first` to its last as `asphalt-dem run` does: the
// [[schedule]] changes due at t^{k-1} (engine/schedule.hpp), then step k; after_step(k)
// after each.
void step_scene(Scene& s, std::int64_t first, const std::function<void(std::int64_t)>& after_step);
// Whether step k gives a history row: every output.history_every steps, and the last.
bool records_history(const Scene& s, std::int64_t k);

// The history columns of a scene, and one row of them for the world now.
std::vector<HistoryColumn> history_columns(const Scene& s);
std::vector<double> history_row(const Scene& s, const World& w);

// Throws InputError (bad scene), InstabilityError (the run went unstable; nothing is
// left on disk that looks complete) or std::runtime_error (I/O).
//
// Checkpoints and restart: with checkpoint_every = N the run saves the World, the
// schedule's position and its snapshots so far to DIR/STEM_checkpoint.h5 after every
// N-th step (not after the last; each save replaces the one before, atomically); the
// history rows go to DIR/STEM_checkpoint.history as they are recorded, and the checkpoint
// names how many there were and their checksum. A run started with restart = that file
// continues from its step with advance() alone (io/checkpoint.hpp), so its history, its
// snapshots, its breakages and its final state are bitwise those of the run that was
// never stopped. The scene may differ from the checkpoint's only after it (run.steps,
// run.duration, output.history_every, output.snapshot_every, [[schedule]] entries not yet
// applied; recorded in /provenance restart_scene_changes), else InputError naming the
// key; an unreadable or damaged checkpoint is an InputError too. A checkpoint of another
// build is continued with a warning on stderr. The run holds DIR/STEM.lock
// (io/output_files.hpp) while it writes.
RunSummary run_scene(Scene& s, const RunOptions& options);

// DIR/STEM_checkpoint.h5 of a scene run.
std::filesystem::path checkpoint_path(const Scene& s, const RunOptions& options);

}  // namespace adem
