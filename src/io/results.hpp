// io/results.hpp -- what a run writes: a time history, snapshots of particle and
// bond state, the breakage log, the scene text and provenance.
//
// Files (paper/output-format.md): NAME.h5 (everything), NAME.csv (the history), NAME.xdmf
// (ParaView reads the snapshots through it). Each is written as NAME.ext.partial-PID
// (io/output_files.hpp) and renamed when complete, NAME.h5 last: an earlier complete
// NAME.ext stays until then, and a crash never leaves a file that looks complete.
// HDF5 layout:
//   /scene                       string attribute: the scene file text
//   /provenance                  attributes: version, build, seed, scene_path, created, run_id,
//                                csv_checksum (FNV-1a 64 of the NAME.csv written with it)
//   /history/<column>            1-D double datasets, attribute "units"
//   /snapshots/<step>/           attributes: step, time [s]
//       balls/position (N x 3) [m], velocity (N x 3) [m/s], spin (N x 3) [rad/s],
//       orientation (N x 4, w x y z), radius (N) [m], force (N x 3) [N], fixed (N, 0/1),
//       id (N, 0..N-1: the XDMF vertex connectivity)
//       bonds/pair (M x 2, ball ids), force_n (M) [N], force_s (M x 3) [N],
//       moment_n (M) [N m], moment_s (M x 3) [N m], sigma_max (M) [Pa], tau_max (M) [Pa]
//       contacts/pair (C x 2), force_n (C) [N], force_s (C x 3) [N]: the ball-ball contacts
//           that touch (the contact force network)
//       walls/name (W), kind (W: 0 plane, 1 cylinder), point, direction (W x 3), radius (W) [m],
//           velocity (W x 3) [m/s], force (W x 3) [N]; the surface drawn for ParaView:
//           vertices (P x 3) [m], quads (Q x 4), quad_wall (Q), quad_force (Q x 3) [N],
//           quad_velocity (Q x 3) [m/s]
//       broken/: the breakage log up to this step, as /breakages, with id (0..K-1: the
//           XDMF vertex connectivity)
//   /breakages/step, time, a, b, point (K x 3), mode (0 none,1 tension,2 shear,3 both),
//       sigma_max, tau_max
// Types: doubles IEEE f64 LE; ids, pair, fixed i32; step i64; mode u8. Every dataset
// with a unit carries a "units" string attribute. Strings are variable-length UTF-8.
// /snapshots and /history keep link creation order (column order of the CSV).
// /provenance gets version, build and created (UTC) when the caller does not give them.
// The XDMF layout is described in io/xdmf.hpp.
#pragma once
#include "io/checkpoint.hpp"
#include "io/history.hpp"
#include "world/world.hpp"

#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace adem {

struct Snapshot {
    std::int64_t step = 0;
    double time = 0.0;                        // [s]
    std::vector<Vec3> position, velocity, spin, force;
    std::vector<Quat> orientation;
    std::vector<double> radius;
    std::vector<int> fixed;
    std::vector<std::pair<BallId, BallId>> bond_pair;
    std::vector<double> bond_force_n, bond_moment_n, bond_sigma_max, bond_tau_max;
    std::vector<Vec3> bond_force_s, bond_moment_s;
    // The ball-ball contacts that touch (U_n > 0), every contact law.
    std::vector<std::pair<BallId, BallId>> contact_pair;
    std::vector<double> contact_force_n;      // on a, compression positive [N]
    std::vector<Vec3> contact_force_s;        // on a, in the contact plane [N]
    // The walls, and a surface of quadrilaterals drawing each (wall_surface()).
    std::vector<std::string> wall_name;
    std::vector<int> wall_kind;               // 0 plane, 1 cylinder
    std::vector<Vec3> wall_point, wall_direction, wall_velocity, wall_force;   // [m], [-], [m/s], [N]
    std::vector<double> wall_radius;          // [m]
    std::vector<Vec3> wall_vertex;            // [m]
    std::vector<std::array<int, 4>> wall_quad;   // vertex rows, counter-clockwise seen from the balls
    std::vector<int> quad_wall;               // the wall of each quad
    std::vector<Breakage> broken;             // the breakage log up to this step
};

// The surface ParaView draws for wall w of a world holding these ball centres and radii:
// a plane is the rectangle of the plane covering every ball's shadow on it (5 % margin), a
// cylinder the tube over the balls' axial extent in `segments` facets. Appends vertices and
// quads to the snapshot's wall surface; nothing when there are no balls.
void add_wall_surface(Snapshot& s, int wall, const Wall& w, const std::vector<Vec3>& centres,
                      const std::vector<double>& radii, int segments = 48);

// Takes a snapshot of the world now; velocities and spins are the synchronous v^n
// (the stored half-step values before prepare()).
Snapshot snapshot_of(const World& w);

// Writes NAME.h5.partial-PID while the run goes on (snapshots as they come; the history
// streamed to NAME.csv.partial-PID and to a binary file of rows, so a long run holds none of
// it in memory); finish() writes the history and the breakages into the HDF5 file and the
// XDMF, then renames NAME.csv, NAME.xdmf and NAME.h5, in that order, over their final names.
// Destroying an unfinished writer removes its partial files; earlier complete files of the
// same name are untouched until the renames. NAME must be one path component inside `dir`
// (else InputError); the constructor creates `dir` if missing. Failures throw
// std::runtime_error (h5::Hdf5Error for the library) naming the path; a non-finite value in
// a snapshot or a history row is an InstabilityError naming the step and the item; a
// malformed snapshot or history (sizes, names) is an InvariantError.
class ResultWriter {
public:
    ResultWriter(const std::filesystem::path& dir, const std::string& name, const std::string& scene_text,
                 const std::map<std::string, std::string>& provenance);
    ~ResultWriter();
    ResultWriter(const ResultWriter&) = delete;
    ResultWriter& operator=(const ResultWriter&) = delete;

    void add_snapshot(const Snapshot& s);
    // The history, row by row: the columns once, then one row per record.
    void begin_history(const std::vector<HistoryColumn>& columns);
    void add_history_row(const std::vector<double>& row);
    void finish(const std::vector<Breakage>& breakages);

    // A run with checkpoints (before begin_history): the history rows go to `rows_file`
    // (binary64, appended as recorded), which is kept, since the checkpoints name it.
    void keep_history_in(const std::filesystem::path& rows_file);
    // Saves a checkpoint of `w` (io/checkpoint.hpp); info.progress gets the history so far
    // (file, rows, checksum) and /run/snapshots a copy of every snapshot written.
    void save_checkpoint(const World& w, const std::filesystem::path& path, CheckpointInfo info);
    // Continues a run from a checkpoint (after keep_history_in, before begin_history): the
    // checkpoint's snapshots are copied in, and begin_history() keeps the first
    // progress.history_rows rows of the kept file, rewriting the CSV from them. InputError
    // when those rows do not match the checksum the checkpoint saved with them.
    void resume(const std::filesystem::path& checkpoint, const CheckpointInfo::RunProgress& progress);
    // The same with the whole history at once (begin_history, add_history_row, finish).
    void finish(const History& history, const std::vector<Breakage>& breakages);

    std::filesystem::path h5_path() const;
    std::filesystem::path csv_path() const;
    std::filesystem::path xdmf_path() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace adem
