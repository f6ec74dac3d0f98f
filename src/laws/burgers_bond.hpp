// laws/burgers_bond.hpp -- the modified Burger's bond (seed §2.3 after Cai et al.;
// theory.md §6): a bond disk like the parallel bond (seed Eqs. 5, 8; theory.md §2.1)
// whose per-area fibres follow a Burger's law, integrated over the disk into four
// channels (BurgersChannel, theory.md §5):
//   normal   input  du_n          output F_n (compression +)   K, C scaled by A
//   shear    input -du_s          output F_s (in plane)         /n_b, scaled by A
//   twist    input -dtheta_n      output M_n                    /n_b, scaled by J
//   bending  input -dtheta_s      output M_s (in plane)         scaled by I
// Per-area parameters k_mn, c_mn, k_kn, c_kn [Pa/m, Pa s/m]; shear ones by one
// normal-to-shear ratio n_b (theory.md §6.1-6.2). In-plane vectors (F_s, u_k of shear,
// M_s, theta_k of bending) are carried into the new plane every step (theory.md §0.4).
// Breakage by seed Eqs. 6-7 on the Burger's loads; after it the pair goes on under
// the contact law, all channel states discarded (theory.md §6.3).
// Elastic limit (c_mn, c_kn -> inf) = parallel bond with K_nb = k_mn, K_sb = k_mn/n_b.
#pragma once
#include "laws/bond_disk.hpp"
#include "laws/burgers_channel.hpp"
#include "laws/law.hpp"

namespace adem {

struct BurgersBond {
    struct Params {
        BurgersChannel::Params normal, shear, twist, bending;   // integrated over the disk
        double radius = 0.0;    // R_bar [m]
        double area = 0.0;      // A [m^2]
        double inertia = 0.0;   // I [m^4]
        double polar = 0.0;     // J [m^4]
        double sigma_c = 0.0;   // tensile strength [Pa]
        double tau_c = 0.0;     // shear strength [Pa]
    };
    struct State {
        BurgersChannel::State<double> normal;    // F_n [N], u_k [m]
        BurgersChannel::State<Vec3> shear;       // F_s [N], u_k [m] in plane
        BurgersChannel::State<double> twist;     // M_n [N m], theta_k [rad]
        BurgersChannel::State<Vec3> bending;     // M_s [N m], theta_k [rad] in plane
        Vec3 normal_dir = Vec3::Zero();          // plane of the stored vectors; zero: new
    };
    struct Result {
        State state;
        Vec3 force_on_a = Vec3::Zero();    // [N]
        Vec3 couple_on_a = Vec3::Zero();   // M_n n + M_s [N m]
        double sigma_max = 0.0;            // seed Eq. 6 [Pa]
        double tau_max = 0.0;              // seed Eq. 7 [Pa]
        bool broken = false;
        BreakMode mode = BreakMode::none;
    };

