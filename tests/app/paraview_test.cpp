// What ParaView is given, end to end through `asphalt-dem run`: the grids of each snapshot
// in NAME.xdmf (balls, bonds, the contact force network, the walls, the broken bonds) follow
// what happened in the run. The layout itself is checked dataset by dataset in
// tests/io/results_test.cpp (OutputXdmf).
#include "support/cli.hpp"

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <gtest/gtest.h>

#include <map>
#include <string>

namespace adem {
namespace {

namespace fs = std::filesystem;
namespace pt = boost::property_tree;

// Per snapshot step: grid name -> NumberOfElements of its topology.
std::map<long, std::map<std::string, std::size_t>> grids_of(const fs::path& xdmf)
{
    pt::ptree doc;
    pt::read_xml(xdmf.string(), doc);
    std::map<long, std::map<std::string, std::size_t>> out;
    for (const auto& [tag, step] : doc.get_child("Xdmf.Domain.Grid")) {
        if (tag != "Grid") continue;
        const long k = std::stol(step.get<std::string>("<xmlattr>.Name").substr(5));   // "step N"
        auto& grids = out[k];
        for (const auto& [t, g] : step)
            if (t == "Grid")
                grids[g.get<std::string>("<xmlattr>.Name")] = g.get<std::size_t>("Topology.<xmlattr>.NumberOfElements");
    }
    return out;
}

// A shipped scene run with `--set output.snapshot_every=EVERY` (0: as shipped) in a fresh
// scratch directory: the grids of its XDMF and its history.
struct Drawn {
    std::map<long, std::map<std::string, std::size_t>> grids;
    test::Columns history;
};

Drawn run_drawn(const std::string& name, int every)
{
    const fs::path dir = test::scratch_dir("paraview_" + name);
    const fs::path scene = test::source_path("verification/scenes/" + name + ".toml");
    const std::string set = every > 0 ? " --set output.snapshot_every=" + std::to_string(every) : "";
    const test::CliResult r = test::run_cli("run -q " + test::quoted(scene) + " -o out" + set, dir);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    if (r.exit_code != 0) return {};
    return {grids_of(dir / "out" / (name + ".xdmf")), test::read_history(dir / "out" / (name + ".csv"))};
}

std::size_t elements(const std::map<std::string, std::size_t>& grids, const std::string& name)
{
    return grids.count(name) ? grids.at(name) : 0u;   // an empty set gets no grid
}

// The history row of each step.
std::map<long, std::size_t> rows_by_step(const test::Columns& h)
{
    std::map<long, std::size_t> out;
    for (std::size_t k = 0; k < h.at("step").size(); ++k) out[static_cast<long>(h.at("step")[k])] = k;
    return out;
}

// two_ball_break (theory.md §3, C3.6): the bond breaks just after step 2000 of 2500. Each
// snapshot (every 500 steps) draws the bond while the history counts it intact and the
// broken bond once the history counts it broken; the balls are apart from the start (the
// stretch), so no contact is drawn.
TEST(ParaView, BrokenBondIsDrawnFromTheSnapshotAfterItBroke)
{
    const auto [grids, h] = run_drawn("two_ball_break", 500);
    ASSERT_FALSE(h.empty());
    const auto row = rows_by_step(h);
    ASSERT_EQ(grids.size(), 6u);   // steps 0, 500, ..., 2500
    for (const auto& [step, g] : grids) {
        ASSERT_TRUE(row.count(step)) << step;   // history every 10 steps
        EXPECT_EQ(elements(g, "balls"), 2u);
        EXPECT_EQ(elements(g, "bonds"), static_cast<std::size_t>(h.at("bonds_intact")[row.at(step)])) << step;
        EXPECT_EQ(elements(g, "broken"), static_cast<std::size_t>(h.at("bonds_broken")[row.at(step)])) << step;
        EXPECT_EQ(elements(g, "contacts"), 0u) << step;
        EXPECT_EQ(elements(g, "walls"), 0u) << step;
    }
    EXPECT_EQ(elements(grids.at(0), "bonds"), 1u);      // both states are seen
    EXPECT_EQ(elements(grids.at(2500), "broken"), 1u);
}

// wall_impact: one ball falls on a platen and bounces. Every snapshot draws the platen as
// one quadrilateral; the contact network stays empty (a ball-wall contact is in the wall's
// force, not the ball-ball network).
TEST(ParaView, PlatenIsDrawnInEverySnapshot)
{
    const auto grids = run_drawn("wall_impact", 0).grids;
    ASSERT_GE(grids.size(), 2u);
    for (const auto& [step, g] : grids) {
        EXPECT_EQ(elements(g, "walls"), 1u) << step;
        EXPECT_EQ(elements(g, "contacts"), 0u) << step;
    }
}

// normal_impact: two balls meet head on (steps 736 to 812 of 2000 touch). Each snapshot
// (every 4 steps) draws the contact exactly when the history counts it active.
TEST(ParaView, ContactOfAnImpactIsDrawnWhileTheBallsTouch)
{
    const auto [grids, h] = run_drawn("normal_impact", 4);
    ASSERT_FALSE(h.empty());
    const auto row = rows_by_step(h);
    std::size_t touching = 0, apart = 0;
    for (const auto& [step, g] : grids) {
        ASSERT_TRUE(row.count(step)) << step;   // history every step
        const std::size_t drawn = elements(g, "contacts");
        EXPECT_EQ(drawn, static_cast<std::size_t>(h.at("contacts_active")[row.at(step)])) << "step " << step;
        (drawn ? touching : apart) += 1;
    }
    EXPECT_GT(touching, 10u);   // the impact is seen, and the approach and the rebound
    EXPECT_GT(apart, 10u);
}

// ParaView itself (pvbatch with its Xdmf3 reader, tests/io/paraview_read_check.py) reads
// every grid of two_ball_break with its points: the bond at the first snapshot, the broken
// bond at the last. Skipped where ParaView is not installed (the CI image has none).
TEST(ParaView, PvbatchReadsEveryGrid)
{
    if (!fs::exists("/usr/bin/pvbatch")) GTEST_SKIP() << "no /usr/bin/pvbatch (apt-get install paraview python3-paraview)";
    const fs::path dir = test::scratch_dir("paraview_pvbatch");
    const fs::path scene = test::source_path("verification/scenes/two_ball_break.toml");
    const test::CliResult r = test::run_cli("run -q " + test::quoted(scene) + " -o out --set output.snapshot_every=500", dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    fs::create_directory(dir / "mpi");   // pvbatch's Open MPI leaves its session files in TMPDIR: here, removed with dir
    const std::string cmd = "TMPDIR=" + test::quoted(fs::absolute(dir / "mpi")) + " PATH=/usr/bin:$PATH pvbatch " + test::quoted(test::source_path("tests/io/paraview_read_check.py")) +
                            " " + test::quoted(fs::absolute(dir / "out" / "two_ball_break.xdmf")) +
                            " balls=2@0 bonds=1@0 broken=0@0 bonds=0@5 broken=1@5";
    const test::CliResult pv = test::run_shell(cmd, dir);
    EXPECT_EQ(pv.exit_code, 0) << pv.output;
}

}  // namespace
}  // namespace adem
