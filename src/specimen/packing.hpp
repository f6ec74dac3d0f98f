// specimen/packing.hpp -- a graded sphere specimen in a cylindrical mould, by radius
// expansion (PFC style).
//
// 1. Diameters from the grading for solid volume = solid_fraction x mould volume
//    (specimen/grading.hpp), largest first.
// 2. Placed at initial_radius_factor x full size (0.5: the start solid fraction is
//    phi/8 < 0.09, far below random sequential addition's ~0.38, so placement rarely
//    retries) at uniform random non-overlapping positions inside the mould and between
//    the platens, largest first, a cell grid for the overlap test; deterministic from
//    the seed; fails after placement_attempts tries for one ball.
// 3. World: bottom platen z = 0 (normal +z), top platen z = H (normal -z), mould
//    (cylinder about the z axis through the origin, radius D/2), ball-ball linear law,
//    friction_during_packing on balls and walls, local damping, no gravity.
// 4. Growth: all radii by one factor per step, (1/f0)^(1/growth_steps), mass and
//    inertia kept those of the current radius; held while the mean relative overlap
//    exceeds half of max_mean_overlap. After a radius change the pair parameters of
//    surviving pairs are recomputed here (seed Eq. 1: k_n = 4 R E_c; the detector
//    builds them only for new pairs), the list is rebuilt when displacement plus
//    growth may have used the skin, and follow_estimate() sets dt = dt_safety x the estimate
//    at every list change or 2 % growth (the engine's own check is switched off
//    during packing: allow_unstable_dt, as this loop does it instead).
// 5. Equilibrium at full size: until unbalanced_force_ratio() < equilibrium_ratio.
// Fails (std::runtime_error) when the growth stalls in equilibrium (the target is
// above what the grading jams at in this mould), when the mean overlap at the end
// exceeds max_mean_overlap, or after max_steps.
// The World returned: at rest, time and step 0, energy ledger zero, not prepared;
// material friction and wall_friction in force, dt = dt_safety x estimate.
#pragma once
#include "world/world.hpp"
#include "specimen/grading.hpp"

#include <cstdint>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

namespace adem {

// Largest solid fraction accepted: random packings of polydisperse spheres reach about
// 0.64-0.70 (the wider the grading, the higher) and walls lower it; above 0.70 no
// random packing of these gradings exists, so it is an input error. Between the
// jamming fraction and 0.70 the growth stalls and pack_specimen() says so.
inline constexpr double max_solid_fraction = 0.70;

struct PackingSpec {
    Grading grading;
    double mould_diameter_m = 0.0;        // inner diameter D [m]
    double mould_height_m = 0.0;          // platen gap H [m]
    double solid_fraction = 0.0;          // modelled particle volume / (pi D^2 H / 4) [-]
    std::uint64_t seed = 0;
    Material material;                    // ball springs (seed Eqs. 1, 3), density, friction after packing
    double wall_stiffness = std::numeric_limits<double>::infinity();   // k_n = k_s of platens and mould; inf = rigid [N/m]
    double wall_friction = 0.0;           // f_w after packing [-]
    double friction_during_packing = 0.0; // f and f_w while packing [-]
    double equilibrium_ratio = 1e-3;      // stop when unbalanced_force_ratio() < this [-]
    double initial_radius_factor = 0.5;   // placement size / full size [-]
    double local_damping = 0.7;           // alpha_d while packing (theory.md §7.4) [-]
    double dt_safety = 0.8;               // dt / estimate (theory.md §7.3) [-]
    double growth_steps = 2.0e4;          // steps from initial to full size when never held [-]
    double max_mean_overlap = 0.01;       // bound on mean_overlap_ratio() at the end [-]
    std::int64_t max_steps = 5'000'000;
    int placement_attempts = 100'000;     // tries per ball
    std::ostream* progress = nullptr;     // a progress line (core/progress.hpp) when set
};

struct PackingReport {
    std::size_t particles = 0;
    double solid_fraction = 0.0;             // sum of full ball volumes / mould volume [-]
    double unbalanced_ratio = 0.0;           // unbalanced_force_ratio() at the end [-]
    std::int64_t steps = 0;                  // growth and equilibration
    double seconds = 0.0;                    // wall time [s]
    double largest_d = 0.0, smallest_d = 0.0;   // [m]
    double mean_overlap_over_radius = 0.0;   // mean_overlap_ratio() at the end [-]
    std::int64_t growth_held_steps = 0;      // steps with growth held by the overlap rule
    std::size_t touching_contacts = 0;       // ball-ball and ball-wall at the end; 0: a loose packing
};

// Every problem with the spec; fields prefix.mould_diameter_m etc.
std::vector<Problem> check(const PackingSpec& s, const std::string& prefix);

// Throws InputError on a bad spec, std::runtime_error when the packing cannot be made.
World pack_specimen(const PackingSpec& spec, PackingReport& report);

// Unbalanced-force ratio, the mean variant of PFC's ratio: mean over free bodies (a
// clump counts once, with the sum of its pebbles' contact forces) of
// |sum of contact forces on the ball| divided by the mean over touching contacts
// (ball-ball and ball-wall) of |contact force| (normal k_n U_n and stored shear).
// Meant for runs without gravity or applied loads; 0 when no contact touches (nothing
// carries or lacks load). Written here: the engine has no such function yet.
double unbalanced_force_ratio(const World& w);

// Mean over touching contacts of U_n / R, R the smaller radius of the pair (the ball
// radius against a wall); 0 when nothing touches.
double mean_overlap_ratio(const World& w);

}  // namespace adem
