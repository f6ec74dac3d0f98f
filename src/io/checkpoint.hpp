// io/checkpoint.hpp -- a whole World in one HDF5 file, and back.
//
// Use: save a prepared specimen once and start many runs from it; restart a run
// from a checkpoint with bitwise the numbers of the uninterrupted run (every double
// is stored as IEEE binary64, every member that influences a later step is stored).
// The file is written as NAME.partial-PID and renamed when complete, so a crash never
// leaves a file that looks complete.
//
// Trust: the first 512 bytes (an HDF5 user block) are text lines
//   asphalt-dem checkpoint / format_version 2 / version V / commit C / payload_bytes N /
//   fnv1a64 H
// with H the FNV-1a 64 checksum of the N bytes after them. A file without this block, of
// another format_version, of another length or checksum is refused (CheckpointError): a
// flipped byte is never restarted with other numbers. The version and commit of the build
// that wrote it are returned in CheckpointInfo; the caller decides (drivers/run.cpp warns).
//
// Layout (format_version 2; every dataset has a "units" attribute; tables are one
// dataset per column, N rows, vectors N x 3, quaternions N x 4 as w, x, y, z):
//   /                 attributes format, format_version, adem_version, adem_commit,
//                     created, scene, seed, note (CheckpointInfo)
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
//                     attributes step, schedule_next, history_file, history_rows,
//                     history_checksum; history_columns (C strings); snapshots/<step>
//                     (the run's snapshots so far, as in NAME.h5). The history itself
//                     is in history_file beside the checkpoint (R rows of C binary64,
//                     appended as recorded), of which the first history_rows rows
//                     have the FNV-1a 64 checksum history_checksum.
// Not in the World, so not in the file: a run's Schedule (engine/schedule.hpp) and
// the scene's output settings; the caller restores those (scene text is kept).
#pragma once
#include "world/world.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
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
        std::string history_file;                     // file name of the rows, beside the checkpoint
        std::int64_t history_rows = 0;                // rows recorded so far
        std::string history_checksum;                 // FNV-1a 64 (hex) of those rows' bytes
    };
    std::optional<RunProgress> progress;
    std::string version{}, commit{};   // of the build that wrote the file (read back; written from core/provenance)
};

// A checkpoint that cannot be written or read; the message names the file and,
// when one is at fault, the dataset.
class CheckpointError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

inline constexpr std::int64_t checkpoint_format_version = 2;

// Writes path.partial-PID, then renames it to path (replacing an older file atomically).
// On failure CheckpointError is thrown, the partial is removed and an older file at
// path, if any, is untouched. `fill_run`, when given, adds to the /run group (its HDF5
// identifier): io/results.cpp copies the run's snapshots there.
void save_checkpoint(const World& w, const std::filesystem::path& path, const CheckpointInfo& info = {},
                     const std::function<void(std::int64_t)>& fill_run = {});

// Reads a file written by save_checkpoint; info, when given, receives its CheckpointInfo.
// A World saved prepared continues with advance() alone: prepare() again would re-detect,
// re-evaluate the laws at zero increment and reset the energy reference, so the run would
// no longer be the uninterrupted one. A World saved unprepared is prepared as usual.
World load_checkpoint(const std::filesystem::path& path, CheckpointInfo* info = nullptr);

}  // namespace adem
