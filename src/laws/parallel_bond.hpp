// laws/parallel_bond.hpp -- linear parallel bond (Potyondy & Cundall 2004;
// seed Eqs. 2, 4-8; theory.md §2).
//
// A disk of radius R_bar = lambda min(R_a, R_b) (seed Eq. 5) centred at the
// contact point, made of per-area springs K_nb = E_bar / (R_a + R_b) (seed Eq. 2)
// and K_sb = K_nb / n_bar (seed Eq. 4). Integrated over the disk (A, I, J):
//   dF_n = +K_nb A du_n     (du_n > 0 is approach; F_n > 0 compression; K_nb A: seed Eq. 5)
//   dF_s = -K_sb A du_s     dM_n = -K_sb J dtheta_n     dM_s = -K_nb I dtheta_s
// Stored F_s, M_s are carried into the new contact plane first (theory.md §0.4).
// Rim stresses (seed Eqs. 6-7, moment factor 1):
//   sigma_max = -F_n/A + |M_s| R_bar / I   (tension positive)
//   tau_max   = |F_s|/A + |M_n| R_bar / J
// The bond breaks in the step where sigma_max >= sigma_c or tau_max >= tau_c;
// its loads vanish in that step and the pair goes on under the contact law.
// Acts in parallel with the linear contact (engine/step.cpp sums both).
// Valid for small relative rotations per step (increments are linear in dt).
#pragma once
#include "laws/bond_disk.hpp"
#include "laws/law.hpp"

namespace adem {

struct ParallelBond {
    struct Params {
        double k_n = 0.0;       // normal stiffness per area K_nb = E_bar/(R_a+R_b)  [Pa/m]
        double k_s = 0.0;       // shear stiffness per area K_sb = K_nb / n_bar      [Pa/m]
        double radius = 0.0;    // R_bar = lambda min(R_a, R_b)                        [m]
        double area = 0.0;      // A = pi R_bar^2                                      [m^2]
        double inertia = 0.0;   // I = pi R_bar^4 / 4                                  [m^4]
        double polar = 0.0;     // J = pi R_bar^4 / 2                                  [m^4]
        double sigma_c = 0.0;   // tensile strength                                    [Pa]
        double tau_c = 0.0;     // shear strength                                      [Pa]
    };
    struct State {
        double force_n = 0.0;                // normal force on a, compression positive [N]
        Vec3 force_s = Vec3::Zero();         // shear force on a, in plane of `normal`  [N]
        double moment_n = 0.0;               // twisting moment on a about `normal`     [N m]
        Vec3 moment_s = Vec3::Zero();        // bending moment on a, in plane           [N m]
        Vec3 normal = Vec3::Zero();          // plane of the stored vectors; zero: new  [-]
    };
    struct Result {
        State state;
        Vec3 force_on_a = Vec3::Zero();      // [N]
        Vec3 couple_on_a = Vec3::Zero();     // M_n n + M_s  [N m]
        double sigma_max = 0.0;              // seed Eq. 6, tension positive  [Pa]
        double tau_max = 0.0;                // seed Eq. 7                     [Pa]
        bool broken = false;
        BreakMode mode = BreakMode::none;
    };

