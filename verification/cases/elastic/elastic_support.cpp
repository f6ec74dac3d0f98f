// cases/elastic/elastic_support.cpp -- see elastic_support.hpp.
#include "cases/elastic/elastic_support.hpp"

#include "engine/step.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace adem::verify {

namespace {
constexpr double pi = std::numbers::pi;
}

double in_series(double k_a, double k_b)
{
    if (std::isinf(k_b)) return k_a;
    if (std::isinf(k_a)) return k_b;
    return k_a * k_b / (k_a + k_b);
}

BondSprings bond_springs(double e_bar, double n_bar, double lambda, double r_a, double r_b)
{
    BondSprings s;
    s.k_nb = e_bar / (r_a + r_b);                 // seed Eq. 2
    s.k_sb = s.k_nb / n_bar;                      // seed Eq. 4
    s.r_bar = lambda * std::min(r_a, r_b);        // seed Eq. 5
    s.area = pi * s.r_bar * s.r_bar;
    s.inertia = pi * std::pow(s.r_bar, 4) / 4.0;  // seed Eq. 8
    s.polar = pi * std::pow(s.r_bar, 4) / 2.0;
    return s;
}

BondSprings bond_springs(const BondSpec& spec, const Ball& a, const Ball& b)
{
    return bond_springs(spec.modulus, spec.stiffness_ratio, spec.radius_multiplier, a.radius, b.radius);
}

TwoBallScene two_ball_scene(const Scene& read)
{
    if (!read.bonds || read.bonds->law != BondSpec::Law::parallel_bond || read.output.track_bonds.empty())
        throw std::runtime_error("scene " + read.name +
                                 ": a two-ball case needs a [bonds] parallel_bond table and a tracked bond");
    const World& w = read.world;
    const auto [ia, ib] = read.output.track_bonds.front();
    TwoBallScene s;
    s.a = w.balls.at(ia);
    s.b = w.balls.at(ib);
    s.bond = bond_springs(*read.bonds, s.a, s.b);
    const Vec3 ab = s.b.position - s.a.position;
    s.distance = ab.norm();
    s.normal = ab / s.distance;
    s.approach = (s.a.velocity - s.b.velocity).dot(s.normal);
    const Material& ma = w.materials.at(s.a.material);
    const Material& mb = w.materials.at(s.b.material);
    s.contact_k_n = in_series(4.0 * s.a.radius * ma.contact_modulus,    // seed Eq. 1
                              4.0 * s.b.radius * mb.contact_modulus);
    return s;
}

void check_history(const CaseContext& ctx, CaseResult& r, const SceneRun& run, const HistoryCheck& h)
{
    const auto& t = run["time"];
    const auto& y = run[h.column];
    double worst = 0.0;
    Points computed, reference;
    for (std::size_t k = 0; k < t.size(); ++k) {
        const double ref = h.closed_form(t[k]);
        if (ref != 0.0) worst = std::max(worst, std::abs(y[k] - ref) / std::abs(ref));
        if (k % 10 == 0 || k + 1 == t.size()) {
            computed.emplace_back(t[k], y[k]);
            reference.emplace_back(t[k], ref);
        }
    }
    figure(ctx, r, h.file,
           {h.title, "time [ms]", h.y_label,
            {series("engine (" + h.column + ")", computed, "points pt 7 ps 0.6"),
             series("closed form, theory.md §3", reference)},
            1e3, 1.0});
    r.checks.push_back(relative_check(h.what + " at the end", h.closed_form(t.back()), y.back(), two_ball_tolerance));
    r.checks.push_back(within(h.what + ": largest relative deviation over the history", 0.0, worst, worst,
                              "relative, largest over the history", two_ball_tolerance));
}

ImpactBall impact_ball(const World& read, BallId i)
{
    const Ball& b = read.balls.at(i);
    const Material& m = read.materials.at(b.material);
    ImpactBall out;
    out.radius = b.radius;
    out.mass = m.density * 4.0 / 3.0 * pi * std::pow(b.radius, 3);
    out.k_n = 4.0 * b.radius * m.contact_modulus;   // seed Eq. 1
    out.friction = m.friction;
    out.position = b.position;
    out.velocity = b.velocity;
    return out;
}

