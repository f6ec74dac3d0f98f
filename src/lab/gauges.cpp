// lab/gauges.cpp -- specimen measurements (see gauges.hpp for the definitions).
#include "lab/gauges.hpp"

#include <algorithm>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace adem {

namespace {

double radial_distance(const Vec3& x, const Vec3& axis_point)
{
    return std::hypot(x.x() - axis_point.x(), x.y() - axis_point.y());
}

}  // namespace

std::vector<char> held_balls(const World& w)
{
    std::vector<char> held(w.balls.size(), 0);
    for_each_bond_set(w, [&](const auto& set) {
        for (const auto& b : set) held[b.a] = held[b.b] = 1;
    });
    auto touching = [&](BallId a, BallId b) {
        return (w.balls[b].position - w.balls[a].position).norm() < w.balls[a].radius + w.balls[b].radius;
    };
    for_each_contact_set(w, [&](const auto& set) {
        for (const auto& c : set)
            if (touching(c.a, c.b)) held[c.a] = held[c.b] = 1;
    });
    return held;
}

SpecimenGauges specimen_gauges(const World& w)
{
    SpecimenGauges g;
    for (int k = 0; k < static_cast<int>(w.walls.size()); ++k) {
        const Wall& wall = w.walls[k];
        if (wall.kind != Wall::Kind::plane) continue;
        if (wall.direction.z() > 1.0 - 1e-12 && g.bottom < 0) g.bottom = k;
        if (wall.direction.z() < -1.0 + 1e-12 && g.top < 0) g.top = k;
    }
    if (g.bottom < 0 || g.top < 0)
        throw std::invalid_argument("specimen gauges: need a bottom platen (plane, normal +z) and a top platen "
                                    "(plane, normal -z)");
    if (w.balls.empty()) throw std::invalid_argument("specimen gauges: the specimen has no balls");
    g.height0 = w.walls[g.top].point.z() - w.walls[g.bottom].point.z();
    Vec3 centroid = Vec3::Zero();
    double d_max = 0.0;
    for (const Ball& b : w.balls) {
        centroid += b.position;
        d_max = std::max(d_max, 2.0 * b.radius);
    }
    g.axis_point = centroid / static_cast<double>(w.balls.size());
    for (const Ball& b : w.balls) g.radius0 = std::max(g.radius0, radial_distance(b.position, g.axis_point) + b.radius);
    g.area0 = std::numbers::pi * g.radius0 * g.radius0;
    // Balls held by nothing (no bond, no touching contact) are not part of the specimen's
    // surface: an undamped loose ball drifts at its own speed and would bias the fit.
    const std::vector<char> held = held_balls(w);
    for (BallId i = 0; i < static_cast<BallId>(w.balls.size()); ++i) {
        const double r0 = radial_distance(w.balls[i].position, g.axis_point);
        if (r0 >= g.radius0 - d_max && held[i]) {
            g.shell.push_back(i);
            g.shell_r0.push_back(r0);
        }
    }
    return g;
}

double axial_strain(const World& w, const SpecimenGauges& g)
{
    const double h = w.walls[g.top].point.z() - w.walls[g.bottom].point.z();
    return (g.height0 - h) / g.height0;
}

double platen_stress(const World& w, const SpecimenGauges& g, int wall)
{
    // Wall::force is the balls' push on the wall: -z on the bottom, +z on the top.
    const double f = wall == g.top ? w.walls[wall].force.z() : -w.walls[wall].force.z();
    return f / g.area0;
}

double axial_stress(const World& w, const SpecimenGauges& g)
{
    return 0.5 * (platen_stress(w, g, g.top) + platen_stress(w, g, g.bottom));
}

double radial_strain(const World& w, const SpecimenGauges& g)
{
    const std::vector<char> held = held_balls(w);   // a ball broken free leaves the gauge
    double num = 0.0, den = 0.0;
    for (std::size_t k = 0; k < g.shell.size(); ++k) {
        if (!held[g.shell[k]]) continue;
        const double r = radial_distance(w.balls[g.shell[k]].position, g.axis_point);
        num += (r - g.shell_r0[k]) * g.shell_r0[k];
        den += g.shell_r0[k] * g.shell_r0[k];
    }
    return den > 0.0 ? num / den : 0.0;
}

double platen_stiffness(const World& w, int k)
{
    double sum = 0.0;
    for (const auto& c : w.wall_contacts) {
        if (c.wall != k) continue;
        double h;
        Vec3 normal;
        w.walls[k].surface(w.balls[c.ball].position, h, normal);
        if (h < w.balls[c.ball].radius) sum += c.params.k_n;
    }
    return sum;
}

int wall_named(const World& w, const std::string& name)
{
    for (int k = 0; k < static_cast<int>(w.walls.size()); ++k)
        if (w.walls[k].name == name) return k;
    return -1;
}

}  // namespace adem
