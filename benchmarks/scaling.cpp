// benchmarks/scaling.cpp -- how the engine scales with the number of balls and threads:
// the bonded block of scene B1 (bonded_block.hpp) from 1e3 to 1e6 balls.
//
//   scaling [--sizes 1e3,1e4,1e5,1e6] [--threads 1,2] [--work 2e7] [--csv FILE] [--png FILE]
//
// For each size and thread count it builds the block (timed: lattice, bonds, neighbour list,
// first loads), measures the memory the world holds (resident set growth over the build,
// per ball) and times steps until `work` particle-steps are done (at least 20 steps), then
// prints one line:
//
//   scaling balls=N bonds=M threads=T setup_s=... bytes_per_ball=... steps=S us_per_particle_step=...
//
// and checks the physics on the way: the reaction on the fixed layer is compressive and the
// thread counts of one size end in the same bits (state hash). --csv writes the lines as a
// table, --png the log-log figure of benchmarks/README.md. Exit 1 when a check fails.
#include "bonded_block.hpp"
#include "io/plots.hpp"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

using namespace adem;

namespace {

using Clock = std::chrono::steady_clock;

// Resident set size of this process [bytes] (Linux /proc/self/statm, in pages).
double resident_bytes()
{
    std::ifstream in("/proc/self/statm");
    double pages_total = 0.0, pages_resident = 0.0;
    in >> pages_total >> pages_resident;
    return pages_resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}

// FNV-1a over the positions and velocities: equal hashes <=> same bits.
std::uint64_t state_hash(const World& w)
{
    std::uint64_t h = 1469598103934665603ull;
    const auto add = [&](double x) {
        unsigned char b[sizeof x];
        std::memcpy(b, &x, sizeof x);
        for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
    };
    for (const Ball& b : w.balls)
        for (int k = 0; k < 3; ++k) add(b.position[k]), add(b.velocity[k]);
    return h;
}

// The cube side [radii] whose HCP packing holds about n balls: B1's 40 radii hold 9867, and
// the count grows as the volume.
double side_for(double n) { return 40.0 * std::cbrt(n / 9867.0); }

struct Row {
    std::size_t balls = 0, bonds = 0;
    int threads = 1, steps = 0;
    double setup_s = 0.0, bytes_per_ball = 0.0, us_per_particle_step = 0.0;
    double reaction = 0.0;        // on the fixed layer, compression positive [N]
    std::uint64_t hash = 0;
};

Row measure(double n, int threads, double work)
{
    Row row;
    row.threads = threads;
    const double rss0 = resident_bytes();
    const auto t0 = Clock::now();
    bench::BondedBlock s = bench::make_bonded_block(side_for(n), threads);
    row.setup_s = std::chrono::duration<double>(Clock::now() - t0).count();
    World& w = s.w;
    row.balls = w.balls.size();
    row.bonds = w.bonds.size();
    row.bytes_per_ball = (resident_bytes() - rss0) / static_cast<double>(row.balls);
    row.steps = std::max(20, static_cast<int>(work / static_cast<double>(row.balls)));
    const auto t1 = Clock::now();
    for (int k = 0; k < row.steps; ++k) advance(w);
    const double spent = std::chrono::duration<double>(Clock::now() - t1).count();
    row.us_per_particle_step = 1e6 * spent / (static_cast<double>(row.balls) * row.steps);
    for (BallId i : s.bottom) row.reaction -= w.force[i].z();
    row.hash = state_hash(w);
    return row;
}

std::vector<double> parse_list(const std::string& text)
{
    std::vector<double> out;
    std::stringstream in(text);
    for (std::string item; std::getline(in, item, ',');) out.push_back(std::stod(item));
    return out;
}

}  // namespace

