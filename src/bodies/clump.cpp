#include "bodies/clump.hpp"

#include "core/check.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <numbers>

namespace adem {

Clump make_clump(std::vector<Ball>& balls, const std::vector<BallId>& pebbles, int index)
{
    require(!pebbles.empty(), "a clump needs at least one pebble");
    Clump c;
    c.pebbles = pebbles;
    for (BallId p : pebbles) {
        require(p >= 0 && p < static_cast<BallId>(balls.size()), "clump pebble is not a ball");
        require(balls[p].clump < 0, "a ball belongs to two clumps");
        c.mass += balls[p].mass;
        c.position += balls[p].mass * balls[p].position;
    }
    c.position /= c.mass;
    Mat3 inertia = Mat3::Zero();   // about X, space frame; parallel-axis theorem (theory.md §7.2)
    for (BallId p : pebbles) {
        const Ball& b = balls[p];
        const Vec3 r = b.position - c.position;
        inertia += b.inertia * Mat3::Identity() + b.mass * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
    }
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(inertia);
    require(eig.info() == Eigen::Success && eig.eigenvalues().minCoeff() > 0.0, "clump inertia is degenerate");
    Mat3 axes = eig.eigenvectors();   // columns: principal axes, ascending moments
    if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
    c.body_inertia = eig.eigenvalues();
    c.orientation = Quat(axes).normalized();
    const Mat3 r = c.orientation.toRotationMatrix();
    for (BallId p : pebbles) {
        c.body_offsets.push_back(r.transpose() * (balls[p].position - c.position));
        balls[p].clump = index;
        balls[p].fixed = false;
    }
    place_pebbles(c, balls);
    return c;
}

void place_pebbles(const Clump& c, std::vector<Ball>& balls)
{
    const Mat3 r = c.orientation.toRotationMatrix();
    for (std::size_t k = 0; k < c.pebbles.size(); ++k) {
        Ball& b = balls[c.pebbles[k]];
        const Vec3 arm = r * c.body_offsets[k];
        b.position = c.position + arm;                 // theory.md §7.2 step 4
        b.velocity = c.velocity + c.spin.cross(arm);
        b.spin = c.spin;
        b.orientation = c.orientation;
    }
}

void set_clump_motion(Clump& c, std::vector<Ball>& balls, const Vec3& velocity, const Vec3& spin)
{
    c.velocity = velocity;
    c.spin = spin;
    c.angular_momentum = clump_angular_momentum_of(c.orientation, c.body_inertia, spin);
    place_pebbles(c, balls);
}

TwoBallShape two_ball_shape(double sphere_radius, double aspect_ratio)
{
    require(sphere_radius > 0.0 && aspect_ratio >= 1.0, "two-ball clump: need R > 0 and aspect ratio >= 1");
    constexpr double pi = std::numbers::pi;
    const double a = aspect_ratio;
    // Union volume of two balls r at d = 2 r (a - 1): 2 (4/3 pi r^3) - lens, with the lens
    // pi (4 r + d)(2 r - d)^2 / 12 = (2/3) pi r^3 (a + 1)(2 - a)^2 while they overlap (a < 2).
    const double lens = a < 2.0 ? 2.0 / 3.0 * pi * (a + 1.0) * (2.0 - a) * (2.0 - a) : 0.0;   // / r^3
    const double union_per_r3 = 8.0 / 3.0 * pi - lens;
    TwoBallShape s;
    s.radius = sphere_radius * std::cbrt(4.0 / 3.0 * pi / union_per_r3);
    s.distance = 2.0 * s.radius * (a - 1.0);
    s.density_factor = union_per_r3 / (8.0 / 3.0 * pi);
    return s;
}

int add_two_ball_clump(std::vector<Ball>& balls, std::vector<Clump>& clumps, const Vec3& centre,
                       double sphere_radius, double aspect_ratio, const Quat& orientation, double density,
                       int material)
{
    const TwoBallShape s = two_ball_shape(sphere_radius, aspect_ratio);
    const Vec3 half = orientation * Vec3(0.5 * s.distance, 0.0, 0.0);
    const auto first = static_cast<BallId>(balls.size());
    balls.push_back(make_ball(centre - half, s.radius, density * s.density_factor, material));
    balls.push_back(make_ball(centre + half, s.radius, density * s.density_factor, material));
    const int index = static_cast<int>(clumps.size());
    clumps.push_back(make_clump(balls, {first, first + 1}, index));
    return index;
}

}  // namespace adem
