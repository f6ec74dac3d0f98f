#include "specimen/packing.hpp"

#include "core/progress.hpp"
#include "core/random.hpp"

#include "detect/neighbour_list.hpp"
#include "engine/changes.hpp"
#include "engine/step.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <gsl/gsl_rng.h>
#include <memory>
#include <numbers>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace adem {

namespace {



double mould_volume(const PackingSpec& s)
{
    return std::numbers::pi / 4.0 * s.mould_diameter_m * s.mould_diameter_m * s.mould_height_m;
}

// Uniform random centres, largest ball first, no two overlapping, each ball inside the
// mould and between the platens; cell edge = largest diameter, so a ball's overlaps
// are all in its 27 cells.
std::vector<Vec3> place(const std::vector<double>& radius, const PackingSpec& s)
{
    const GslHandle<gsl_rng> rng = seeded_rng(gsl_rng_mt19937, splitmix64(splitmix64(s.seed) ^ 0x706c616365ull));
    const double r_c = 0.5 * s.mould_diameter_m, h = s.mould_height_m;
    const double edge = 2.0 * radius.front();
    const Vec3 lo(-r_c, -r_c, 0.0);
    const Eigen::Vector3i dims(int(std::ceil(2.0 * r_c / edge)), int(std::ceil(2.0 * r_c / edge)), int(std::ceil(h / edge)));
    std::vector<std::vector<int>> cells(std::size_t(dims.prod()));
    auto cell_of = [&](const Vec3& x) {
        Eigen::Vector3i c = ((x - lo) / edge).array().floor().cast<int>().matrix();
        return c.cwiseMax(Eigen::Vector3i::Zero()).cwiseMin(dims - Eigen::Vector3i::Ones()).eval();
    };
    auto index_of = [&](const Eigen::Vector3i& c) { return std::size_t((c.z() * dims.y() + c.y()) * dims.x() + c.x()); };

    std::vector<Vec3> x;
    x.reserve(radius.size());
    for (std::size_t i = 0; i < radius.size(); ++i) {
        const double r = radius[i];
        bool placed = false;
        for (int attempt = 0; attempt < s.placement_attempts && !placed; ++attempt) {
            const double rho = (r_c - r) * std::sqrt(gsl_rng_uniform(rng.get()));
            const double theta = 2.0 * std::numbers::pi * gsl_rng_uniform(rng.get());
            const Vec3 p(rho * std::cos(theta), rho * std::sin(theta), r + (h - 2.0 * r) * gsl_rng_uniform(rng.get()));
            const Eigen::Vector3i c = cell_of(p);
            bool free = true;
            for (int dz = -1; dz <= 1 && free; ++dz)
                for (int dy = -1; dy <= 1 && free; ++dy)
                    for (int dx = -1; dx <= 1 && free; ++dx) {
                        const Eigen::Vector3i k = c + Eigen::Vector3i(dx, dy, dz);
                        if ((k.array() < 0).any() || (k.array() >= dims.array()).any()) continue;
                        for (int j : cells[index_of(k)])
                            if ((x[j] - p).squaredNorm() < (r + radius[j]) * (r + radius[j])) { free = false; break; }
                    }
            if (!free) continue;
            cells[index_of(c)].push_back(int(i));
            x.push_back(p);
            placed = true;
        }
        if (!placed) {
            std::ostringstream msg;
            msg << "pack_specimen: could not place ball " << i << " of " << radius.size() << " (diameter " << 2.0 * r
                << " m at radius factor " << s.initial_radius_factor << ") after " << s.placement_attempts
                << " random tries; lower initial_radius_factor or solid_fraction";
            throw std::runtime_error(msg.str());
        }
    }
    return x;
}

void set_radius(Ball& b, double r, double density)
{
    b.radius = r;
    b.mass = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    b.inertia = 0.4 * b.mass * r * r;
}

// The pair parameters the detector gives new pairs (seed Eq. 1, theory.md §1.1), for
// every pair: surviving pairs otherwise keep those of the radii at their creation.
void refresh_pair_params(World& w)
{
    for (auto& c : w.contacts) c.params = linear_contact_params(w.springs_of(c.a), w.springs_of(c.b));
    for (auto& c : w.wall_contacts) {
        const Wall& wall = w.walls[c.wall];
        c.params = linear_contact_params(w.springs_of(c.ball), {wall.k_n, wall.k_s, wall.friction});
    }
}

struct ContactSums {
    double force = 0.0;     // sum of |f_c| [N]
    double overlap = 0.0;   // sum of U_n / R [-]
    std::size_t touching = 0;
};

ContactSums contact_sums(const World& w)
{
    ContactSums s;
    for (const auto& c : w.contacts) {
        const Ball& a = w.balls[c.a];
        const Ball& b = w.balls[c.b];
        const double u = a.radius + b.radius - (b.position - a.position).norm();
        if (u <= 0.0) continue;
        const double f_n = c.params.k_n * u;   // theory.md §1.2
        s.force += std::sqrt(f_n * f_n + c.state.shear_force.squaredNorm());
        s.overlap += u / std::min(a.radius, b.radius);
        ++s.touching;
    }
    for (const auto& c : w.wall_contacts) {
        const Ball& a = w.balls[c.ball];
        double h;
        Vec3 normal;
        w.walls[c.wall].surface(a.position, h, normal);
        const double u = a.radius - h;
        if (u <= 0.0) continue;
        const double f_n = c.params.k_n * u;
        s.force += std::sqrt(f_n * f_n + c.state.shear_force.squaredNorm());
        s.overlap += u / a.radius;
        ++s.touching;
    }
    return s;
}

std::string text(double x)
{
    std::ostringstream o;
    o << x;
    return o.str();
}

}  // namespace

