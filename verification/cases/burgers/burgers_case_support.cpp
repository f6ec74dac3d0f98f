// cases/burgers/burgers_case_support.cpp -- see burgers_case_support.hpp.
#include "cases/burgers/burgers_case_support.hpp"

#include <algorithm>
#include <cmath>

namespace adem::verify::burgers {

BurgersChannel::Params params_of(const Constants& c) { return {c.k_maxwell, c.c_maxwell, c.k_kelvin, c.c_kelvin}; }
double tau_m(const Constants& c) { return c.c_maxwell / c.k_maxwell; }
double tau_k(const Constants& c) { return c.c_kelvin / c.k_kelvin; }
Constants scaled(const Constants& c, double f) { return {c.k_maxwell * f, c.c_maxwell * f, c.k_kelvin * f, c.c_kelvin * f}; }

BurgersFibre mastic_fibres(double r_sum)
{
    return {mastic_e1 / r_sum, mastic_eta1 / r_sum, mastic_e2 / r_sum, mastic_eta2 / r_sum};
}

Constants per_area(const BurgersFibre& f) { return {f.k_maxwell, f.c_maxwell, f.k_kelvin, f.c_kelvin}; }

double observed_order(double coarse, double fine) { return std::log2(coarse / fine); }

std::vector<double> channel_forces(const BurgersChannel::Params& p, ChannelState s, const std::function<double(int)>& du,
                                   int n, double dt)
{
    std::vector<double> out;
    out.reserve(n);
    for (int k = 1; k <= n; ++k) {
        s = BurgersChannel::update(p, s, du(k), dt);
        out.push_back(s.force);
    }
    return out;
}

CreepHistory channel_creep(const Constants& c, double f0, int n, double dt)
{
    const BurgersChannel::Params p = params_of(c);
    ChannelState s{f0, 0.0};
    double u = f0 / c.k_maxwell;
    CreepHistory out;
    out.u.reserve(n);
    out.force.reserve(n);
    for (int k = 1; k <= n; ++k) {
        const double du = BurgersChannel::increment_for(p, s, f0, dt);
        s = BurgersChannel::update(p, s, du, dt);
        u += du;
        out.u.push_back(u);
        out.force.push_back(s.force);
    }
    return out;
}

double ramp_bound(const Constants& c, double v, double dt)
{
    const oracle::RelaxationSpectrum s = oracle::relaxation_spectrum(c);
    return std::abs(v) * (s.w1 * std::pow(s.r1 * dt, 2) + s.w2 * std::pow(s.r2 * dt, 2)) / 12.0;
}

double load_unload_force(const Constants& c, double v, double t1, double t)
{
    return t <= t1 ? oracle::ramp_force(c, v, t) : oracle::ramp_unload_force(c, v, t1, t);
}

double zero_crossing(const std::vector<double>& t, const std::vector<double>& f, std::size_t from)
{
    for (std::size_t k = std::max<std::size_t>(from, 1); k < f.size(); ++k)
        if (f[k - 1] > 0.0 && f[k] <= 0.0) return t[k - 1] + (t[k] - t[k - 1]) * f[k - 1] / (f[k - 1] - f[k]);
    return std::numeric_limits<double>::quiet_NaN();
}

World two_balls(double r_a, double r_b, double gap, double density)
{
    World w;
    Material m;
    m.name = "stone";
    m.density = density;
    m.contact_modulus = 1e9;   // E_c [Pa]
    m.stiffness_ratio = 2.0;   // n [-]
    m.friction = 0.5;          // [-]
    w.materials.push_back(m);
    w.balls.push_back(make_ball(Vec3::Zero(), r_a, density, 0));
    w.balls.push_back(make_ball(Vec3(r_a + r_b + gap, 0, 0), r_b, density, 0));
    w.ball_ball_law = BallBallLaw::none;
    return w;
}

World bonded_balls(double r_a, double r_b, double density, const BurgersFibre& f, double n_b, double lambda,
                   double sigma_c, double tau_c)
{
    World w = two_balls(r_a, r_b, 0.0, density);
    BallPair<BurgersBond> bond;
    bond.a = 0, bond.b = 1;
    bond.params = burgers_bond_params(f, n_b, lambda, r_a, r_b, sigma_c, tau_c);
    w.burgers_bonds.push_back(bond);
    return w;
}

}  // namespace adem::verify::burgers
