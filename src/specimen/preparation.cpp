// specimen/preparation.cpp -- pack, bond, remove the mould, settle (see preparation.hpp).
#include "specimen/preparation.hpp"

#include "core/random.hpp"
#include "engine/changes.hpp"
#include "engine/step.hpp"
#include "lab/gauges.hpp"
#include "lab/lab_tests.hpp"

#include <gsl/gsl_rng.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace adem {

std::int64_t settle(World& w, double ratio, double alpha, std::int64_t max_steps)
{
    const double alpha_before = w.settings.local_damping;
    w.settings.local_damping = alpha;
    if (!w.prepared) prepare(w);
    std::int64_t k = 0;
    // Check every 100 steps (the ratio needs the loads of a whole cycle to mean anything).
    while (!(k > 0 && k % 100 == 0 && unbalanced_force_ratio(w) < ratio)) {
        if (k >= max_steps)
            throw std::runtime_error("settling: unbalanced-force ratio " + format_number(unbalanced_force_ratio(w))
                                     + " still above " + format_number(ratio) + " after "
                                     + std::to_string(max_steps) + " steps");
        advance(w);
        ++k;
    }
    w.settings.local_damping = alpha_before;
    return k;
}

std::int64_t seat(World& w, double stress, double ratio, double alpha, std::int64_t max_steps)
{
    const double alpha_before = w.settings.local_damping;
    w.settings.local_damping = alpha;
    if (!w.prepared) prepare(w);
    const SpecimenGauges g = specimen_gauges(w);
    const double v_max = 1.0e-4 * g.height0 / w.settings.dt;   // 1e-4 H0 per step
    std::int64_t k = 0;
    for (;; ++k) {
        const double top = platen_stress(w, g, g.top);
        if (k > 0 && k % 100 == 0 && std::abs(top - stress) <= 0.05 * stress && unbalanced_force_ratio(w) < ratio) break;
        if (k >= max_steps)
            throw std::runtime_error("seating: top platen stress " + format_number(top) + " Pa, target "
                                     + format_number(stress) + " Pa, not reached in " + std::to_string(max_steps)
                                     + " steps");
        const double v = servo_speed(w, g.top, stress - top, g.area0, 0.5, v_max);   // lab/lab_tests.hpp, gain 0.5
        w.walls[g.top].velocity = Vec3(0.0, 0.0, -v);
        advance(w);
    }
    w.walls[g.top].velocity = Vec3::Zero();
    w.settings.local_damping = alpha_before;
    return k;
}

std::size_t replace_with_clumps(World& w, double fraction, double aspect_ratio, std::uint64_t seed)
{
    if (fraction <= 0.0) return 0;
    const GslHandle<gsl_rng> rng = seeded_rng(gsl_rng_mt19937, seed ^ 0xC1A3F00Dull);
    std::size_t made = 0;
    std::vector<Ball> old = std::move(w.balls);
    w.balls.clear();
    for (const Ball& b : old) {
        const double u = gsl_rng_uniform(rng.get());
        // A uniformly random rotation (Shoemake): three uniforms to a unit quaternion.
        const double u1 = gsl_rng_uniform(rng.get()), u2 = gsl_rng_uniform(rng.get()), u3 = gsl_rng_uniform(rng.get());
        if (b.fixed || b.clump >= 0 || u >= fraction) {
            w.balls.push_back(b);
            continue;
        }
        const double two_pi = 2.0 * std::numbers::pi;
        const Quat q(std::sqrt(1.0 - u1) * std::sin(two_pi * u2), std::sqrt(1.0 - u1) * std::cos(two_pi * u2),
                     std::sqrt(u1) * std::sin(two_pi * u3), std::sqrt(u1) * std::cos(two_pi * u3));
        const double density = b.mass / (4.0 / 3.0 * std::numbers::pi * b.radius * b.radius * b.radius);
        add_two_ball_clump(w.balls, w.clumps, b.position, b.radius, aspect_ratio, q.normalized(), density, b.material);
        ++made;
    }
    forget_pairs(w);
    return made;
}

