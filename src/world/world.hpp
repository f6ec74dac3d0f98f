// world/world.hpp -- everything one simulation holds, as plain data.
//
// One homogeneous set per law, chosen when the scene is read: a scene without
// bonds has an empty bond set and pays nothing for it; a ball-ball law "none"
// switches contact detection off.
#pragma once
#include "bodies/ball.hpp"
#include "bodies/clump.hpp"
#include "bodies/wall.hpp"
#include "laws/burgers_bond.hpp"
#include "laws/burgers_contact.hpp"
#include "laws/linear_contact.hpp"
#include "laws/parallel_bond.hpp"

#include <cstdint>
#include <vector>

namespace adem {

template <class Law>
struct BallPair {                    // keyed by (a, b), a < b; sets are sorted by key
    BallId a = 0, b = 0;
    typename Law::Params params;
    typename Law::State state;
};

template <class Law>
struct WallPair {                    // keyed by (wall, ball)
    WallId wall = 0;
    BallId ball = 0;
    typename Law::Params params;
    typename Law::State state;
};

// One bond breakage (theory.md §2.3), logged for output.
struct Breakage {
    std::int64_t step = 0;
    double time = 0.0;          // [s]
    BallId a = 0, b = 0;
    Vec3 point = Vec3::Zero();  // contact point at breakage [m]
    BreakMode mode = BreakMode::none;
    double sigma_max = 0.0;     // [Pa]
    double tau_max = 0.0;       // [Pa]
};

struct Settings {
    // The time step. The engine alone writes `dt` (engine/step.hpp: prepare(), follow_estimate()),
    // from the rule the caller sets: exactly one of dt_fixed and dt_safety is > 0.
    double dt = 0.0;                  // time step in use [s]
    double dt_fixed = 0.0;            // > 0: this time step [s], refused above the estimate at every rebuild
    double dt_safety = 0.0;           // > 0: dt = dt_safety x the estimate (theory.md §7.3) at prepare()
    bool dt_follows_estimate = false; // with dt_safety: again at every neighbour-list rebuild (PFC style)
    double local_damping = 0.0;       // alpha_d, theory.md §7.4 [-]
    Vec3 gravity = Vec3::Zero();      // [m/s^2]
    bool allow_unstable_dt = false;   // run above the estimated limit (stability studies)
    double skin = 0.0;                // neighbour-list skin [m]; 0: 0.1 x smallest radius
    int energy_check_every = 100;     // steps between energy blow-up checks
    double blowup_factor = 1.0e4;     // stop when E_kin + E_stored > factor x energy budget
    int threads = 1;                  // threads of the step's loops; results do not depend on it
    bool shear_projected = false;     // linear contacts carry F_s by projection, not rotation (theory.md §0.4)
    bool bond_only = false;           // a bonded pair carries its bond alone; its ball-ball contact starts
                                      // when the bond breaks (theory.md §6.3; the bond spec sets it)
};

// Loops of a step over more items than this (pairs of a set, balls, clumps) run on
// Settings::threads threads; shorter ones gain less than a parallel region costs.
inline constexpr std::size_t parallel_threshold = 2048;

// Energy ledger (theory.md §7): what came in, what is stored, what is moving.
struct EnergyLedger {
    double initial = 0.0;        // E_kin + E_stored at the first step [J]
    double work_in = 0.0;        // net work of walls, prescribed balls, loads, gravity [J]
    double work_in_abs = 0.0;    // the same with every increment counted positive [J]
    double damping = 0.0;        // work removed by local damping (>= 0) [J]
};

// What one pair of a set contributes in one step (stage 4 terms): a gets F and
// branch_a x F + M, b gets -F and branch_b x (-F) - M. A bond that breaks carries nothing
// and records how it broke, for the breakage log.
struct PairLoad {
    Vec3 force = Vec3::Zero();      // on a [N]
    Vec3 moment_a = Vec3::Zero();   // [N m]
    Vec3 moment_b = Vec3::Zero();   // [N m]
    bool active = false;            // carries load this step
    bool broken = false;            // a bond that breaks this step (theory.md §2.3)
    BreakMode mode = BreakMode::none;
    double sigma_max = 0.0;         // at breakage [Pa]
    double tau_max = 0.0;           // at breakage [Pa]
    Vec3 point = Vec3::Zero();      // contact point at breakage [m]
};

// Stage 4 one ball at a time: the slots of a set's PairLoads that hold ball i's terms are
// entry[start[i] .. start[i+1]), in set order; an entry is 2 x slot, + 1 where i is the
// pair's b (a wall pair's ball is its a). Summed so, a ball gets the same terms in the same
// order as in one pass over the set, whichever thread sums it. Built from the set's keys.
struct BallTerms {
    std::vector<std::uint32_t> start;   // balls + 1
    std::vector<std::uint32_t> entry;
    int detection = -1;                 // World::detections when built; -1: never built
    std::size_t pairs = 0;              // the set's size then
};

// The engine's scratch for one pair set: this step's load slots and its per-ball terms.
struct PairSetScratch {
    std::vector<PairLoad> loads;        // one per pair of the set, this step
    BallTerms terms;
};

// What integrating one body adds to the energy ledger (summed in body order afterwards).
struct BodyIncrement {
    double work = 0.0;       // work of prescribed motion, applied loads and gravity [J]
    double damping = 0.0;    // work removed by local damping (free bodies) [J]
    bool finite = true;      // the new state is finite
};

// Per-step scratch of the engine (engine/step.cpp), reused every step so the hot loops
// never allocate. Meaningless between steps, so not saved by a checkpoint; the term lists
// are rebuilt whenever the sets' keys may have changed (every neighbour-list rebuild, a
// breakage): code that changes a set's pairs between steps calls request_preparation()
// or request_detection() (engine/changes.hpp).
struct EngineScratch {
    PairSetScratch contacts, burgers_contacts, bonds, burgers_bonds, wall_contacts;
    std::vector<BodyIncrement> clumps, balls;
};

// The law of ball-ball contacts (scene [contacts] ball_ball). Bonds act in parallel with it.
enum class BallBallLaw { none, linear, burgers };

// What a new Burger's point contact is built from (the pair's friction comes from its balls).
struct BurgersContactSpec {
    BurgersChannel::Params normal;   // K_m [N/m], C_m [N s/m], K_k [N/m], C_k [N s/m]
    double shear_ratio = 1.0;        // n_b: shear constants = normal / n_b [-]
};

struct World {
    std::vector<Material> materials;
    std::vector<Ball> balls;
    std::vector<Clump> clumps;        // rigid clumps; their pebbles are balls (bodies/clump.hpp)
    std::vector<Wall> walls;
    Settings settings;