int main(int argc, char** argv)
{
    std::vector<double> sizes{1e3, 1e4, 1e5, 1e6}, threads{1, 2};
    double work = 2e7;
    std::string csv, png;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--sizes" && i + 1 < argc) sizes = parse_list(argv[++i]);
        else if (arg == "--threads" && i + 1 < argc) threads = parse_list(argv[++i]);
        else if (arg == "--work" && i + 1 < argc) work = std::stod(argv[++i]);
        else if (arg == "--csv" && i + 1 < argc) csv = argv[++i];
        else if (arg == "--png" && i + 1 < argc) png = argv[++i];
        else {
            std::fprintf(stderr, "usage: scaling [--sizes 1e3,1e4,1e5,1e6] [--threads 1,2] [--work 2e7] "
                                 "[--csv FILE] [--png FILE]\n");
            return 2;
        }
    }
    const std::string load_at_start = [] {   // the one-minute load average: threads compete with it
        std::ifstream in("/proc/loadavg");
        std::string one;
        in >> one;
        return one.empty() ? std::string("unknown") : one;
    }();
    bool ok = true;
    std::vector<Row> rows;
    for (double n : sizes) {
        for (std::size_t k = 0; k < threads.size(); ++k) {
            const Row r = measure(n, static_cast<int>(threads[k]), work);
            std::printf("scaling balls=%zu bonds=%zu threads=%d setup_s=%.3f bytes_per_ball=%.0f steps=%d "
                        "us_per_particle_step=%.4f\n",
                        r.balls, r.bonds, r.threads, r.setup_s, r.bytes_per_ball, r.steps, r.us_per_particle_step);
            std::fflush(stdout);
            if (!(r.reaction > 0.0)) {
                std::printf("CHECK FAILED: the fixed layer carries no compression (%.3g N)\n", r.reaction);
                ok = false;
            }
            if (k > 0 && r.hash != rows[rows.size() - k].hash) {
                std::printf("CHECK FAILED: threads=%d differs from threads=%d in its bits\n", r.threads,
                            rows[rows.size() - k].threads);
                ok = false;
            }
            rows.push_back(r);
        }
    }
    if (!csv.empty()) {
        std::ofstream out(csv);
        out << "balls,bonds,threads,setup_s,bytes_per_ball,steps,us_per_particle_step\n";
        for (const Row& r : rows)
            out << r.balls << ',' << r.bonds << ',' << r.threads << ',' << r.setup_s << ',' << r.bytes_per_ball << ','
                << r.steps << ',' << r.us_per_particle_step << '\n';
    }
    if (!png.empty()) {
        PlotSpec p;
        p.title = "Scaling of the bonded block (scene B1) with its size";
        p.x_label = "balls [-]";
        p.y_label = "time per particle-step [us], memory [kB/ball], set-up [s]";
        p.log_x = p.log_y = true;
        p.note = "load average " + load_at_start + " at the start, " + std::to_string(std::thread::hardware_concurrency())
                 + " hardware threads (threads wait for each other when the load takes a core)";
        for (double t : threads) {
            PlotSeries time{"time per particle-step, " + std::to_string(static_cast<int>(t)) + " thread(s) [us]", {},
                            "linespoints pt 7"};
            for (const Row& r : rows)
                if (r.threads == static_cast<int>(t)) time.points.emplace_back(r.balls, r.us_per_particle_step);
            p.series.push_back(time);
        }
        PlotSeries memory{"memory per ball [kB]", {}, "linespoints pt 5"}, setup{"set-up [s]", {}, "linespoints pt 9"};
        for (const Row& r : rows)
            if (r.threads == static_cast<int>(threads[0])) {
                if (r.bytes_per_ball > 0.0) memory.points.emplace_back(r.balls, r.bytes_per_ball / 1e3);
                setup.points.emplace_back(r.balls, r.setup_s);
            }
        p.series.push_back(memory);
        p.series.push_back(setup);
        if (!plot_lines(png, p)) std::printf("no figure %s: nothing measured\n", png.c_str());
    }
    std::printf("%s\n", ok ? "all checks passed" : "CHECK FAILED");
    return ok ? 0 : 1;
}
