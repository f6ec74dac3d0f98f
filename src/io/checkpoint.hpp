// io/checkpoint.hpp -- a whole World in one HDF5 file, and back.
//
// Use: save a prepared specimen once and start many runs from it; restart a run
// from a checkpoint with bitwise the numbers of the uninterrupted run (every double
// is stored as IEEE binary64, every member that influences a later step is stored).
// The file is written as NAME.partial and renamed when complete, so a crash never
// leaves a file that looks complete.
//
// Layout (format_version 1; every dataset has a "units" attribute; tables are one
// dataset per column, N rows, vectors N x 3, quaternions N x 4 as w, x, y, z):
//   /                 attributes format, format_version, adem_version, created,
//                     scene, seed, note (CheckpointInfo)
//   /world            time, step, prepared, ball_ball_law (0 none, 1 linear,
//                     2 burgers), ball_wall_law (scalars)
//   /settings         the Settings fields (scalars; gravity 3)
//   /energy           the energy ledger (scalars)
//   /burgers_contact  BurgersContactSpec of new Burger's contacts (scalars)
//   /materials        table: name, density, contact_modulus, stiffness_ratio, friction
//   /balls            table: position, velocity, spin, orientation, radius, mass, ...
//   /walls            table: name, kind, point, direction, radius, velocity, k_n, ...
//   /clumps           table (when World has clumps): pebbles and body_offsets ragged
//                     (flattened, with pebbles_count / body_offsets_count per clump),
//                     position, velocity, angular_momentum, spin, orientation, ...
//   /loads            force, moment, net_force, net_moment (N x 3, or 0 x 3 unprepared),
//                     clump_force, clump_moment, clump_net_force, clump_net_moment
//   /detection        needs_detection, skin, detections, positions_at_detection,
//                     wall_points_at_detection
//   /contacts, /burgers_contacts, /wall_contacts, /bonds, /burgers_bonds
//                     pair tables: a, b (or wall, ball), params/<field>, state/<field>
//   /breakages        table: step, time, a, b, point, mode, sigma_max, tau_max
//   /run              (a checkpoint of `asphalt-dem run`, CheckpointInfo::progress only)
//                     attributes step, schedule_next; history (R x C doubles),
//                     history_columns (C strings): the history recorded so far
// Not in the World, so not in the file: a run's Schedule (engine/schedule.hpp) and
// the scene's output settings; the caller restores those (scene text is kept).
#pragma once
#include "world/world.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace adem {

// What the file says about where the World came from.
struct CheckpointInfo {
    std::string scene;        // the scene text the World was built from (may be empty)
    std::uint64_t seed = 0;   // random seed used to build it
    std::string note;         // free text

    // Where a scene run (drivers/run.hpp) stood, so that it continues as if never stopped.
    struct RunProgress {
        std::int64_t step = 0;                        // steps of the run taken
        std::size_t schedule_next = 0;                // Schedule::next (engine/schedule.hpp)
        std::vector<std::string> history_columns;     // names, as drivers/run.hpp history_columns()
        std::vector<std::vector<double>> history;     // the rows recorded so far
    };
    std::optional<RunProgress> progress;
};

// A checkpoint that cannot be written or read; the message names the file and,
// when one is at fault, the dataset.
class CheckpointError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

inline constexpr std::int64_t checkpoint_format_version = 1;

// Writes path.partial, then renames it to path (replacing an older file atomically).
// On failure CheckpointError is thrown, path.partial is removed and an older file at
// path, if any, is untouched.
void save_checkpoint(const World& w, const std::filesystem::path& path, const CheckpointInfo& info = {});

// Reads a file written by save_checkpoint; info, when given, receives its CheckpointInfo.
// A World saved prepared continues with advance() alone: prepare() again would re-detect,
// re-evaluate the laws at zero increment and reset the energy reference, so the run would
// no longer be the uninterrupted one. A World saved unprepared is prepared as usual.
World load_checkpoint(const std::filesystem::path& path, CheckpointInfo* info = nullptr);

}  // namespace adem