double contact_duration(const SceneRun& run, const std::string& force_column)
{
    const auto& t = run["time"];
    const auto& f = run[force_column];
    double first = -1, last = -1;
    for (std::size_t k = 0; k < t.size(); ++k)
        if (f[k] != 0.0) {
            if (first < 0) first = t[k];
            last = t[k];
        }
    return first < 0 ? 0.0 : last - first;
}

std::vector<PlotSeries> through_contact(const SceneRun& run, const std::string& column, double t_contact,
                                        double omega, const std::function<double(double)>& closed_form,
                                        const std::string& closed_form_title)
{
    const auto& t = run["time"];
    const auto& y = run[column];
    Points comp, ref;
    for (std::size_t k = 0; k < t.size(); ++k) {
        if (t[k] < t_contact - 0.3 * pi / omega || t[k] > t_contact + 1.3 * pi / omega) continue;
        comp.emplace_back(t[k], y[k]);
        ref.emplace_back(t[k], closed_form(t[k] - t_contact));
    }
    return {series("engine", comp, "points pt 7 ps 0.5"), series(closed_form_title, ref)};
}

BallOnWall ball_on_wall(const World& read)
{
    BallOnWall s;
    s.ball = impact_ball(read, 0);
    s.wall = read.walls.at(0);
    s.k_n = in_series(s.ball.k_n, s.wall.k_n);
    s.omega = std::sqrt(s.k_n / s.ball.mass);
    s.v_n = -s.ball.velocity.dot(s.wall.direction);
    return s;
}

DiskQuadrature disk_quadrature(double radius)
{
    // 3-point Gauss-Legendre on [0, R] is exact for r p(r) up to degree 5 of the product.
    const double x[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, w[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    DiskQuadrature q;
    for (int i = 0; i < 3; ++i) {
        const double rr = 0.5 * radius * (x[i] + 1.0);
        q.r.push_back(rr);
        q.w_r.push_back(0.5 * radius * w[i] * rr);
    }
    return q;
}

Oscillator oscillator(double omega_dt, double alpha, const Vec3& v0, const Vec3& spin0)
{
    Oscillator o;
    o.w.materials.push_back({.name = "stone", .density = oscillator_density,
                             .contact_modulus = oscillator_contact_modulus, .stiffness_ratio = oscillator_contact_ratio});
    const double radius = oscillator_radius;
    o.w.balls.push_back(make_ball(Vec3::Zero(), radius, oscillator_density, 0));
    o.w.balls.push_back(make_ball(Vec3(2 * radius, 0, 0), radius, oscillator_density, 0));
    o.w.balls[0].fixed = true;
    o.w.ball_ball_law = BallBallLaw::none;
    BondSpec spec;
    spec.modulus = oscillator_bond_modulus;
    spec.stiffness_ratio = oscillator_bond_ratio;
    spec.radius_multiplier = oscillator_lambda;
    spec.tensile.kind = StrengthDistribution::Kind::constant;
    spec.tensile.value = 1e30;
    spec.shear.kind = StrengthDistribution::Kind::constant;
    spec.shear.value = 1e30;
    bond_pairs(o.w, spec, {{0, 1}});
    o.bond = bond_springs(spec, o.w.balls[0], o.w.balls[1]);
    o.k = o.bond.k_nb * o.bond.area;
    o.mass = o.w.balls[1].mass;
    o.omega = std::sqrt(o.k / o.mass);
    o.rest = 2 * radius;
    o.w.balls[1].velocity = v0;
    o.w.balls[1].spin = spin0;
    o.w.settings.local_damping = alpha;
    o.w.settings.dt_fixed = omega_dt / o.omega;
    o.w.settings.allow_unstable_dt = true;
    o.w.settings.blowup_factor = 1e300;
    prepare(o.w);
    return o;
}

}  // namespace adem::verify