double unbalanced_force_ratio(const World& w)
{
    const ContactSums s = contact_sums(w);
    if (s.touching == 0) return 0.0;
    double net = 0.0;
    std::size_t free = 0;
    for (std::size_t i = 0; i < w.balls.size(); ++i) {
        if (w.balls[i].fixed || w.balls[i].clump >= 0) continue;
        net += w.force[i].norm();
        ++free;
    }
    // A clump is one body: its pebbles' forces balance only in sum (theory.md §7.2).
    for (std::size_t c = 0; c < w.clumps.size() && c < w.clump_force.size(); ++c) {
        if (w.clumps[c].fixed) continue;
        net += w.clump_force[c].norm();
        ++free;
    }
    if (free == 0) return 0.0;
    return (net / double(free)) / (s.force / double(s.touching));
}

double mean_overlap_ratio(const World& w)
{
    const ContactSums s = contact_sums(w);
    return s.touching ? s.overlap / double(s.touching) : 0.0;
}

std::vector<Problem> check(const PackingSpec& s, const std::string& prefix)
{
    std::vector<Problem> out = check(s.grading, prefix + ".grading");
    auto add = [&](const char* field, double v, const std::string& allowed) {
        out.push_back({prefix + "." + field, format_number(v), allowed});
    };
    auto positive = [&](const char* field, double v, const char* unit) {
        if (!(v > 0.0) || !std::isfinite(v)) add(field, v, std::string("must be > 0 and finite [") + unit + "]");
    };
    const double top = out.empty() ? top_size(s.grading) : 0.0;
    positive("mould_diameter_m", s.mould_diameter_m, "m");
    positive("mould_height_m", s.mould_height_m, "m");
    if (out.empty() && !(s.mould_diameter_m > top))
        add("mould_diameter_m", s.mould_diameter_m, "must exceed the top size " + format_number(top) + " m of the grading [m]");
    if (out.empty() && !(s.mould_height_m > top))
        add("mould_height_m", s.mould_height_m, "must exceed the top size " + format_number(top) + " m of the grading [m]");
    if (!(s.solid_fraction > 0.0 && s.solid_fraction <= max_solid_fraction))
        add("solid_fraction", s.solid_fraction,
            "must be in (0, " + format_number(max_solid_fraction) + "]: random packings of polydisperse spheres reach 0.64-0.70 [-]");
    positive("material.density", s.material.density, "kg/m^3");
    positive("material.contact_modulus", s.material.contact_modulus, "Pa");
    positive("material.stiffness_ratio", s.material.stiffness_ratio, "-");
    if (!(s.material.friction >= 0.0) || !std::isfinite(s.material.friction))
        add("material.friction", s.material.friction, "must be >= 0 and finite [-]");
    if (!(s.wall_stiffness > 0.0)) add("wall_stiffness", s.wall_stiffness, "must be > 0 (inf: rigid) [N/m]");
    if (!(s.wall_friction >= 0.0) || !std::isfinite(s.wall_friction))
        add("wall_friction", s.wall_friction, "must be >= 0 and finite [-]");
    if (!(s.friction_during_packing >= 0.0) || !std::isfinite(s.friction_during_packing))
        add("friction_during_packing", s.friction_during_packing, "must be >= 0 and finite [-]");
    if (!(s.equilibrium_ratio > 0.0 && s.equilibrium_ratio < 1.0))
        add("equilibrium_ratio", s.equilibrium_ratio, "must be in (0, 1) [-]");
    if (!(s.initial_radius_factor > 0.0 && s.initial_radius_factor <= 1.0))
        add("initial_radius_factor", s.initial_radius_factor, "must be in (0, 1] [-]");
    if (!(s.local_damping >= 0.0 && s.local_damping < 1.0))
        add("local_damping", s.local_damping, "must be in [0, 1) [-]");
    if (!(s.dt_safety > 0.0 && s.dt_safety <= 1.0)) add("dt_safety", s.dt_safety, "must be in (0, 1] [-]");
    if (!(s.growth_steps >= 1.0) || !std::isfinite(s.growth_steps))
        add("growth_steps", s.growth_steps, "must be >= 1 and finite [-]");
    if (!(s.max_mean_overlap > 0.0 && s.max_mean_overlap <= 0.1))
        add("max_mean_overlap", s.max_mean_overlap, "must be in (0, 0.1]: the linear law needs U_n << R [-]");
    if (!(s.max_steps > 0)) add("max_steps", double(s.max_steps), "must be > 0 [-]");
    if (!(s.placement_attempts > 0)) add("placement_attempts", double(s.placement_attempts), "must be > 0 [-]");
    return out;
}