    static Result update(const Params& p, const State& s, const ContactGeometry& g, double dt);
    static std::vector<Problem> check(const Params& p);
    static PairStiffness stiffness(const Params& p)   // instantaneous springs K_m (theory.md §7.3)
    {
        return {p.normal.k_maxwell, p.shear.k_maxwell, p.bending.k_maxwell, p.twist.k_maxwell};
    }
    static BondLoads loads(const State& s)
    {
        return {s.normal.force, s.shear.force, s.twist.force, s.bending.force};
    }
    static double sigma_max(const Params& p, const State& s)
    {
        return rim_sigma_max(p.area, p.inertia, p.radius, s.normal.force, s.bending.force);
    }
    static double tau_max(const Params& p, const State& s)
    {
        return rim_tau_max(p.area, p.polar, p.radius, s.shear.force, s.twist.force);
    }
    static double stored_energy(const Params& p, const State& s)
    {
        return BurgersChannel::stored_energy(p.normal, s.normal.force * s.normal.force, s.normal.u_kelvin * s.normal.u_kelvin)
             + BurgersChannel::stored_energy(p.shear, s.shear.force.squaredNorm(), s.shear.u_kelvin.squaredNorm())
             + BurgersChannel::stored_energy(p.twist, s.twist.force * s.twist.force, s.twist.u_kelvin * s.twist.u_kelvin)
             + BurgersChannel::stored_energy(p.bending, s.bending.force.squaredNorm(), s.bending.u_kelvin.squaredNorm());
    }
};

// Per-area Burger's constants of the normal fibres [Pa/m, Pa s/m] (theory.md §6.2).
struct BurgersFibre {
    double k_maxwell = 0.0;   // k_mn [Pa/m]
    double c_maxwell = 0.0;   // c_mn [Pa s/m]
    double k_kelvin = 0.0;    // k_kn [Pa/m]
    double c_kelvin = 0.0;    // c_kn [Pa s/m]
};

// The bond of one pair: the disk of seed Eqs. 5, 8, channels of theory.md §6.1.
inline BurgersBond::Params burgers_bond_params(const BurgersFibre& f, double shear_ratio, double radius_multiplier,
                                               double r_a, double r_b, double sigma_c, double tau_c)
{
    BurgersBond::Params p;
    const BondDisk disk = bond_disk(radius_multiplier, r_a, r_b);   // seed Eqs. 5, 8
    p.radius = disk.radius;
    p.area = disk.area;
    p.inertia = disk.inertia;
    p.polar = disk.polar;
    auto scaled = [](const BurgersFibre& q, double factor) {
        return BurgersChannel::Params{q.k_maxwell * factor, q.c_maxwell * factor, q.k_kelvin * factor, q.c_kelvin * factor};
    };
    p.normal = scaled(f, p.area);                             // theory.md §6.1 table
    p.shear = scaled(f, p.area / shear_ratio);
    p.twist = scaled(f, p.polar / shear_ratio);
    p.bending = scaled(f, p.inertia);
    p.sigma_c = sigma_c;
    p.tau_c = tau_c;
    return p;
}

inline BurgersBond::Result
BurgersBond::update(const Params& p, const State& s, const ContactGeometry& g, double dt)
{
    Result r;
    const Vec3& n = g.normal;
    State next = s;
    if (!s.normal_dir.isZero()) {                             // theory.md §0.4, both vectors of each channel
        const PlaneCarry carry(s.normal_dir, n, g.mean_spin_n * dt);
        next.shear.force = carry(s.shear.force);
        next.shear.u_kelvin = carry(s.shear.u_kelvin);
        next.bending.force = carry(s.bending.force);
        next.bending.u_kelvin = carry(s.bending.u_kelvin);
    }
    next.normal_dir = n;
    const StepIncrements d = step_increments(g, dt);          // theory.md §0.3, approach > 0

    next.normal = BurgersChannel::update(p.normal, next.normal, d.du_n, dt);      // theory.md §6.1
    next.shear = BurgersChannel::update<Vec3>(p.shear, next.shear, Vec3(-d.du_s), dt);
    next.twist = BurgersChannel::update(p.twist, next.twist, -d.dtheta_n, dt);
    next.bending = BurgersChannel::update<Vec3>(p.bending, next.bending, Vec3(-d.dtheta_s), dt);

    r.sigma_max = rim_sigma_max(p.area, p.inertia, p.radius, next.normal.force, next.bending.force);   // seed Eq. 6
    r.tau_max = rim_tau_max(p.area, p.polar, p.radius, next.shear.force, next.twist.force);            // seed Eq. 7
    r.mode = break_mode(r.sigma_max, r.tau_max, p.sigma_c, p.tau_c);
    if (r.mode != BreakMode::none) {                          // theory.md §6.3
        r.broken = true;
        r.state = {};
        return r;
    }
    r.state = next;
    r.force_on_a = -next.normal.force * n + next.shear.force;
    r.couple_on_a = next.twist.force * n + next.bending.force;
    return r;
}

inline std::vector<Problem> BurgersBond::check(const Params& p)
{
    std::vector<Problem> out;
    for (auto [name, ch] : {std::pair{"normal.", &p.normal}, std::pair{"shear.", &p.shear},
                            std::pair{"twist.", &p.twist}, std::pair{"bending.", &p.bending}}) {
        auto more = BurgersChannel::check(*ch, name);
        out.insert(out.end(), more.begin(), more.end());
    }
    if (!(p.radius > 0.0)) out.push_back({"radius", format_number(p.radius), "must be > 0 [m]"});
    if (!(p.area > 0.0)) out.push_back({"area", format_number(p.area), "must be > 0 [m^2]"});   // divisors of seed Eqs. 6-7
    if (!(p.inertia > 0.0)) out.push_back({"inertia", format_number(p.inertia), "must be > 0 [m^4]"});
    if (!(p.polar > 0.0)) out.push_back({"polar", format_number(p.polar), "must be > 0 [m^4]"});
    if (!(p.sigma_c > 0.0)) out.push_back({"sigma_c", format_number(p.sigma_c), "must be > 0 [Pa]"});
    if (!(p.tau_c > 0.0)) out.push_back({"tau_c", format_number(p.tau_c), "must be > 0 [Pa]"});
    return out;
}

static_assert(BondLaw<BurgersBond>);

}  // namespace adem
