// io/xdmf.hpp -- the XDMF 3 index through which ParaView reads the snapshots
// of NAME.h5 (private to io/).
//
// One temporal collection; per snapshot a spatial collection carrying <Time>
// with two uniform grids over the same points (the ball centres):
//   balls  Polyvertex, one vertex cell per ball (connectivity balls/id);
//          node attributes radius, velocity, spin, force, fixed, id
//   bonds  Polyline of 2 nodes per bond (connectivity bonds/pair);
//          cell attributes force_n, force_s, moment_n, moment_s, sigma_max, tau_max
// An empty set (no balls, no bonds) gets no grid. Heavy data are referenced as
// "NAME.h5:/snapshots/<step>/...", relative to the XDMF file's directory.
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
};

// h5_name: the HDF5 file as the XDMF names it (its final file name).
// Throws std::runtime_error naming the path when it cannot be written.
void write_xdmf(const std::filesystem::path& path, const std::string& h5_name,
                const std::vector<XdmfSnapshot>& snapshots);

}  // namespace adem