    static Result update(const Params& p, const State& s, const ContactGeometry& g, double dt);
    static std::vector<Problem> check(const Params& p);
    static PairStiffness stiffness(const Params& p)
    {
        return {p.k_n * p.area, p.k_s * p.area, p.k_n * p.inertia, p.k_s * p.polar};
    }
    static double stored_energy(const Params& p, const State& s);
    static BondLoads loads(const State& s) { return {s.force_n, s.force_s, s.moment_n, s.moment_s}; }
    // Rim stresses of a load state (seed Eqs. 6-7).
    static double sigma_max(const Params& p, double force_n, const Vec3& moment_s)
    {
        return rim_sigma_max(p.area, p.inertia, p.radius, force_n, moment_s);
    }
    static double tau_max(const Params& p, const Vec3& force_s, double moment_n)
    {
        return rim_tau_max(p.area, p.polar, p.radius, force_s, moment_n);
    }
    static double sigma_max(const Params& p, const State& s) { return sigma_max(p, s.force_n, s.moment_s); }
    static double tau_max(const Params& p, const State& s) { return tau_max(p, s.force_s, s.moment_n); }
};

// Derived bond constants of one pair (seed Eqs. 2, 4, 5, 8; theory.md §2.1).
inline ParallelBond::Params parallel_bond_params(double modulus, double stiffness_ratio,
                                                 double radius_multiplier, double r_a, double r_b,
                                                 double sigma_c, double tau_c)
{
    ParallelBond::Params p;
    p.k_n = modulus / (r_a + r_b);                          // seed Eq. 2
    p.k_s = p.k_n / stiffness_ratio;                        // seed Eq. 4
    const BondDisk disk = bond_disk(radius_multiplier, r_a, r_b);
    p.radius = disk.radius;
    p.area = disk.area;
    p.inertia = disk.inertia;
    p.polar = disk.polar;
    p.sigma_c = sigma_c;
    p.tau_c = tau_c;
    return p;
}

inline ParallelBond::Result
ParallelBond::update(const Params& p, const State& s, const ContactGeometry& g, double dt)
{
    Result r;
    const Vec3& n = g.normal;
    State next = s;
    if (!s.normal.isZero()) {                               // theory.md §0.4: old plane -> new
        const PlaneCarry carry(s.normal, n, g.mean_spin_n * dt);
        next.force_s = carry(s.force_s);
        next.moment_s = carry(s.moment_s);
    }
    next.normal = n;
    const StepIncrements d = step_increments(g, dt);        // theory.md §0.3, approach > 0

    next.force_n += p.k_n * p.area * d.du_n;                // seed Eq. 5: K = K_nb A
    next.force_s -= p.k_s * p.area * d.du_s;                // theory.md §2.2 (shear, K_sb A)
    next.moment_n -= p.k_s * p.polar * d.dtheta_n;          // twisting on J
    next.moment_s -= p.k_n * p.inertia * d.dtheta_s;        // bending on I

    r.sigma_max = sigma_max(p, next.force_n, next.moment_s);
    r.tau_max = tau_max(p, next.force_s, next.moment_n);
    r.mode = break_mode(r.sigma_max, r.tau_max, p.sigma_c, p.tau_c);
    if (r.mode != BreakMode::none) {                        // theory.md §2.3: removed this step
        r.broken = true;
        r.state = {};
        return r;
    }
    r.state = next;
    r.force_on_a = -next.force_n * n + next.force_s;
    r.couple_on_a = next.moment_n * n + next.moment_s;
    return r;
}

inline double ParallelBond::stored_energy(const Params& p, const State& s)
{
    const PairStiffness k = stiffness(p);
    double e = 0.0;
    if (k.normal > 0.0) e += 0.5 * s.force_n * s.force_n / k.normal;
    if (k.shear > 0.0) e += 0.5 * s.force_s.squaredNorm() / k.shear;
    if (k.twisting > 0.0) e += 0.5 * s.moment_n * s.moment_n / k.twisting;
    if (k.bending > 0.0) e += 0.5 * s.moment_s.squaredNorm() / k.bending;
    return e;
}

inline std::vector<Problem> ParallelBond::check(const Params& p)
{
    std::vector<Problem> out;
    auto positive = [&](const char* field, double v, const char* unit) {
        if (!(v > 0.0) || !std::isfinite(v))
            out.push_back({field, format_number(v), std::string("must be > 0 and finite [") + unit + "]"});
    };
    positive("k_n", p.k_n, "Pa/m");
    positive("k_s", p.k_s, "Pa/m");
    positive("radius", p.radius, "m");
    positive("area", p.area, "m^2");        // divisors of seed Eqs. 6-7
    positive("inertia", p.inertia, "m^4");
    positive("polar", p.polar, "m^4");
    positive("sigma_c", p.sigma_c, "Pa");
    positive("tau_c", p.tau_c, "Pa");
    return out;
}

static_assert(BondLaw<ParallelBond>);

}  // namespace adem
