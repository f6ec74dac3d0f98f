// io/xdmf.hpp -- the XDMF 3 index through which ParaView reads the snapshots
// of NAME.h5 (private to io/).
//
// One temporal collection; per snapshot a spatial collection carrying <Time>
// with up to five uniform grids:
//   balls     Polyvertex over the ball centres, one vertex cell per ball (connectivity
//             balls/id); node attributes radius, velocity, spin, force, fixed, id
//   bonds     Polyline of 2 nodes per intact bond over the ball centres (bonds/pair);
//             cell attributes force_n, force_s, moment_n, moment_s, sigma_max, tau_max
//   contacts  Polyline of 2 nodes per touching ball-ball contact (contacts/pair): the
//             contact force network; cell attributes force_n, force_s
//   walls     Quadrilateral cells over walls/vertices (walls/quads); cell attributes
//             wall (quad_wall), force (quad_force), velocity (quad_velocity)
//   broken    Polyvertex at the contact points of the bonds broken by this step
//             (broken/id, broken/point); node attributes mode, step, time, sigma_max, tau_max
// An empty set gets no grid. Heavy data are referenced as "NAME.h5:/snapshots/<step>/...",
// relative to the XDMF file's directory. (Not XDMF HyperSlabs into /breakages: ParaView
// 5.11's Xdmf3 reader reads no points through one.)
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace adem {

struct XdmfSnapshot {
    std::int64_t step = 0;
    double time = 0.0;         // [s]
    std::size_t balls = 0;     // N
    std::size_t bonds = 0;     // M
    std::size_t contacts = 0;        // C, touching ball-ball contacts
    std::size_t wall_vertices = 0;   // P
    std::size_t wall_quads = 0;      // Q
    std::size_t breakages = 0;       // bonds broken by this step
};

// h5_name: the HDF5 file as the XDMF names it (its final file name).
// Throws std::runtime_error naming the path when it cannot be written.
void write_xdmf(const std::filesystem::path& path, const std::string& h5_name,
                const std::vector<XdmfSnapshot>& snapshots);

}  // namespace adem
