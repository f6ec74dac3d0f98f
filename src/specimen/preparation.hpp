// specimen/preparation.hpp -- a prepared specimen: packed (specimen/packing.hpp), bonded, the
// mould removed for unconfined tests, and settled again.
//
// 1. pack_specimen(): graded spheres in the mould between two platens, in equilibrium.
// 1a. Clumps (optional): a seeded random fraction of the spheres is replaced, each by a
//    two-ball clump of the same volume and the given aspect ratio (bodies/clump.hpp),
//    centred where the sphere was, with a uniformly random orientation. The longer
//    bodies overlap their neighbours; the seating below pushes them apart.
// 1b. Seating: the top platen is servo-controlled (as in lab/lab_tests.hpp) from the
//    packing stress down to seating_stress, with the mould still on, and the packing
//    settled there (|sigma_top - sigma_s| <= 5 %, ratio < settle_ratio), so the bonds are
//    made in a specimen that carries only the seating stress.
// 2. The scene's ball-ball law replaces the packing's linear one (a Burger's contact
//    starts from the current overlaps). Bonds (parallel or Burger's, specimen/bonding.hpp) between every ball pair whose gap
//    is at most gap_tolerance; they start unloaded, so the packing stays in equilibrium.
// 3. The mould (wall "mould") is removed when remove_mould; the specimen relaxes the
//    radial contact forces the mould held: it is cycled with local damping until
//    unbalanced_force_ratio() < settle_ratio.
// 4. The World is reset to a start (engine/changes.hpp restart_at_rest): time 0, step 0,
//    energy ledger zero, velocities and spins zero, not prepared. Its time-step rule is
//    Settings::dt_safety = dt_safety with dt_follows_estimate: prepare() takes dt =
//    dt_safety x the estimate with the bonds, and the tests follow the estimate at every
//    neighbour-list rebuild, as new contacts form under load.
#pragma once
#include "specimen/bonding.hpp"
#include "specimen/packing.hpp"

#include <iosfwd>
#include <optional>
#include <string>

namespace adem {

struct SpecimenSpec {
    PackingSpec packing;
    BallBallLaw contact_law = BallBallLaw::linear;   // ball-ball law of the tests
    BurgersContactSpec burgers_contact;              // when contact_law is burgers
    double clump_fraction = 0.0;       // share of the spheres replaced by two-ball clumps [0, 1]
    double clump_aspect_ratio = 1.5;   // length / width of a clump (>= 1) [-]
    std::optional<BondSpec> bonds;     // none: an unbonded granular specimen
    double gap_tolerance = 0.0;        // [m]
    bool remove_mould = true;
    double settle_ratio = 1e-3;        // [-]
    double seating_stress = 1.0e4;     // axial platen stress the bonds are made at [Pa]
    double settle_damping = 0.7;       // alpha_d while settling [-]
    std::int64_t max_settle_steps = 2'000'000;
    double dt_safety = 0.8;            // dt / estimate for the test [-]
};

struct SpecimenReport {
    PackingReport packing;
    std::size_t clumps = 0;             // spheres replaced by clumps
    double packing_stress = 0.0;        // top platen stress after packing [Pa]
    double seated_stress = 0.0;         // after seating [Pa]
    std::int64_t seating_steps = 0;
    std::size_t bonds = 0;
    double settle_ratio = 0.0;          // reached [-]
    std::int64_t settle_steps = 0;
    double settle_seconds = 0.0;        // wall time [s]
    double coordination = 0.0;          // bonds per ball x 2 [-]
};

// Throws InputError (bad spec) or std::runtime_error (cannot be made).
World prepare_specimen(const SpecimenSpec& spec, SpecimenReport& report, std::ostream* progress = nullptr);

// The report's lines: the packing (particles, solid fraction, unbalanced ratio) and the
// seating (from, to); a ratio of 0 and a start at 0 Pa say what they mean (nothing touched
// after growth: a loose packing that the seating compacts).
std::string packing_line(const PackingReport& r);
std::string seating_line(const SpecimenReport& r);
// What those numbers mean, before the specimen is made (`asphalt-dem check`).
std::string preparation_notes(const SpecimenSpec& spec);

// Replaces a seeded random `fraction` of the (free) spheres of w by two-ball clumps of
// the same volume (bodies/clump.hpp); pair lists are rebuilt. Returns how many.
std::size_t replace_with_clumps(World& w, double fraction, double aspect_ratio, std::uint64_t seed);

// Servo the top platen to `stress` [Pa] and settle; returns the steps taken.
std::int64_t seat(World& w, double stress, double ratio, double alpha, std::int64_t max_steps);

// Cycles w (local damping alpha) until unbalanced_force_ratio() < ratio; returns the
// steps taken. Throws std::runtime_error after max_steps.
std::int64_t settle(World& w, double ratio, double alpha, std::int64_t max_steps);

}  // namespace adem
