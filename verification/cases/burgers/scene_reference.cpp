// cases/burgers/scene_reference.cpp -- see scene_reference.hpp.
#include "cases/burgers/scene_reference.hpp"

#include "engine/schedule.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <variant>

namespace adem::verify {

namespace {

std::string vector_text(const Vec3& v)
{
    std::string s = "[";   // built up: GCC 12 warns (-Wrestrict, a false alarm) on "[" + std::string&&
    s += format_number(v.x()) + ", " + format_number(v.y()) + ", " + format_number(v.z()) + "]";
    return s;
}

std::string entry_path(const ScheduledChange& c) { return "schedule[" + std::to_string(c.entry) + "]"; }

}  // namespace

double BondReference::force_n(double t) const
{
    if (load == Load::creep) return -pull;
    if (reversal && t > *reversal) return oracle::ramp_unload_force(normal, rate, *reversal, t);
    return oracle::ramp_force(normal, rate, t);
}

double BondReference::stretch(double t) const
{
    if (load == Load::creep) return pull * oracle::creep_compliance(normal, t);
    if (reversal && t > *reversal) return rate * (t - 2.0 * *reversal);
    return -rate * t;
}

BondReference bond_reference(const Scene& s, BondReference::Load load, double dt)
{
    std::vector<Problem> problems;
    auto refuse = [&](std::string field, std::string value, std::string allowed) {
        problems.push_back({std::move(field), std::move(value), std::move(allowed)});
        throw InputError(s.path, problems);
    };
    const World& w = s.world;
    const auto is_burgers = [&](BallId a, BallId b) {
        return std::any_of(w.burgers_bonds.begin(), w.burgers_bonds.end(),
                           [&](const auto& x) { return x.a == a && x.b == b; });
    };
    if (s.output.track_bonds.empty() || !s.bonds || s.bonds->law != BondSpec::Law::burgers_bond ||
        !is_burgers(s.output.track_bonds.front().first, s.output.track_bonds.front().second))
        refuse("output.track_bonds", "", "the closed form needs a first tracked bond that is a burgers_bond");
    BondReference ref;
    ref.load = load;
    std::tie(ref.a, ref.b) = s.output.track_bonds.front();
    const Ball& a = w.balls[ref.a];
    const Ball& b = w.balls[ref.b];

    // theory.md §6.2: per-contact constants are the normal channel itself; a mastic's fibres
    // E/(R_a + R_b) are integrated over the disk A = pi (lambda min R)^2.
    if (const auto* c = std::get_if<PerContactBurgers>(&s.bonds->burgers)) {
        ref.normal = {c->k_maxwell, c->c_maxwell, c->k_kelvin, c->c_kelvin};
    } else {
        const MasticBurgers& m = std::get<MasticBurgers>(s.bonds->burgers);
        const double r_bar = s.bonds->radius_multiplier * std::min(a.radius, b.radius);
        const double area_over_length = std::numbers::pi * r_bar * r_bar / (a.radius + b.radius);
        ref.normal = {m.maxwell_modulus * area_over_length, m.maxwell_viscosity * area_over_length,
                      m.kelvin_modulus * area_over_length, m.kelvin_viscosity * area_over_length};
    }

    const Vec3 n = (b.position - a.position).normalized();   // theory.md §0.2: a -> b
    const std::string bond = "bond " + std::to_string(ref.a) + "-" + std::to_string(ref.b);
    Vec3 va = a.velocity, vb = b.velocity;
    for (const ScheduledChange& c : s.schedule.changes) {
        const bool has_a = std::find(c.balls.begin(), c.balls.end(), ref.a) != c.balls.end();
        const bool has_b = std::find(c.balls.begin(), c.balls.end(), ref.b) != c.balls.end();
        if (!has_a && !has_b) continue;
        if (load == BondReference::Load::creep)
            refuse(entry_path(c), "", "changes a ball of the tracked " + bond +
                                          "; the creep closed form follows a constant pull from t = 0");
        if (ref.reversal)
            refuse(entry_path(c), "", "a second change of the tracked " + bond +
                                          "; the constant-rate closed form follows one reversal");
        if (c.spin || c.force || c.moment || !c.velocity)
            refuse(entry_path(c), "", "changes spin or loads of the tracked " + bond +
                                          "; the constant-rate closed form follows only a reversal of its velocity");
        const Vec3 before = va - vb;
        if (has_a) va = *c.velocity;
        if (has_b) vb = *c.velocity;
        if ((va - vb + before).norm() > 1e-12 * before.norm())
            refuse(entry_path(c) + ".velocity", vector_text(*c.velocity),
                   "the constant-rate closed form follows a reversal at the same speed: the relative velocity of "
                   "the tracked " + bond + " must become " + vector_text(Vec3((-before).array() + 0.0)) + " [m/s]");
        ref.reversal = application_time(c.time, dt);   // the first step boundary at or after it
    }
    if (load == BondReference::Load::creep) {
        if (a.fixed == b.fixed)
            refuse("balls", "", "the creep closed form needs one ball of the tracked " + bond + " free, one held");
        ref.pull = !a.fixed ? -a.applied_force.dot(n) : b.applied_force.dot(n);
    } else {
        if (!a.fixed || !b.fixed)
            refuse("balls", "", "the constant-rate closed form needs both balls of the tracked " + bond + " prescribed");
        ref.rate = (a.velocity - b.velocity).dot(n);
    }
    return ref;
}

}  // namespace adem::verify
