// laws/linear_contact.hpp -- linear contact with Coulomb slip (seed Eqs. 1, 3;
// theory.md §1).
//
//   normal (total form):  F_n = K_n U_n while U_n > 0 (compression positive)
//   shear (incremental):  F_s <- carry(F_s) - K_s du_s, then |F_s| <= mu F_n
//   carry: the exact rotation of theory.md §0.4 (default), or, as a scene option
//   ([contacts] shear_carry = "project"), the projection onto the new plane that LAMMPS's
//   gran/hooke/history uses: cheaper, not objective (theory.md §0.4, last paragraph).
//   K_n, K_s: the two bodies' springs k_n = 4 R E_c, k_s = k_n / n (seed Eqs. 1, 3) in
//   series (PFC's rule, theory.md §1.1); a wall carries its own k_n^w, k_s^w (infinite = rigid).
// State: the shear force on a, in the plane of the stored normal. Separation
// (U_n <= 0) drops all memory. Valid for small overlaps (U_n << R).
#pragma once
#include "laws/law.hpp"

namespace adem {

struct LinearContact {
    struct Params {
        double k_n = 0.0;   // contact normal stiffness, series of both bodies  [N/m]
        double k_s = 0.0;   // contact shear stiffness, series of both bodies   [N/m]
        double mu = 0.0;    // friction coefficient: min(f_a, f_b) or min(f, f_w) [-]
    };
    struct State {
        Vec3 shear_force = Vec3::Zero();   // on a, in the plane normal to `normal`   [N]
        Vec3 normal = Vec3::Zero();        // plane of shear_force; zero: no memory   [-]
    };
    struct Result {
        State state;
        Vec3 force_on_a = Vec3::Zero();    // [N]
        Vec3 couple_on_a = Vec3::Zero();   // always zero for this law               [N m]
        double force_n = 0.0;              // normal force, compression positive      [N]
        bool sliding = false;
        bool active = false;               // U_n > 0
    };

    // How the stored shear force follows the contact plane (theory.md §0.4).
    enum class Carry { rotate, project };

    template <Carry carry = Carry::rotate>
    static Result update(const Params& p, const State& s, const ContactGeometry& g, double dt);
    static std::vector<Problem> check(const Params& p);
    static PairStiffness stiffness(const Params& p) { return {p.k_n, p.k_s, 0.0, 0.0}; }
    // The force of the last update: F_n = K_n U_n (total form) and the stored F_s.
    static ContactForce force(const Params& p, const State& s, double overlap)
    {
        if (overlap <= 0.0) return {};
        return {p.k_n * overlap, s.shear_force};
    }
    static double stored_energy(const Params& p, const State& s, double overlap);
    static double stored_energy(const Params& p, const State& s) { return stored_energy(p, s, 0.0); }
};

// Per-body contact springs of one ball (seed Eqs. 1, 3): k_n = 4 R E_c, k_s = k_n / n.
struct BallSprings {
    double k_n = 0.0;   // [N/m]
    double k_s = 0.0;   // [N/m]
    double friction = 0.0;   // f [-]
};
inline BallSprings ball_springs(double radius, double contact_modulus, double stiffness_ratio,
                                double friction)
{
    const double k_n = 4.0 * radius * contact_modulus;   // seed Eq. 1
    return {k_n, k_n / stiffness_ratio, friction};        // seed Eq. 3
}
// The pair's parameters: springs in series (PFC's rule, theory.md §1.1), smaller friction (theory.md §1.2).
inline LinearContact::Params linear_contact_params(const BallSprings& a, const BallSprings& b)
{
    return {series(a.k_n, b.k_n), series(a.k_s, b.k_s), std::min(a.friction, b.friction)};
}

template <LinearContact::Carry carry>
inline LinearContact::Result
LinearContact::update(const Params& p, const State& s, const ContactGeometry& g, double dt)
{
    Result r;
    if (g.overlap <= 0.0) return r;                               // apart: no force, no memory
    const double f_n = p.k_n * g.overlap;                         // theory.md §1.2 (normal, total form)
    Vec3 f_s = Vec3::Zero();
    if (!s.normal.isZero()) {                                     // theory.md §0.4
        if constexpr (carry == Carry::rotate) f_s = carried_into_plane(s.shear_force, s.normal, g.normal, g.mean_spin_n * dt);
        else f_s = s.shear_force - s.shear_force.dot(g.normal) * g.normal;
    }
    f_s -= p.k_s * dt * g.shear_velocity();                       // theory.md §1.2 (shear increment)
    const double f_s_max = p.mu * f_n;                            // Coulomb slip, theory.md §1.2
    const double f_s_norm = f_s.norm();
    if (f_s_norm > f_s_max) {
        r.sliding = true;
        f_s = f_s_norm > 0.0 ? Vec3(f_s * (f_s_max / f_s_norm)) : Vec3::Zero();
    }
    r.state = {f_s, g.normal};
    r.force_n = f_n;
    r.force_on_a = -f_n * g.normal + f_s;
    r.active = true;
    return r;
}

inline double LinearContact::stored_energy(const Params& p, const State& s, double overlap)
{
    double e = overlap > 0.0 ? 0.5 * p.k_n * overlap * overlap : 0.0;
    if (p.k_s > 0.0) e += 0.5 * s.shear_force.squaredNorm() / p.k_s;
    return e;
}

inline std::vector<Problem> LinearContact::check(const Params& p)
{
    std::vector<Problem> out;
    // a rigid wall enters through series(), so the pair's springs are always finite
    if (!(p.k_n > 0.0) || !std::isfinite(p.k_n))
        out.push_back({"k_n", format_number(p.k_n), "must be > 0 and finite [N/m]"});
    if (!(p.k_s > 0.0) || !std::isfinite(p.k_s))
        out.push_back({"k_s", format_number(p.k_s), "must be > 0 and finite [N/m]"});
    if (!(p.mu >= 0.0) || !std::isfinite(p.mu))
        out.push_back({"mu", format_number(p.mu), "must be >= 0 and finite [-]"});
    return out;
}

static_assert(ContactLaw<LinearContact>);

}  // namespace adem
