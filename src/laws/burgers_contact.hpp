// laws/burgers_contact.hpp -- Burger's point contact: normal and shear Burger's channels
// at a contact point (theory.md §5; the point-contact counterpart of the modified
// Burger's bond of §6, per-contact constants in N/m, N s/m, §6.2 last paragraph).
//
//   normal  input  dU_n (change of overlap)   output F_n (compression +)   K_m, C_m, K_k, C_k
//   shear   input -du_s (in plane)            output F_s                   the same / n_b
// Choices (a demanding PFC user's expectations, stated):
// - Active while the balls overlap (U_n > 0); on separation all memory is dropped,
//   as for the linear contact. The first step of a contact feeds its whole overlap as
//   one increment (a ramp over that step).
// - The normal channel is driven by the change of overlap, so the elastic limit
//   (C_m = C_k = inf) is the linear contact with k_n = K_m, k_s = K_m / n_b exactly.
// - No tension: a point contact cannot pull. When the update gives F_n < 0 (unloading
//   faster than the channel recovers, theory.md §5.2), the surface leaves the channel's free
//   end: F_n = 0, the Kelvin element recovers under that zero force, the Maxwell dashpot
//   stands still (it moves only under force), and the gap between the surface and the free
//   end is kept; the channel carries force again once the surface has come back to it
//   (theory.md §20.1).
// - Coulomb slip |F_s| <= mu F_n, as the linear contact (theory.md §1.2); on slip F_s is scaled
//   back, and the shear Kelvin element moves under the force actually carried (the rest of
//   the shear motion is the slider's).
// In-plane vectors (F_s and the shear u_k) are carried into the new plane (theory.md §0.4).
#pragma once
#include "laws/burgers_channel.hpp"
#include "laws/law.hpp"

#include <algorithm>

namespace adem {

struct BurgersContact {
    struct Params {
        BurgersChannel::Params normal;   // K_m [N/m], C_m [N s/m], K_k [N/m], C_k [N s/m]
        BurgersChannel::Params shear;    // the normal ones / n_b
        double mu = 0.0;                 // friction coefficient: min(f_a, f_b) [-]
    };
    struct State {
        BurgersChannel::State<double> normal;   // F_n [N], u_k [m]
        BurgersChannel::State<Vec3> shear;      // F_s [N], u_k [m] in plane
        double overlap = 0.0;                   // U_n at the last update [m]
        double gap = 0.0;                       // surface beyond the normal channel's free end; > 0: F_n = 0 [m]
        Vec3 normal_dir = Vec3::Zero();         // plane of the stored vectors; zero: no memory
    };
    struct Result {
        State state;
        Vec3 force_on_a = Vec3::Zero();    // [N]
        Vec3 couple_on_a = Vec3::Zero();   // always zero: a point contact  [N m]
        double force_n = 0.0;              // [N], compression positive
        bool sliding = false;
        bool active = false;               // U_n > 0
    };

    static Result update(const Params& p, const State& s, const ContactGeometry& g, double dt);
    static std::vector<Problem> check(const Params& p);
    static PairStiffness stiffness(const Params& p)   // instantaneous springs K_m (theory.md §7.3)
    {
        return {p.normal.k_maxwell, p.shear.k_maxwell, 0.0, 0.0};
    }
    // The force of the last update: both channels store their force (the overlap is in the state).
    static ContactForce force(const Params&, const State& s, double overlap)
    {
        if (overlap <= 0.0 || s.normal_dir.isZero()) return {};
        return {s.normal.force, s.shear.force};
    }
    static double stored_energy(const Params& p, const State& s)
    {
        return BurgersChannel::stored_energy(p.normal, s.normal.force * s.normal.force, s.normal.u_kelvin * s.normal.u_kelvin)
             + BurgersChannel::stored_energy(p.shear, s.shear.force.squaredNorm(), s.shear.u_kelvin.squaredNorm());
    }
};

// Normal channel constants and the normal-to-shear ratio n_b (as theory.md §6.1) -> pair params.
inline BurgersContact::Params burgers_contact_params(const BurgersChannel::Params& normal, double shear_ratio,
                                                     double mu)
{
    BurgersContact::Params p;
    p.normal = normal;
    p.shear = {normal.k_maxwell / shear_ratio, normal.c_maxwell / shear_ratio, normal.k_kelvin / shear_ratio,
               normal.c_kelvin / shear_ratio};
    p.mu = mu;
    return p;
}

inline BurgersContact::Result
BurgersContact::update(const Params& p, const State& s, const ContactGeometry& g, double dt)
{
    Result r;
    if (g.overlap <= 0.0) return r;                               // apart: no force, no memory
    State next = s;
    if (!s.normal_dir.isZero()) {                                 // theory.md §0.4
        const PlaneCarry carry(s.normal_dir, g.normal, g.mean_spin_n * dt);
        next.shear.force = carry(s.shear.force);
        next.shear.u_kelvin = carry(s.shear.u_kelvin);
    }
    next.normal_dir = g.normal;
    next.overlap = g.overlap;
    // Normal channel, no tension (theory.md §20.1): the channel is driven by the surface's
    // motion less the gap still to close; a pull gives F_n = 0 and opens (or widens) the gap by
    // what the free channel recovers beyond the surface's motion (the §5.4 inverse at F' = 0).
    const double du_n = g.overlap - s.overlap - s.gap;
    next.normal = BurgersChannel::update(p.normal, s.normal, du_n, dt);   // theory.md §5.4
    next.gap = 0.0;
    if (next.normal.force < 0.0) {
        next.normal = BurgersChannel::carrying(p.normal, s.normal, 0.0, dt);
        next.gap = BurgersChannel::increment_for(p.normal, s.normal, 0.0, dt) - du_n;   // > 0: F' < 0 above
    }
    const BurgersChannel::State<Vec3> shear_before = next.shear;
    next.shear = BurgersChannel::update<Vec3>(p.shear, shear_before, Vec3(-dt * g.shear_velocity()), dt);
    const double f_n = next.normal.force;
    const double f_s_max = p.mu * f_n;                            // Coulomb slip, theory.md §1.2
    const double f_s_norm = next.shear.force.norm();
    if (f_s_norm > f_s_max) {                                     // the Kelvin element feels the carried force
        r.sliding = true;
        const Vec3 carried = f_s_norm > 0.0 ? Vec3(next.shear.force * (f_s_max / f_s_norm)) : Vec3::Zero();
        next.shear = BurgersChannel::carrying<Vec3>(p.shear, shear_before, carried, dt);
    }
    r.state = next;
    r.force_n = f_n;
    r.force_on_a = -f_n * g.normal + next.shear.force;
    r.active = true;
    return r;
}

inline std::vector<Problem> BurgersContact::check(const Params& p)
{
    std::vector<Problem> out = BurgersChannel::check(p.normal, "normal.");
    auto more = BurgersChannel::check(p.shear, "shear.");
    out.insert(out.end(), more.begin(), more.end());
    if (!(p.mu >= 0.0) || !std::isfinite(p.mu))
        out.push_back({"mu", format_number(p.mu), "must be >= 0 and finite [-]"});
    return out;
}

static_assert(ContactLaw<BurgersContact>);

}  // namespace adem