    BallBallLaw ball_ball_law = BallBallLaw::linear;
    BurgersContactSpec burgers_contact;                   // used when ball_ball_law is burgers
    bool ball_wall_law = true;    // linear contact with the walls, or none
    std::vector<BallPair<LinearContact>> contacts;        // candidate pairs (within skin), law linear
    std::vector<BallPair<BurgersContact>> burgers_contacts;   // candidate pairs, law burgers
    std::vector<WallPair<LinearContact>> wall_contacts;   // candidate ball-wall pairs
    std::vector<BallPair<ParallelBond>> bonds;            // intact parallel bonds
    std::vector<BallPair<BurgersBond>> burgers_bonds;     // intact modified Burger's bonds
    std::vector<Breakage> breakages;

    double time = 0.0;            // [s]
    std::int64_t step = 0;
    EnergyLedger energy;

    // Loads on each ball at t^n: from contacts and bonds (stage 4, measured), and the
    // net load integrated (plus gravity, applied loads and local damping).
    std::vector<Vec3> force;        // [N]
    std::vector<Vec3> moment;       // [N m]
    std::vector<Vec3> net_force;    // [N]
    std::vector<Vec3> net_moment;   // [N m]
    // The same per clump, about its centre of mass X^n (a pebble's own entries above hold
    // its contact loads; its net entries stay zero).
    std::vector<Vec3> clump_force;        // [N]
    std::vector<Vec3> clump_moment;       // [N m]
    std::vector<Vec3> clump_net_force;    // [N]
    std::vector<Vec3> clump_net_moment;   // [N m]

    EngineScratch scratch;          // the engine's per-step scratch (see EngineScratch)

    // Neighbour-list bookkeeping, written by the engine alone (detect/, engine/).
    bool needs_detection = true;
    std::vector<Vec3> positions_at_detection;
    std::vector<Vec3> wall_points_at_detection;
    double skin = 0.0;            // in use [m]
    int detections = 0;           // how many rebuilds so far
    bool prepared = false;

    std::size_t bond_count() const { return bonds.size() + burgers_bonds.size(); }
    std::size_t contact_candidates() const { return contacts.size() + burgers_contacts.size(); }
    bool detects_ball_pairs() const { return ball_ball_law != BallBallLaw::none; }

    // Wall contact springs of ball i (seed Eqs. 1, 3).
    BallSprings springs_of(BallId i) const
    {
        const Ball& b = balls[i];
        const Material& m = materials[b.material];
        return ball_springs(b.radius, m.contact_modulus, m.stiffness_ratio, m.friction);
    }
};

// Calls fn(bond) for every intact bond of every bond law, in set order; fn is generic
// over the pair type (use decltype(bond.params) to reach the law).
template <class Fn>
void for_each_bond_set(const World& w, Fn&& fn)
{
    fn(w.bonds);
    fn(w.burgers_bonds);
}

// Calls fn(contact_set) for each ball-ball contact set (only one is in use in a scene).
template <class Fn>
void for_each_contact_set(const World& w, Fn&& fn)
{
    fn(w.contacts);
    fn(w.burgers_contacts);
}

// The law of a bond pair type: BallPair<Law> -> Law.
template <class Pair> struct LawOf;
template <class Law> struct LawOf<BallPair<Law>> { using type = Law; };

}  // namespace adem