World pack_specimen(const PackingSpec& spec, PackingReport& report)
{
    const auto clock_start = std::chrono::steady_clock::now();
    const std::vector<Problem> problems = check(spec, "packing");
    if (!problems.empty()) throw InputError("pack_specimen", problems);

    const double v_mould = mould_volume(spec);
    const std::vector<double> d = sample_diameters(spec.grading, spec.solid_fraction * v_mould, spec.seed);
    std::vector<double> full(d.size()), start(d.size());
    for (std::size_t i = 0; i < d.size(); ++i) {
        full[i] = 0.5 * d[i];
        start[i] = spec.initial_radius_factor * full[i];
    }
    const std::vector<Vec3> x = place(start, spec);

    World w;
    Material packing_material = spec.material;
    packing_material.friction = spec.friction_during_packing;
    w.materials = {packing_material};
    for (std::size_t i = 0; i < d.size(); ++i) w.balls.push_back(make_ball(x[i], start[i], spec.material.density, 0));
    auto wall = [&](const char* name, Wall::Kind kind, const Vec3& point, const Vec3& direction, double radius) {
        Wall wl;
        wl.name = name;
        wl.kind = kind;
        wl.point = point;
        wl.direction = direction;
        wl.radius = radius;
        wl.k_n = wl.k_s = spec.wall_stiffness;
        wl.friction = spec.friction_during_packing;
        w.walls.push_back(wl);
    };
    wall("bottom_platen", Wall::Kind::plane, Vec3::Zero(), Vec3::UnitZ(), 0.0);
    wall("top_platen", Wall::Kind::plane, Vec3(0.0, 0.0, spec.mould_height_m), -Vec3::UnitZ(), 0.0);
    wall("mould", Wall::Kind::cylinder, Vec3::Zero(), Vec3::UnitZ(), 0.5 * spec.mould_diameter_m);
    w.ball_ball_law = BallBallLaw::linear;
    w.ball_wall_law = true;
    w.settings.local_damping = spec.local_damping;
    w.settings.gravity = Vec3::Zero();
    w.settings.allow_unstable_dt = true;   // dt follows the estimate below, at every list change
    w.settings.skin = 0.1 * full.back();   // 0.1 x smallest full radius
    w.settings.dt_safety = spec.dt_safety;
    prepare(w);

    const double r_max = full.front();
    double scale = spec.initial_radius_factor;
    const double growth = std::pow(1.0 / spec.initial_radius_factor, 1.0 / spec.growth_steps);
    const double hold_overlap = 0.5 * spec.max_mean_overlap;
    double scale_at_detection = scale, scale_at_estimate = 0.0;
    int detections_at_estimate = -1;
    double ratio = 1.0, overlap = 0.0;
    std::int64_t held = 0, steps = 0;
    constexpr int measure_every = 10;
    auto fail = [&](const std::string& why) {
        std::ostringstream msg;
        msg << "pack_specimen: " << why << " (solid fraction target " << spec.solid_fraction << ", radius scale "
            << scale << " = solid fraction " << spec.solid_fraction * scale * scale * scale << ", "
            << w.balls.size() << " balls, step " << steps << ", unbalanced ratio " << ratio
            << ", mean overlap / R " << overlap << ")";
        throw std::runtime_error(msg.str());
    };

    ProgressLine progress(spec.progress, "packing");
    while (true) {
        if (scale < 1.0) {
            if (overlap <= hold_overlap) {
                scale = std::min(1.0, scale * growth);
                for (std::size_t i = 0; i < w.balls.size(); ++i) set_radius(w.balls[i], scale * full[i], spec.material.density);
                refresh_pair_params(w);
            } else {
                ++held;
            }
        }
        // List still valid this step? Gaps shrink by at most 2 (move + growth) since the rebuild.
        double move2 = 0.0, v2 = 0.0;
        for (std::size_t i = 0; i < w.balls.size(); ++i) {
            move2 = std::max(move2, (w.balls[i].position - w.positions_at_detection[i]).squaredNorm());
            v2 = std::max(v2, w.balls[i].velocity.squaredNorm());
        }
        const double shrink = 2.0 * (std::sqrt(move2) + std::sqrt(v2) * w.settings.dt + (scale - scale_at_detection) * r_max);
        if (shrink >= w.skin) {
            update_neighbour_lists(w);
            refresh_pair_params(w);
            scale_at_detection = scale;
        }
        if (w.detections != detections_at_estimate || scale > 1.02 * scale_at_estimate) {
            follow_estimate(w);
            detections_at_estimate = w.detections;
            scale_at_estimate = scale;
        }
        advance(w);
        if (w.detections != detections_at_estimate) {   // the engine rebuilt after the move
            refresh_pair_params(w);
            scale_at_detection = scale;
        }
        ++steps;
        if (steps % measure_every == 0) {
            ratio = unbalanced_force_ratio(w);
            overlap = mean_overlap_ratio(w);
            if (progress.due()) {   // growth is most of the work; equilibration has no known end
                std::ostringstream detail;
                detail.precision(3);
                detail << "solid fraction " << spec.solid_fraction * scale * scale * scale << ", touching "
                       << contact_sums(w).touching << ", unbalanced ratio " << ratio;
                const std::optional<double> done =
                    scale < 1.0 ? std::optional<double>(std::log(scale / spec.initial_radius_factor) / std::log(1.0 / spec.initial_radius_factor))
                                : std::nullopt;
                progress.update(steps, 0, w.time, done, detail.str());
            }
            if (scale >= 1.0 && ratio < spec.equilibrium_ratio) break;
            if (scale < 1.0 && overlap > hold_overlap && ratio < spec.equilibrium_ratio)
                fail("growth stalled in equilibrium with the mean overlap above " + text(hold_overlap)
                     + ": the target is above the fraction this grading jams at in this mould");
        }
        if (steps >= spec.max_steps) fail("no equilibrium within max_steps = " + std::to_string(spec.max_steps));
    }
    if (overlap > spec.max_mean_overlap)
        fail("mean overlap above max_mean_overlap = " + text(spec.max_mean_overlap) + " at equilibrium");

    report.particles = w.balls.size();
    double v_solid = 0.0;
    for (double di : d) v_solid += sphere_volume(di);
    report.solid_fraction = v_solid / v_mould;
    report.unbalanced_ratio = ratio;
    report.steps = steps;
    report.largest_d = d.front();
    report.smallest_d = d.back();
    report.mean_overlap_over_radius = overlap;
    report.growth_held_steps = held;
    report.touching_contacts = contact_sums(w).touching;

    // Hand over at rest, with the specimen's own friction.
    w.materials = {spec.material};
    for (Wall& wl : w.walls) wl.friction = spec.wall_friction;
    refresh_pair_params(w);
    w.settings.allow_unstable_dt = false;
    follow_estimate(w);
    restart_at_rest(w);
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
    return w;
}

}  // namespace adem
