#include "support/burgers_support.hpp"

#include <cmath>
#include <gsl/gsl_integration.h>
#include <numbers>

namespace adem::test {

Eigen::Matrix2d burgers_jacobian(const BurgersConstants& c)
{
    Eigen::Matrix2d j;   // theory.md §5.1, y = (F, u_k)
    j << -c.k_m * (1.0 / c.c_m + 1.0 / c.c_k), c.k_m * c.k_k / c.c_k,
         1.0 / c.c_k, -c.k_k / c.c_k;
    return j;
}

Eigen::Vector2d trapezoid_step(const BurgersConstants& c, const Eigen::Vector2d& y, double du, double dt)
{
    const Eigen::Matrix2d j = burgers_jacobian(c);
    const Eigen::Matrix2d id = Eigen::Matrix2d::Identity();
    const Eigen::Vector2d rhs = (id + 0.5 * dt * j) * y + Eigen::Vector2d(c.k_m * du, 0.0);
    return (id - 0.5 * dt * j).fullPivLu().solve(rhs);
}

Eigen::Matrix2d update_matrix(const BurgersChannel::Params& p, double dt)
{
    Eigen::Matrix2d m;
    const BurgersChannel::State<double> e_f{1.0, 0.0}, e_k{0.0, 1.0};
    const BurgersChannel::State<double> a = BurgersChannel::update(p, e_f, 0.0, dt);
    const BurgersChannel::State<double> b = BurgersChannel::update(p, e_k, 0.0, dt);
    m << a.force, b.force, a.u_kelvin, b.u_kelvin;
    return m;
}

Eigen::Vector2d trapezoid_eigenvalues(const BurgersClosedForm& f, double dt)
{
    auto rho = [&](double r) { return (1.0 - 0.5 * r * dt) / (1.0 + 0.5 * r * dt); };   // theory.md §5.4
    return {rho(f.r1), rho(f.r2)};
}

std::vector<double> channel_forces(const BurgersChannel::Params& p, BurgersChannel::State<double> s,
                                   const std::function<double(int)>& du, int steps, double dt)
{
    std::vector<double> out;
    out.reserve(static_cast<std::size_t>(steps));
    for (int k = 1; k <= steps; ++k) {
        s = BurgersChannel::update(p, s, du(k), dt);
        out.push_back(s.force);
    }
    return out;
}

PairKinematics two_ball_kinematics(const TwoBalls& balls, double total_stretch, const TwoBallIncrements& inc,
                                   double dt)
{
    const Vec3& n = balls.normal;
    const Vec3& t = balls.tangent;
    PairKinematics out;
    out.a.centre = -total_stretch * n;
    out.b.centre = balls.distance() * n;
    out.a.velocity = -(inc.stretch / dt) * n;
    const ContactGeometry g = geometry_of(out, balls.r_a, balls.r_b);
    const double ratio = g.branch_a.norm() / g.branch_b.norm();    // rho_a / rho_b
    const Vec3 bend_a = (inc.bending / dt / (1.0 + ratio)) * t;     // theory.md §3 case (c)
    out.a.spin = ((inc.co_rotation + inc.a_rotation) / dt) * t + (inc.twist / dt) * n + bend_a;
    out.b.spin = (inc.co_rotation / dt) * t - ratio * bend_a;
    return out;
}


}  // namespace adem::test
