#include "support/law_support.hpp"

#include "core/gsl_handle.hpp"

#include <gsl/gsl_integration.h>
#include <memory>
#include <numbers>

namespace adem::test {

PairKinematics two_ball_step(const TwoBalls& balls, const TwoBallIncrements& inc, int k, double dt)
{
    const Vec3& n = balls.normal;
    const Vec3& t = balls.tangent;
    PairKinematics out;
    out.a.centre = -(k * inc.stretch) * n;
    out.b.centre = balls.distance() * n;
    out.a.velocity = -(inc.stretch / dt) * n;
    // Arms at step k, as the geometry will compute them (theory.md §0.2).
    const ContactGeometry g = geometry_of(out, balls.r_a, balls.r_b);
    const double ratio = g.branch_a.norm() / g.branch_b.norm();   // rho_a / rho_b
    const Vec3 bend_a = (inc.bending / dt / (1.0 + ratio)) * t;    // theory.md §3 case (c)
    out.a.spin = ((inc.co_rotation + inc.a_rotation) / dt) * t + (inc.twist / dt) * n + bend_a;
    out.b.spin = (inc.co_rotation / dt) * t - ratio * bend_a;
    return out;
}

PairKinematics rigid_rotation_step(const Vec3& x_a0, const Vec3& x_b0, const Vec3& centre,
                                   const Vec3& omega, int k, double dt)
{
    const double w = omega.norm();
    const Eigen::AngleAxisd rot(k * w * dt, omega / w);
    PairKinematics out;
    out.a.centre = centre + rot * (x_a0 - centre);
    out.b.centre = centre + rot * (x_b0 - centre);
    out.a.velocity = omega.cross(out.a.centre - centre);
    out.b.velocity = omega.cross(out.b.centre - centre);
    out.a.spin = omega;
    out.b.spin = omega;
    return out;
}

void plane_basis(const Vec3& n, Vec3& e1, Vec3& e2)
{
    e1 = n.unitOrthogonal();
    e2 = n.cross(e1);
}

std::vector<DiskPoint> disk_points(double radius, const Vec3& normal, int radial, int angular)
{
    const GslHandle<gsl_integration_glfixed_table> table =
        gsl_owned(gsl_integration_glfixed_table_alloc(static_cast<std::size_t>(radial)), gsl_integration_glfixed_table_free);
    Vec3 e1, e2;
    plane_basis(normal, e1, e2);
    std::vector<DiskPoint> out;
    const double d_angle = 2.0 * std::numbers::pi / angular;
    for (int i = 0; i < radial; ++i) {
        double r, w;
        gsl_integration_glfixed_point(0.0, radius, static_cast<std::size_t>(i), &r, &w, table.get());
        for (int j = 0; j < angular; ++j) {
            const double angle = (j + 0.5) * d_angle;
            out.push_back({r * (std::cos(angle) * e1 + std::sin(angle) * e2), w * r * d_angle});   // dA = r dr dangle
        }
    }
    return out;
}

namespace {
template <class T, class F>
T disk_quadrature(double radius, const Vec3& normal, const F& f, int radial_points, int angular_points, T zero)
{
    T sum = zero;
    for (const DiskPoint& q : disk_points(radius, normal, radial_points, angular_points)) sum += q.weight * f(q.p);
    return sum;
}
}  // namespace

double disk_integral(double radius, const Vec3& normal, const std::function<double(const Vec3&)>& f,
                     int radial_points, int angular_points)
{
    return disk_quadrature<double>(radius, normal, f, radial_points, angular_points, 0.0);
}

Vec3 disk_integral_vec(double radius, const Vec3& normal, const std::function<Vec3(const Vec3&)>& f,
                       int radial_points, int angular_points)
{
    return disk_quadrature<Vec3>(radius, normal, f, radial_points, angular_points, Vec3::Zero());
}

}  // namespace adem::test