std::string packing_line(const PackingReport& r)
{
    std::ostringstream s;
    s << "packed " << r.particles << " particles to solid fraction " << r.solid_fraction << " in " << r.seconds
      << " s (unbalanced ratio " << r.unbalanced_ratio;
    if (r.touching_contacts == 0)
        s << ": no contact touches after growth, nothing carries or lacks load; a loose packing below jamming, "
             "which the seating compacts";
    s << ')';
    return s.str();
}

std::string seating_line(const SpecimenReport& r)
{
    std::ostringstream s;
    s << "seated from " << r.packing_stress << " Pa";
    if (r.packing_stress == 0.0) s << " (the top platen touched no particle after packing)";
    s << " to " << r.seated_stress << " Pa in " << r.seating_steps << " steps";
    return s.str();
}

std::string preparation_notes(const SpecimenSpec& spec)
{
    std::ostringstream s;
    s << "the run packs by radius growth, then the seating servo moves the top platen to " << spec.seating_stress
      << " Pa; a packing below jamming reports unbalanced ratio 0 (no contact touches after growth) and seating "
         "from 0 Pa (the platen touched nothing): a loose packing, not a failure";
    return s.str();
}

World prepare_specimen(const SpecimenSpec& spec, SpecimenReport& report, std::ostream* progress)
{
    World w = pack_specimen(spec.packing, report.packing);
    if (progress) *progress << packing_line(report.packing) << '\n';
    // From here on dt follows the estimate at every rebuild (contacts form under load; the
    // clumps' smaller pebbles and inertia, then the bonds, change it: theory.md §7.3).
    w.settings.dt_safety = spec.dt_safety;
    w.settings.dt_follows_estimate = true;
    if (spec.clump_fraction > 0.0) {
        report.clumps = replace_with_clumps(w, spec.clump_fraction, spec.clump_aspect_ratio, spec.packing.seed);
        if (progress) *progress << "replaced " << report.clumps << " spheres by two-ball clumps (aspect ratio "
                                << spec.clump_aspect_ratio << ")\n";
    }
    {
        const SpecimenGauges g = specimen_gauges(w);
        w.settings.allow_unstable_dt = false;
        prepare(w);
        report.packing_stress = platen_stress(w, g, g.top);
        report.seating_steps = seat(w, spec.seating_stress, spec.settle_ratio, spec.settle_damping, spec.max_settle_steps);
        report.seated_stress = platen_stress(w, g, g.top);
        if (progress) *progress << seating_line(report) << '\n';
    }
    if (spec.contact_law != BallBallLaw::linear) {
        w.ball_ball_law = spec.contact_law;
        w.burgers_contact = spec.burgers_contact;
        w.contacts.clear();
    }
    if (spec.bonds) report.bonds = bond_close_pairs(w, *spec.bonds, spec.gap_tolerance);
    if (spec.remove_mould) {
        const int mould = wall_named(w, "mould");
        if (mould >= 0) remove_wall(w, mould);
    }
    // Fresh start with the bonds in: prepare() takes the time step from the estimate that
    // now includes them.
    w.settings.allow_unstable_dt = false;
    request_preparation(w);
    const auto start = std::chrono::steady_clock::now();
    report.settle_steps = settle(w, spec.settle_ratio, spec.settle_damping, spec.max_settle_steps);
    report.settle_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.settle_ratio = unbalanced_force_ratio(w);
    report.coordination = 2.0 * static_cast<double>(w.bond_count()) / static_cast<double>(w.balls.size());
    if (progress)
        *progress << "bonded " << report.bonds << " pairs (coordination " << report.coordination
                  << "), settled in " << report.settle_steps << " steps to ratio " << report.settle_ratio << '\n';
    restart_at_rest(w);
    return w;
}

}  // namespace adem
