// verification/cases/elastic.cpp -- the elastic cases (elastic.hpp): laws at the law
// level (theory.md §1-2, seed Eqs. 1-8), the shipped two-ball, cantilever and impact
// scenes run step by step as `asphalt-dem run` runs them (§3, §4, impacts), and the
// time stepping and local damping of a one-spring oscillator (§7). Every reference is
// a closed form evaluated here from the inputs, never from the engine's own constants.
#include "cases/elastic.hpp"

#include "cases/shipped_scene.hpp"

#include "specimen/bonding.hpp"
#include "engine/schedule.hpp"
#include "engine/step.hpp"
#include "io/plots.hpp"
#include "drivers/run.hpp"
#include "io/scene.hpp"
#include "laws/linear_contact.hpp"
#include "laws/parallel_bond.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace adem::verify {

namespace {

constexpr double pi = std::numbers::pi;
using Points = std::vector<std::pair<double, double>>;

// ---------------------------------------------------------------------------------------
// Helpers

// Draws one figure; a missing gnuplot is noted in the summary, not a failed check.
void figure(const CaseContext& ctx, CaseResult& r, const std::string& file, const PlotSpec& spec)
{
    const auto png = ctx.output_dir / file;
    try {
        plot_lines(png, spec);
        r.figures.push_back(png);
    } catch (const std::exception& e) {
        r.summary += (r.summary.empty() ? "" : " ") + std::string("(figure ") + file + " not drawn: " + e.what() + ")";
    }
}

// The shipped two-ball scenes: R = 1 mm, E_bar = 1e9 Pa, n_bar = 2.5, lambda = 0.5, rates 1e-3
// (m/s or rad/s), contact E_c = 1e9 Pa (their headers; theory.md §2.1).
struct TwoBallConstants {
    double radius = 1.0e-3, modulus = 1.0e9, n_bar = 2.5, lambda = 0.5, rate = 1.0e-3, e_c = 1.0e9;
    double k_nb() const { return modulus / (2.0 * radius); }   // seed Eq. 2
    double k_sb() const { return k_nb() / n_bar; }             // seed Eq. 4
    double r_bar() const { return lambda * radius; }           // seed Eq. 5
    double area() const { return pi * r_bar() * r_bar(); }
    double inertia() const { return pi * std::pow(r_bar(), 4) / 4.0; }
    double polar() const { return pi * std::pow(r_bar(), 4) / 2.0; }
};

// Largest relative deviation of a history column from a closed form over every row with a
// non-zero reference, and the final values; draws the two curves.
struct HistoryComparison {
    double worst = 0.0, final_reference = 0.0, final_computed = 0.0;
};

HistoryComparison compare_history(const CaseContext& ctx, CaseResult& r, const SceneRun& run, const std::string& column,
                                  const std::function<double(double)>& closed_form, const std::string& file,
                                  const std::string& title, const std::string& y_label, double x_scale,
                                  const std::string& x_label)
{
    HistoryComparison c;
    const auto& t = run["time"];
    const auto& y = run[column];
    Points computed, reference;
    for (std::size_t k = 0; k < t.size(); ++k) {
        const double ref = closed_form(t[k]);
        if (ref != 0.0) c.worst = std::max(c.worst, std::abs(y[k] - ref) / std::abs(ref));
        if (k % 10 == 0 || k + 1 == t.size()) {
            computed.emplace_back(t[k], y[k]);
            reference.emplace_back(t[k], ref);
        }
    }
    c.final_reference = closed_form(t.back());
    c.final_computed = y.back();
    PlotSpec spec{title, x_label, y_label, {{"engine (" + column + ")", computed, "points pt 7 ps 0.6"},
                                            {"closed form, theory.md §3", reference, "lines"}}, x_scale, 1.0};
    figure(ctx, r, file, spec);
    return c;
}

// Drop a column's closed form into a whole-history relative check plus a final-value check.
void history_checks(CaseResult& r, const HistoryComparison& c, const std::string& what, double tolerance)
{
    r.checks.push_back(relative_check(what + " at the end", c.final_reference, c.final_computed, tolerance));
    Check whole = at_most_check(what + ": largest relative deviation over the history", tolerance, c.worst);
    whole.error_kind = "relative, largest over the history";
    whole.error = c.worst;
    whole.tolerance = tolerance;
    whole.reference = 0.0;
    r.checks.push_back(whole);
}

// ---------------------------------------------------------------------------------------
// C1.1 contact stiffness: the engine's assembled pair springs against 4 R E_c in series.

CaseResult contact_stiffness(const CaseContext&)
{
    CaseResult r;
    const double e_c = 1.0e9;
    for (const double ratio : {1.0, 10.0}) {
        for (const double n : {1.0, 2.5, 100.0}) {
            World w;
            Material m;
            m.name = "stone";
            m.density = 2650.0;
            m.contact_modulus = e_c;
            m.stiffness_ratio = n;
            m.friction = 0.5;
            w.materials.push_back(m);
            const double r_a = 1.0e-3, r_b = ratio * 1.0e-3;
            w.balls.push_back(make_ball(Vec3::Zero(), r_a, m.density, 0));
            w.balls.push_back(make_ball(Vec3(r_a + r_b - 1e-7, 0, 0), r_b, m.density, 0));
            Wall rigid;
            rigid.name = "rigid";
            rigid.point = Vec3(0, 0, -r_a + 1e-7);
            rigid.direction = Vec3::UnitZ();
            rigid.friction = 0.3;
            Wall soft = rigid;
            soft.name = "soft";
            soft.point = Vec3(0, 0, r_a - 1e-7);
            soft.direction = -Vec3::UnitZ();
            soft.k_n = 3.0e6;
            soft.k_s = 1.0e6;
            w.walls = {rigid, soft};
            w.settings.dt_fixed = 1e-12;
            w.settings.allow_unstable_dt = true;
            prepare(w);
            if (w.contacts.size() != 1 || w.wall_contacts.size() < 2)
                throw std::runtime_error("contact_stiffness: the engine did not find the 1 ball pair and 2 wall pairs");
            const std::string tag = " (R_b/R_a = " + format_number(ratio) + ", n = " + format_number(n) + ")";
            const double k_a = 4.0 * r_a * e_c, k_b = 4.0 * r_b * e_c;   // seed Eq. 1
            const double k_n = k_a * k_b / (k_a + k_b);
            r.checks.push_back(relative_check("ball-ball K_n [N/m]" + tag, k_n, w.contacts[0].params.k_n, 1e-12));
            r.checks.push_back(relative_check("ball-ball K_s = K_n/n [N/m]" + tag, k_n / n, w.contacts[0].params.k_s, 1e-12));
            for (const auto& wc : w.wall_contacts) {
                if (wc.ball != 0) continue;
                const Wall& wall = w.walls[wc.wall];
                const double kw = std::isinf(wall.k_n) ? k_a : k_a * wall.k_n / (k_a + wall.k_n);
                r.checks.push_back(relative_check("ball-wall K_n, " + wall.name + " wall [N/m]" + tag, kw,
                                                  wc.params.k_n, 1e-12));
                r.checks.push_back(absolute_check("ball-wall mu = min(f, f_w), " + wall.name + tag,
                                                  std::min(0.5, wall.friction), wc.params.mu, 0.0, "-"));
            }
            if (ratio == 1.0)
                r.checks.push_back(relative_check("equal balls K_n = 2 R E_c [N/m]" + tag, 2.0 * r_a * e_c,
                                                  w.contacts[0].params.k_n, 1e-12));
        }
    }
    r.summary = "Pair springs built by the engine (prepare) for size ratios 1 and 10, n = 1, 2.5, 100, a rigid "
                "and a soft wall.";
    return r;
}

// ---------------------------------------------------------------------------------------
// C1.2 normal overlap, oblique normal: F_n = K_n delta, force -K_n delta n on A, no couple.

CaseResult normal_overlap(const CaseContext& ctx)
{
    CaseResult r;
    const LinearContact::Params p{2.0e6, 1.0e6, 0.5};
    const Vec3 n = Vec3(1.0, 2.0, -2.0).normalized();
    Points computed, reference;
    double worst_force = 0.0, worst_couple = 0.0;
    const double r_a = 1.0e-3, r_b = 2.0e-3;
    for (int k = 1; k <= 20; ++k) {
        const double delta = 1.0e-5 * k;   // at the origin: geometry round-off eps d/delta < 1e-13
        BodyMotion a, b;
        b.centre = a.centre + (r_a + r_b - delta) * n;
        const ContactGeometry g = ball_ball_geometry(a, r_a, b, r_b);
        const LinearContact::Result res = LinearContact::update(p, {}, g, 1e-6);
        const Vec3 expected = -p.k_n * delta * n;   // theory.md §1.2, on A
        worst_force = std::max(worst_force, (res.force_on_a - expected).norm() / expected.norm());
        worst_couple = std::max(worst_couple, res.couple_on_a.norm());
        computed.emplace_back(delta, res.force_n);
        reference.emplace_back(delta, p.k_n * delta);
        if (k == 20) r.checks.push_back(relative_check("F_n at delta = 0.2 mm [N]", p.k_n * delta, res.force_n, 1e-12));
    }
    Check f = at_most_check("|F_on_A + K_n delta n| / |K_n delta| over 20 overlaps", 1e-12, worst_force);
    f.error_kind = "relative, largest";
    f.error = worst_force;
    f.tolerance = 1e-12;
    f.reference = 0.0;
    r.checks.push_back(f);
    r.checks.push_back(absolute_check("|couple on A| [N m]", 0.0, worst_couple, 0.0, "N m"));
    // apart: no force, no memory
    BodyMotion a, b;
    b.centre = (r_a + r_b + 1e-9) * n;
    const LinearContact::Result apart = LinearContact::update(p, {}, ball_ball_geometry(a, r_a, b, r_b), 1e-6);
    r.checks.push_back(absolute_check("|force| with a 1 nm gap [N]", 0.0, apart.force_on_a.norm(), 0.0, "N"));
    figure(ctx, r, "normal_force.png",
           {"Linear contact, oblique normal: F_n against overlap", "overlap delta [um]", "F_n [N]",
            {{"LinearContact::update", computed, "points pt 7"}, {"K_n delta (theory.md §1.2)", reference, "lines"}},
            1e6, 1.0});
    r.summary = "Normal n = (1, 2, -2)/3, radii 1 and 2 mm, K_n = 2e6 N/m, overlaps 10-200 um.";
    return r;
}

// ---------------------------------------------------------------------------------------
// C1.3 co-rotation: both balls spin about t with fixed centres; |F_s| = min(K_s d phi, mu F_n),
// then reversal: elastic back-off until reverse slip.

CaseResult corotation_slip(const CaseContext& ctx)
{
    CaseResult r;
    const double r_a = 1.0e-3, r_b = 1.0e-3, delta = 1.0e-6, k_n = 2.0e6, k_s = 1.0e6;
    const double d = r_a + r_b - delta, dt = 1.0e-6, omega = 1.0;   // d phi = 1e-6 rad per step
    std::vector<PlotSeries> series;
    for (const double f : {0.0, 0.5, 10.0}) {
        const LinearContact::Params p{k_n, k_s, f};
        const double cap = f * k_n * delta;
        LinearContact::State s;
        Points comp, ref;
        double worst = 0.0, phi = 0.0, phi_turn = 0.0, f_turn = 0.0;
        const int forward = 2000, back = 4000;
        for (int k = 1; k <= forward + back; ++k) {
            const double w = k <= forward ? omega : -omega;
            BodyMotion a, b;
            b.centre = Vec3(d, 0, 0);
            a.spin = b.spin = Vec3(0, 0, w);   // t = z, n = x: V = d omega (z x x) = d omega y
            const ContactGeometry g = ball_ball_geometry(a, r_a, b, r_b);
            const LinearContact::Result res = LinearContact::update(p, s, g, dt);
            s = res.state;
            phi += w * dt;
            // F_s on A opposes the motion of A's contact point (+y while loading): -y
            double expected;
            if (k <= forward) {
                expected = -std::min(k_s * d * phi, cap);
                if (k == forward) {
                    phi_turn = phi;
                    f_turn = expected;
                }
            } else {
                expected = std::min(f_turn + k_s * d * (phi_turn - phi), cap);   // back-off, then reverse slip
            }
            const double got = res.force_on_a.y();
            const double scale = std::max(k_s * d * 1e-6, std::abs(expected));
            worst = std::max(worst, std::abs(got - expected) / scale);
            if (k % 20 == 0) {
                comp.emplace_back(k * 1.0, got);
                ref.emplace_back(k * 1.0, expected);
            }
        }
        Check c = at_most_check("F_s along the loading direction, f = " + format_number(f) +
                                    ": largest deviation / max(|F_s|, one increment)",
                                1e-10, worst);
        c.error_kind = "relative, largest over 6000 steps";
        c.error = worst;
        c.tolerance = 1e-10;
        c.reference = 0.0;
        r.checks.push_back(c);
        series.push_back({"engine law, f = " + format_number(f), comp, "points pt 7 ps 0.5"});
        series.push_back({"closed form, f = " + format_number(f), ref, "lines"});
    }
    figure(ctx, r, "shear_slip.png",
           {"Co-rotation: shear force on A, load 2000 steps then reverse", "step", "F_s,y on A [N]", series, 1.0, 1.0});
    r.summary = "Overlap 1 um, K_n = 2e6, K_s = 1e6 N/m, d phi = 1e-6 rad per step: 2000 steps forward, 4000 back.";
    return r;
}

// ---------------------------------------------------------------------------------------
// C2.1 bond disk: A, I, J by exact quadrature (Gauss-Legendre in r, uniform in angle),
// and the per-area springs of seed Eqs. 2, 4, 5.

struct DiskQuadrature {
    std::vector<double> r, w_r;   // radial nodes and weights (r dr included)
    int n_theta = 16;
};

DiskQuadrature disk_quadrature(double radius)
{
    // 3-point Gauss-Legendre on [0, R]: exact for r p(r), deg 5; integrands here are r, r^3.
    const double x[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, w[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    DiskQuadrature q;
    for (int i = 0; i < 3; ++i) {
        const double rr = 0.5 * radius * (x[i] + 1.0);
        q.r.push_back(rr);
        q.w_r.push_back(0.5 * radius * w[i] * rr);
    }
    return q;
}

CaseResult bond_disk_case(const CaseContext&)
{
    CaseResult r;
    for (const double lambda : {0.1, 0.5, 1.0}) {
        for (const double ratio : {1.0, 10.0}) {
            const double r_a = 1.0e-3, r_b = ratio * 1.0e-3, e_bar = 1.0e9, n_bar = 2.5;
            const ParallelBond::Params p = parallel_bond_params(e_bar, n_bar, lambda, r_b, r_a, 1e6, 1e6);
            const double rb = lambda * std::min(r_a, r_b);   // seed Eq. 5
            const DiskQuadrature q = disk_quadrature(rb);
            double a = 0, iy = 0, j = 0;
            for (std::size_t i = 0; i < q.r.size(); ++i)
                for (int t = 0; t < q.n_theta; ++t) {
                    const double th = 2.0 * pi * t / q.n_theta, wt = q.w_r[i] * 2.0 * pi / q.n_theta;
                    const double y = q.r[i] * std::sin(th);
                    a += wt;
                    iy += wt * y * y;
                    j += wt * q.r[i] * q.r[i];
                }
            const std::string tag = " (lambda = " + format_number(lambda) + ", R_b/R_a = " + format_number(ratio) + ")";
            r.checks.push_back(relative_check("A = int dA [m^2]" + tag, a, p.area, 1e-12));
            r.checks.push_back(relative_check("I = int y^2 dA [m^4]" + tag, iy, p.inertia, 1e-12));
            r.checks.push_back(relative_check("J = int r^2 dA [m^4]" + tag, j, p.polar, 1e-12));
            r.checks.push_back(relative_check("R_bar = lambda min(R_a, R_b) [m]" + tag, rb, p.radius, 1e-15));
            r.checks.push_back(relative_check("K_nb = E_bar/(R_a+R_b) [Pa/m]" + tag, e_bar / (r_a + r_b), p.k_n, 1e-15));
            r.checks.push_back(relative_check("K_sb = K_nb/n_bar [Pa/m]" + tag, e_bar / (r_a + r_b) / n_bar, p.k_s, 1e-15));
        }
    }
    r.summary = "Disk moments by 3 x 16 point quadrature (exact for these polynomials) against bond_disk().";
    return r;
}

// ---------------------------------------------------------------------------------------
// C2.2 peripheral stresses: the stress fields of theory.md §2.3 on the rim, their extremes
// against seed Eqs. 6-7, and the fields integrated back to the loads.

CaseResult rim_stress(const CaseContext& ctx)
{
    CaseResult r;
    const ParallelBond::Params p = parallel_bond_params(1.0e9, 2.5, 0.5, 1e-3, 2e-3, 1e6, 1e6);
    std::mt19937_64 rng(20261214);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double worst_sigma = 0, worst_tau = 0, worst_back = 0, worst_sampled = 0;
    Points sig_rim, sig_max;
    for (int trial = 0; trial < 50; ++trial) {
        const Vec3 n = Vec3(u(rng), u(rng), u(rng)).normalized();
        Vec3 e1 = n.unitOrthogonal(), e2 = n.cross(e1);
        auto in_plane = [&](double s) { return Vec3(s * (u(rng) * e1 + u(rng) * e2)); };
        const double f_n = u(rng) * 1.0, m_n = u(rng) * 1e-4;
        const Vec3 f_s = in_plane(1.0), m_s = in_plane(1e-4);
        // compressive normal stress and shear traction at in-plane p (theory.md §2.3)
        auto sigma_t = [&](const Vec3& pp) { return -(f_n / p.area - m_s.cross(pp).dot(n) / p.inertia); };
        auto tau = [&](const Vec3& pp) { return Vec3(f_s / p.area + (m_n / p.polar) * n.cross(pp)); };
        // extremes: tension largest where p is along n x M_s; shear where n x p is along sign(M_n) F_s
        const Vec3 p_sig = m_s.norm() > 0 ? Vec3(p.radius * n.cross(m_s).normalized()) : Vec3(p.radius * e1);
        const Vec3 dir_t = (m_n >= 0 ? 1.0 : -1.0) * f_s.normalized();
        const Vec3 p_tau = p.radius * dir_t.cross(n);   // n x (dir x n) = dir
        const double eq6 = ParallelBond::sigma_max(p, f_n, m_s), eq7 = ParallelBond::tau_max(p, f_s, m_n);
        worst_sigma = std::max(worst_sigma, std::abs(sigma_t(p_sig) - eq6) / std::abs(eq6));
        worst_tau = std::max(worst_tau, std::abs(tau(p_tau).norm() - eq7) / eq7);
        double sampled_s = -1e300, sampled_t = 0;
        for (int k = 0; k < 720; ++k) {
            const double th = 2 * pi * k / 720.0;
            const Vec3 pp = p.radius * (std::cos(th) * e1 + std::sin(th) * e2);
            sampled_s = std::max(sampled_s, sigma_t(pp));
            sampled_t = std::max(sampled_t, tau(pp).norm());
            if (trial == 0) sig_rim.emplace_back(th, sigma_t(pp));
            if (trial == 0) sig_max.emplace_back(th, eq6);
        }
        worst_sampled = std::max({worst_sampled, (sampled_s - eq6) / std::abs(eq6), (sampled_t - eq7) / eq7});
        // integrate back: int sigma_c dA = F_n, int p x (-sigma_c n) dA = M_s (on A), int (p x tau).n dA = M_n
        const DiskQuadrature q = disk_quadrature(p.radius);
        double fn_back = 0, mn_back = 0;
        Vec3 ms_back = Vec3::Zero();
        for (std::size_t i = 0; i < q.r.size(); ++i)
            for (int t = 0; t < q.n_theta; ++t) {
                const double th = 2 * pi * t / q.n_theta, wt = q.w_r[i] * 2 * pi / q.n_theta;
                const Vec3 pp = q.r[i] * (std::cos(th) * e1 + std::sin(th) * e2);
                const double sc = -sigma_t(pp);
                fn_back += wt * sc;
                ms_back += wt * pp.cross(Vec3(-sc * n));
                mn_back += wt * pp.cross(tau(pp)).dot(n);
            }
        worst_back = std::max({worst_back, std::abs(fn_back - f_n) / std::abs(f_n), (ms_back - m_s).norm() / m_s.norm(),
                               std::abs(mn_back - m_n) / std::abs(m_n)});
    }
    auto largest = [](const std::string& q, double v, double tol) {
        Check c = at_most_check(q, tol, v);
        c.error_kind = "relative, largest of 50 random load sets";
        c.error = v;
        c.tolerance = tol;
        c.reference = 0.0;
        return c;
    };
    r.checks.push_back(largest("sigma_max of the field at its extreme point vs seed Eq. 6", worst_sigma, 1e-8));
    r.checks.push_back(largest("tau_max of the field at its extreme point vs seed Eq. 7", worst_tau, 1e-8));
    r.checks.push_back(largest("fields integrated back to F_n, M_s, M_n", worst_back, 1e-8));
    r.checks.push_back(at_most_check("largest rim value sampled at 720 angles minus Eqs. 6-7 (relative)", 1e-12,
                                     worst_sampled));
    figure(ctx, r, "rim_stress.png",
           {"Tensile stress around the bond rim (one random load set)", "angle on the rim [rad]", "sigma [Pa]",
            {{"field of theory.md §2.3", sig_rim, "lines"}, {"sigma_max, seed Eq. 6", sig_max, "lines dt 2"}},
            1.0, 1.0});
    r.summary = "50 random load sets (F_n of either sign, M_s, F_s, M_n) on a bond of R_bar = 0.5 mm.";
    return r;
}

// ---------------------------------------------------------------------------------------
// C3.x two-ball scenes (theory.md §3). Round-off tolerance: 1e-9 (theory.md §3).

constexpr double two_ball_tolerance = 1e-9;

CaseResult two_ball_stretch(const CaseContext& ctx)
{
    CaseResult r;
    const TwoBallConstants c;
    const SceneRun run = run_shipped(ctx, "two_ball_stretch", /*every_step=*/true);
    const auto f = compare_history(ctx, r, run, "bond.0-1.force_n", [&](double t) { return -c.k_nb() * c.area() * c.rate * t; },
                                   "force_history.png", "Two-ball stretch: bond normal force", "F_n on A [N]", 1e3, "time [ms]");
    history_checks(r, f, "F_n = -K_nb A delta [N]", two_ball_tolerance);
    const auto s = compare_history(ctx, r, run, "bond.0-1.sigma_max", [&](double t) { return c.k_nb() * c.rate * t; },
                                   "sigma_history.png", "Two-ball stretch: rim tensile stress", "sigma_max [Pa]", 1e3,
                                   "time [ms]");
    history_checks(r, s, "sigma_max = K_nb delta [Pa]", two_ball_tolerance);
    r.checks.push_back(absolute_check("tau_max [Pa]", 0.0, run["bond.0-1.tau_max"].back(), 0.0, "Pa"));
    r.summary = "verification/scenes/two_ball_stretch.toml, 1500 steps of 1 us at 1 mm/s.";
    return r;
}

CaseResult two_ball_shear(const CaseContext& ctx)
{
    CaseResult r;
    const TwoBallConstants c;
    const double d = 2.0 * c.radius;
    const SceneRun run = run_shipped(ctx, "two_ball_shear", /*every_step=*/true);
    // F_s = -K_sb A d phi (t x n), t = y, n = x: along +z
    const auto f = compare_history(ctx, r, run, "bond.0-1.force_s_z",
                                   [&](double t) { return c.k_sb() * c.area() * d * c.rate * t; }, "force_history.png",
                                   "Two-ball co-rotation: bond shear force", "F_s,z on A [N]", 1e3, "time [ms]");
    history_checks(r, f, "F_s = K_sb A d phi [N]", two_ball_tolerance);
    const auto s = compare_history(ctx, r, run, "bond.0-1.tau_max", [&](double t) { return c.k_sb() * d * c.rate * t; },
                                   "tau_history.png", "Two-ball co-rotation: rim shear stress", "tau_max [Pa]", 1e3,
                                   "time [ms]");
    history_checks(r, s, "tau_max = K_sb d phi [Pa]", two_ball_tolerance);
    r.checks.push_back(absolute_check("bending moment |M_s,y| [N m]", 0.0, std::abs(run["bond.0-1.moment_s_y"].back()),
                                      1e-30, "N m"));
    r.summary = "verification/scenes/two_ball_shear.toml: both balls spin at 1e-3 rad/s about y, fixed centres.";
    return r;
}

CaseResult two_ball_bending(const CaseContext& ctx)
{
    CaseResult r;
    const TwoBallConstants c;
    const SceneRun run = run_shipped(ctx, "two_ball_bending", /*every_step=*/true);
    // theta = phi_a (1 + rho_a/rho_b) = 2 phi_a; M_s = -K_nb I theta t (t = y)
    const auto m = compare_history(ctx, r, run, "bond.0-1.moment_s_y",
                                   [&](double t) { return -c.k_nb() * c.inertia() * 2.0 * c.rate * t; },
                                   "moment_history.png", "Two-ball counter-rotation: bending moment", "M_s,y on A [N m]",
                                   1e3, "time [ms]");
    history_checks(r, m, "M_s = -K_nb I theta [N m]", two_ball_tolerance);
    const auto s = compare_history(ctx, r, run, "bond.0-1.sigma_max",
                                   [&](double t) { return c.k_nb() * c.r_bar() * 2.0 * c.rate * t; },
                                   "sigma_history.png", "Two-ball bending: rim tensile stress", "sigma_max [Pa]", 1e3,
                                   "time [ms]");
    history_checks(r, s, "sigma_max = K_nb R_bar theta [Pa]", two_ball_tolerance);
    r.checks.push_back(absolute_check("shear force F_s,z [N] (no shear)", 0.0, run["bond.0-1.force_s_z"].back(), 0.0, "N"));
    r.summary = "verification/scenes/two_ball_bending.toml: omega_a = -omega_b = 1e-3 rad/s about y.";
    return r;
}

CaseResult two_ball_twist(const CaseContext& ctx)
{
    CaseResult r;
    const TwoBallConstants c;
    const SceneRun run = run_shipped(ctx, "two_ball_twist", /*every_step=*/true);
    const auto m = compare_history(ctx, r, run, "bond.0-1.moment_n",
                                   [&](double t) { return -c.k_sb() * c.polar() * c.rate * t; }, "moment_history.png",
                                   "Two-ball twist: twisting moment", "M_n on A [N m]", 1e3, "time [ms]");
    history_checks(r, m, "M_n = -K_sb J phi [N m]", two_ball_tolerance);
    const auto s = compare_history(ctx, r, run, "bond.0-1.tau_max",
                                   [&](double t) { return c.k_sb() * c.r_bar() * c.rate * t; }, "tau_history.png",
                                   "Two-ball twist: rim shear stress", "tau_max [Pa]", 1e3, "time [ms]");
    history_checks(r, s, "tau_max = K_sb R_bar phi [Pa]", two_ball_tolerance);
    r.summary = "verification/scenes/two_ball_twist.toml: ball 0 spins at 1e-3 rad/s about the bond axis.";
    return r;
}

CaseResult two_ball_compression(const CaseContext& ctx)
{
    CaseResult r;
    const TwoBallConstants c;
    const double k_n = 2.0 * c.radius * c.e_c;   // equal balls: K_n = 2 R E_c (theory.md §1.1)
    const SceneRun run = run_shipped(ctx, "two_ball_compression", /*every_step=*/true);
    const auto f = compare_history(ctx, r, run, "ball.0.force_x",
                                   [&](double t) { return -(k_n + c.k_nb() * c.area()) * c.rate * t; },
                                   "force_history.png", "Two-ball compression: contact + bond in parallel",
                                   "force on ball 0 along x [N]", 1e3, "time [ms]");
    history_checks(r, f, "F = -(K_n + K_nb A) delta [N]", two_ball_tolerance);
    const auto b = compare_history(ctx, r, run, "bond.0-1.force_n",
                                   [&](double t) { return c.k_nb() * c.area() * c.rate * t; }, "bond_share.png",
                                   "Two-ball compression: the bond's share", "bond F_n [N]", 1e3, "time [ms]");
    history_checks(r, b, "bond share F_n = K_nb A delta [N]", two_ball_tolerance);
    r.summary = "verification/scenes/two_ball_compression.toml: touching balls pushed together at 1 mm/s.";
    return r;
}

CaseResult two_ball_break(const CaseContext& ctx)
{
    CaseResult r;
    const TwoBallConstants c;
    const double sigma_c = 1.0e6, dt = 1.0e-6;
    const SceneRun run = run_shipped(ctx, "two_ball_break", /*every_step=*/true);
    const double delta_star = sigma_c / c.k_nb();               // theory.md §3 (a)
    const double step_star = delta_star / c.rate / dt;          // 2000
    const auto& steps = run["step"];
    const auto& broken = run["bonds_broken"];
    const auto& force = run["bond.0-1.force_n"];
    double first = -1, last_force = 0;
    Points comp, ref;
    for (std::size_t k = 0; k < steps.size(); ++k) {
        if (first < 0 && broken[k] > 0) first = steps[k];
        if (first < 0) last_force = force[k];
        if (k % 10 == 0) {
            comp.emplace_back(steps[k], force[k]);
            ref.emplace_back(steps[k], steps[k] <= step_star ? -c.k_nb() * c.area() * c.rate * steps[k] * dt : 0.0);
        }
    }
    r.checks.push_back(absolute_check("break step [-]", step_star, first, 1.0, "steps"));
    r.checks.push_back(absolute_check("F* carried before breaking, sigma_c A [N]", sigma_c * c.area(), -last_force,
                                      c.k_nb() * c.area() * c.rate * dt * (1 + 1e-6), "N"));
    r.checks.push_back(absolute_check("bond force after the break [N]", 0.0, force.back(), 0.0, "N"));
    figure(ctx, r, "force_history.png",
           {"Two-ball stretch to failure", "step", "bond F_n on A [N]",
            {{"engine", comp, "points pt 7 ps 0.5"}, {"closed form: -K_nb A delta until delta* = sigma_c/K_nb", ref, "lines"}},
            1.0, 1.0});
    r.summary = "verification/scenes/two_ball_break.toml: the bond breaks when K_nb delta reaches 1 MPa (step 2000).";
    return r;
}

// ---------------------------------------------------------------------------------------
// C4.8 cantilever by dynamic relaxation (theory.md §4.2, §4.3).

CaseResult cantilever(const CaseContext& ctx)
{
    CaseResult r;
    const SceneRun run = run_shipped(ctx, "cantilever", /*every_step=*/true);
    const World& w = run.scene.world;
    const int n_balls = static_cast<int>(w.balls.size());
    const int m = n_balls - 1;
    const double radius = 1.0e-3, p = 4.0e-3, r_bar = radius;   // lambda = 1
    const double k_nb = 1.0e9 / (2 * radius), k_sb = k_nb / 2.5;
    const double area = pi * r_bar * r_bar, inertia = pi * std::pow(r_bar, 4) / 4;
    // the discrete chain: Delta theta_j = M_j/(K_nb I), u_s = P/(K_sb A), recursion of §4.1
    std::vector<double> y(n_balls, 0.0), th(n_balls, 0.0);
    for (int j = 1; j <= m; ++j) {
        const double moment = p * radius * (2 * n_balls - 2 * j - 1);
        th[j] = th[j - 1] + moment / (k_nb * inertia);
        y[j] = y[j - 1] + p / (k_sb * area) + radius * (th[j - 1] + th[j]);
    }
    const double mm = m;
    const double tip = p * radius * radius * mm * (4 * mm * mm - 1) / (3 * k_nb * inertia) + mm * p / (k_sb * area);
    r.checks.push_back(relative_check("chain recursion vs the tip formula of §4.2 [m]", tip, y[m], 1e-12));
    r.checks.push_back(relative_check("tip deflection [m]", tip, w.balls[m].position.y(), 1e-3));   // C4.8
    r.checks.push_back(relative_check("tip rotation [rad]", p * radius * mm * mm / (k_nb * inertia),
                                      run["ball." + std::to_string(m) + ".rotation_z"].back(), 1e-3));
    const double root = p * radius * (2 * n_balls - 3);   // §4.3
    r.checks.push_back(relative_check("root bond moment M_1 [N m]", root, run["bond.0-1.moment_s_z"].back(), 1e-3));
    double worst = 0;
    Points dem, disc, beam;
    const double l = 2 * radius * m, e_eff = 2 * radius * k_nb, kga = 2 * radius * k_sb * area;
    for (int i = 0; i < n_balls; ++i) {
        const double x = w.balls[i].position.x() - w.balls[0].position.x();
        if (i > 0) worst = std::max(worst, std::abs(w.balls[i].position.y() - y[i]) / tip);
        dem.emplace_back(x, w.balls[i].position.y());
        disc.emplace_back(2 * radius * i, y[i]);
    }
    for (int k = 0; k <= 100; ++k) {
        const double x = l * k / 100.0;
        beam.emplace_back(x, p * x * x * (3 * l - x) / (6 * e_eff * inertia) + p * x / kga);
    }
    Check along = at_most_check("deflection of every ball vs the discrete chain, / tip", 1e-3, worst);
    along.error_kind = "relative to the tip deflection, largest";
    along.error = worst;
    along.tolerance = 1e-3;
    along.reference = 0.0;
    r.checks.push_back(along);
    figure(ctx, r, "deflection.png",
           {"Cantilever of 10 bonded balls, tip load 4 mN", "x [mm]", "deflection y [um]",
            {{"engine, after dynamic relaxation", dem, "points pt 7 ps 1.2"},
             {"discrete chain, theory.md §4.1-4.2", disc, "linespoints pt 6"},
             {"Timoshenko beam, E_eff I and (kappa G A)_eff", beam, "lines dt 2"}},
            1e3, 1e6});
    Points hist;
    const auto& t = run["time"];
    const auto& tip_y = run["ball." + std::to_string(m) + ".position_y"];
    for (std::size_t k = 0; k < t.size(); k += 100) hist.emplace_back(t[k], tip_y[k] / tip);
    figure(ctx, r, "relaxation.png",
           {"Dynamic relaxation of the tip (local damping 0.7)", "time [ms]", "tip deflection / static answer",
            {{"engine", hist, "lines"}}, 1e3, 1.0});
    r.summary = "verification/scenes/cantilever.toml: 30000 steps with local damping 0.7.";
    return r;
}

// ---------------------------------------------------------------------------------------
// Impacts: the leapfrog meets a force that switches on and off inside a step; each switch
// misplaces at most K (v dt)^2/2 of energy, so |e - 1| and |dE/E| < 2 (omega dt)^2.

struct ImpactConstants {
    double radius = 1.0e-3, density = 2650.0, e_c = 1.0e9;
    double mass() const { return density * 4.0 / 3.0 * pi * std::pow(radius, 3); }
    double k_ball() const { return 4.0 * radius * e_c; }   // seed Eq. 1
};

// contact duration: time between the first and last rows with a non-zero force on ball 0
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

CaseResult normal_impact(const CaseContext& ctx)
{
    CaseResult r;
    const ImpactConstants c;
    const SceneRun run = run_shipped(ctx, "normal_impact", /*every_step=*/true);
    const double dt = run.scene.world.settings.dt;
    const double k_n = c.k_ball() / 2.0, m_star = c.mass() / 2.0;   // equal balls in series; reduced mass
    const double omega = std::sqrt(k_n / m_star), tol = 2.0 * std::pow(omega * dt, 2);
    const auto& ke = run["kinetic_energy"];
    r.checks.push_back(relative_check("kinetic energy after / before [J]", ke.front(), ke.back(), tol));
    r.checks.push_back(absolute_check("restitution e = -v_rel after / v_rel before", 1.0,
                                      (run["ball.1.velocity_x"].back() - run["ball.0.velocity_x"].back()) / 2.0, tol, "-"));
    const double p = run["ball.0.velocity_x"].back() + run["ball.1.velocity_x"].back();
    r.checks.push_back(absolute_check("momentum / m after [m/s]", 0.0, p, 1e-12, "m/s"));
    const double duration = contact_duration(run, "ball.0.force_x");
    r.checks.push_back(relative_check("contact duration pi sqrt(m*/K_n) [s]", pi / omega, duration,
                                      2.0 * dt * omega / pi + tol));
    // the velocity history against the half-cosine of the closed form
    const auto& t = run["time"];
    const auto& v = run["ball.0.velocity_x"];
    const auto& f = run["ball.0.force_x"];
    double t_on = -1;
    for (std::size_t k = 0; k < t.size(); ++k)
        if (f[k] != 0.0) {
            t_on = t[k] - 0.5 * dt;
            break;
        }
    Points comp, ref;
    const double t_contact = 0.05e-3 / 2.0;   // gap 0.1 mm closed at 2 m/s
    for (std::size_t k = 0; k < t.size(); ++k) {
        if (t[k] < t_contact - 0.3 * pi / omega || t[k] > t_contact + 1.3 * pi / omega) continue;
        comp.emplace_back(t[k], v[k]);
        const double s = t[k] - t_contact;
        ref.emplace_back(t[k], s < 0 ? 1.0 : s > pi / omega ? -1.0 : std::cos(omega * s));
    }
    (void)t_on;
    figure(ctx, r, "velocity_history.png",
           {"Head-on impact: velocity of ball 0", "time [us]", "v_x [m/s]",
            {{"engine", comp, "points pt 7 ps 0.5"}, {"closed form cos(omega t), omega = sqrt(K_n/m*)", ref, "lines"}},
            1e6, 1.0});
    r.summary = "verification/scenes/normal_impact.toml: equal balls meet at 1 m/s each; tolerances 2 (omega dt)^2.";
    return r;
}

CaseResult wall_impact(const CaseContext& ctx)
{
    CaseResult r;
    const ImpactConstants c;
    const SceneRun run = run_shipped(ctx, "wall_impact", /*every_step=*/true);
    const double dt = run.scene.world.settings.dt;
    const double omega = std::sqrt(c.k_ball() / c.mass()), tol = 2.0 * std::pow(omega * dt, 2);   // rigid wall
    const auto& ke = run["kinetic_energy"];
    r.checks.push_back(relative_check("kinetic energy after / before [J]", ke.front(), ke.back(), tol));
    r.checks.push_back(absolute_check("rebound velocity v_z [m/s] (restitution 1)", 1.0, run["ball.0.velocity_z"].back(),
                                      tol, "m/s"));
    const double duration = contact_duration(run, "ball.0.force_z");
    r.checks.push_back(relative_check("contact duration pi sqrt(m/k_n) [s]", pi / omega, duration,
                                      2.0 * dt * omega / pi + tol));
    const auto& t = run["time"];
    const auto& f = run["ball.0.force_z"];
    Points comp, ref;
    const double t_contact = 0.05e-3 / 1.0;
    for (std::size_t k = 0; k < t.size(); ++k) {
        if (t[k] < t_contact - 0.3 * pi / omega || t[k] > t_contact + 1.3 * pi / omega) continue;
        comp.emplace_back(t[k], f[k]);
        const double s = t[k] - t_contact;
        ref.emplace_back(t[k], s < 0 || s > pi / omega ? 0.0 : c.k_ball() * std::sin(omega * s) / omega);
    }
    figure(ctx, r, "force_history.png",
           {"Ball on a rigid wall: contact force", "time [us]", "F_z on the ball [N]",
            {{"engine", comp, "points pt 7 ps 0.5"}, {"closed form k_n (v/omega) sin(omega t)", ref, "lines"}}, 1e6, 1.0});
    r.summary = "verification/scenes/wall_impact.toml: drop at 1 m/s on a rigid plane, k_n = 4 R E_c.";
    return r;
}

CaseResult oblique_impact(const CaseContext& ctx)
{
    CaseResult r;
    const ImpactConstants c;
    const SceneRun run = run_shipped(ctx, "oblique_impact", /*every_step=*/true);
    const double dt = run.scene.world.settings.dt;
    const double omega = std::sqrt(c.k_ball() / c.mass()), tol = 2.0 * std::pow(omega * dt, 2);
    const double mu = 0.1, v_n = 1.0, v_t = 1.0;
    // sliding throughout: J_t = mu J_n = mu 2 m v_n; v_t drops by 2 mu v_n; spin 5 J_t/(2 m R)
    r.checks.push_back(absolute_check("v_x after [m/s]", v_t - 2 * mu * v_n, run["ball.0.velocity_x"].back(),
                                      mu * tol + 1e-12, "m/s"));
    r.checks.push_back(absolute_check("v_z after [m/s]", v_n, run["ball.0.velocity_z"].back(), tol, "m/s"));
    // the torque arm is R - U_n/2 (mid-overlap point): spin short by up to U_max/(2R) = v_n/(2 R omega)
    const double spin = 5.0 * mu * 2.0 * v_n / (2.0 * c.radius);
    r.checks.push_back(relative_check("spin_y after [rad/s]", spin, run["ball.0.spin_y"].back(),
                                      v_n / (2 * c.radius * omega) * 1.2));
    // the friction ratio over the contact: |F_x| / F_z = mu at every step with contact
    const auto& fx = run["ball.0.force_x"];
    const auto& fz = run["ball.0.force_z"];
    const auto& t = run["time"];
    double worst = 0;
    Points ratio;
    for (std::size_t k = 0; k < fx.size(); ++k)
        if (fz[k] != 0.0) {
            worst = std::max(worst, std::abs(std::abs(fx[k] / fz[k]) - mu));
            ratio.emplace_back(t[k], std::abs(fx[k] / fz[k]));
        }
    r.checks.push_back(absolute_check("largest | |F_x|/F_z - mu | while in contact", 0.0, worst, 1e-12, "-"));
    Points mu_line;
    if (!ratio.empty()) mu_line = {{ratio.front().first, mu}, {ratio.back().first, mu}};
    figure(ctx, r, "friction_ratio.png",
           {"Oblique impact: tangential / normal force during contact", "time [us]", "|F_x| / F_z [-]",
            {{"engine", ratio, "points pt 7 ps 0.6"}, {"Coulomb mu = 0.1", mu_line, "lines"}}, 1e6, 1.0});
    r.summary = "verification/scenes/oblique_impact.toml: 45 degree impact on a rigid plane, friction 0.1, slides throughout.";
    return r;
}

// ---------------------------------------------------------------------------------------
// §7 time stepping on one free ball bonded to a fixed ball (axial mode k = K_nb A).

struct Oscillator {
    World w;
    double k = 0, mass = 0, omega = 0, rest = 0;
};

Oscillator oscillator(double omega_dt, double alpha, const Vec3& v0, const Vec3& spin0)
{
    Oscillator o;
    Material mat;
    mat.name = "stone";
    mat.density = 2650.0;
    mat.contact_modulus = 1.0e9;
    mat.stiffness_ratio = 2.5;
    o.w.materials.push_back(mat);
    const double radius = 1.0e-3;
    o.w.balls.push_back(make_ball(Vec3::Zero(), radius, mat.density, 0));
    o.w.balls.push_back(make_ball(Vec3(2 * radius, 0, 0), radius, mat.density, 0));
    o.w.balls[0].fixed = true;
    o.w.ball_ball_law = BallBallLaw::none;
    BondSpec spec;
    spec.modulus = 1.0e9;
    spec.stiffness_ratio = 2.5;
    spec.radius_multiplier = 0.5;
    spec.tensile.kind = StrengthDistribution::Kind::constant;
    spec.tensile.value = 1e30;
    spec.shear.kind = StrengthDistribution::Kind::constant;
    spec.shear.value = 1e30;
    bond_pairs(o.w, spec, {{0, 1}});
    const TwoBallConstants c;   // same bond: R = 1 mm, E_bar = 1e9, n_bar = 2.5, lambda = 0.5
    o.k = c.k_nb() * c.area();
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

// The ball starts at rest position with v^{1/2} = v0: x^n = (v0/omega') sin(n phi) ... the
// discrete solution of x^{n+1} - 2 x^n + x^{n-1} = -(omega dt)^2 x^n with x^0 = 0, x^1 = v0 dt:
// x^n = v0 dt sin(n phi)/sin(phi), cos(phi) = 1 - (omega dt)^2/2 (theory.md §7.3).
double discrete_sine(double v0, double dt, double omega_dt, int n)
{
    const double phi = std::acos(1.0 - 0.5 * omega_dt * omega_dt);
    return v0 * dt * std::sin(n * phi) / std::sin(phi);
}

CaseResult central_difference(const CaseContext& ctx)
{
    CaseResult r;
    // 0.1 m/s: amplitude 0.5 um << R, and 1e8 x the round-off eps |x| of the absolute position
    const double v0 = 0.1;
    std::vector<PlotSeries> series;
    for (const double wdt : {0.1, 1.0, 1.999}) {
        Oscillator o = oscillator(wdt, 0.0, Vec3(v0, 0, 0), Vec3::Zero());
        const double dt = o.w.settings.dt;
        const double amp = v0 * dt / std::sin(std::acos(1.0 - 0.5 * wdt * wdt));
        double worst = 0, largest = 0;
        Points comp, ref;
        const int steps = 400;
        for (int n = 1; n <= steps; ++n) {
            advance(o.w);
            const double x = o.w.balls[1].position.x() - o.rest;   // x^n after n steps
            const double e = discrete_sine(v0, dt, wdt, n);
            worst = std::max(worst, std::abs(x - e) / amp);
            largest = std::max(largest, std::abs(x));
            if (wdt == 1.0 && n <= 60) {
                comp.emplace_back(n, x / amp);
                ref.emplace_back(n, e / amp);
            }
        }
        Check c = at_most_check("x^n vs the discrete sine, omega dt = " + format_number(wdt) + " (400 steps)", 1e-9, worst);
        c.error_kind = "relative to the amplitude, largest";
        c.error = worst;
        c.tolerance = 1e-9;
        c.reference = 0.0;
        r.checks.push_back(c);
        if (wdt == 1.999)
            r.checks.push_back(at_most_check("max |x| / discrete amplitude at omega dt = 1.999 (bounded)", 1.0 + 1e-9,
                                             largest / amp));
        if (wdt == 1.0) {
            series.push_back({"engine, omega dt = 1", comp, "points pt 7"});
            series.push_back({"discrete sine, cos phi = 1 - (omega dt)^2/2", ref, "lines"});
        }
    }
    {   // above the limit: cos phi = 1 - (omega dt)^2/2 < -1, phi = pi + i psi, cosh psi = (omega dt)^2/2 - 1:
        // x^n = (-1)^(n+1) v0 dt sinh(n psi)/sinh(psi), growing as e^(n psi); 50 steps keep |x| << R,
        // beyond that the ball would pass through the held one and the geometry is no longer linear
        const double wdt = 2.01, v0 = 1.0e-3;
        Oscillator o = oscillator(wdt, 0.0, Vec3(v0, 0, 0), Vec3::Zero());
        const int steps = 50;
        for (int n = 1; n <= steps; ++n) advance(o.w);
        const double psi = std::acosh(0.5 * wdt * wdt - 1.0), x1 = v0 * o.w.settings.dt;
        const double exact = -x1 * std::sinh(steps * psi) / std::sinh(psi);   // n even
        const double x = o.w.balls[1].position.x() - o.rest;
        r.checks.push_back(relative_check("x^50 at omega dt = 2.01 vs -v0 dt sinh(50 psi)/sinh(psi) [m]", exact, x, 1e-9));
        r.checks.push_back(at_least_check("growth |x^50| / |x^1| at omega dt = 2.01 (divergent)", 1e4, std::abs(x) / x1));
    }
    figure(ctx, r, "discrete_cosine.png",
           {"Central difference on one spring, omega dt = 1", "step n", "x^n / amplitude", series, 1.0, 1.0});
    r.summary = "One ball on one bond (axial k = K_nb A), started from rest position with v^{1/2} = 1 mm/s.";
    return r;
}

// Largest omega of the free ball on one bond: axial, twist, and two coupled shear-rotation
// blocks (u_y, theta_z), (u_z, theta_y) with energy k_s (u + R theta)^2/2 + k_b theta^2/2.
double omega_max_one_bond(const Oscillator& o)
{
    const TwoBallConstants c;
    const double m = o.mass, in = o.w.balls[1].inertia, rr = 1.0e-3;
    const double k_n = c.k_nb() * c.area(), k_s = c.k_sb() * c.area(), k_b = c.k_nb() * c.inertia(),
                 k_t = c.k_sb() * c.polar();
    // det(K - w^2 M) = m I w^4 - (k_s I + (k_s R^2 + k_b) m) w^2 + k_s k_b
    const double b = k_s * in + (k_s * rr * rr + k_b) * m, disc = std::sqrt(b * b - 4 * m * in * k_s * k_b);
    const double w2_shear = (b + disc) / (2 * m * in);
    return std::sqrt(std::max({k_n / m, k_t / in, w2_shear}));
}

CaseResult stability_limit(const CaseContext& ctx)
{
    CaseResult r;
    std::vector<PlotSeries> series;
    const Vec3 v0(1e-3, -2e-3, 1.5e-3), s0(0.7, -1.1, 0.9);   // every mode excited
    for (const double fraction : {0.98, 1.02}) {
        Oscillator probe = oscillator(1.0, 0.0, v0, s0);
        const double w_max = omega_max_one_bond(probe);
        Oscillator o = oscillator(fraction * 2.0 / w_max * probe.omega, 0.0, v0, s0);
        const double x_scale = v0.norm() / w_max;
        double largest = 0;
        Points amp;
        const int steps = 2000;
        bool blew_up = false;
        for (int n = 1; n <= steps; ++n) {
            try {
                advance(o.w);
            } catch (const InstabilityError&) {
                blew_up = true;
                break;
            }
            const double disp = (o.w.balls[1].position - Vec3(o.rest, 0, 0)).norm() / x_scale;
            if (!std::isfinite(disp)) {
                blew_up = true;
                break;
            }
            largest = std::max(largest, disp);
            if (n % 10 == 0) amp.emplace_back(n, std::log10(std::max(disp, 1e-300)));
        }
        if (fraction < 1.0)
            r.checks.push_back(at_most_check("max |u| / (|v0|/omega_max) over 2000 steps at 0.98 of 2/omega_max", 100.0,
                                             largest));
        else
            r.checks.push_back(at_least_check("max |u| / (|v0|/omega_max) over 2000 steps at 1.02 of 2/omega_max",
                                              1e6, blew_up ? 1e300 : largest));
        series.push_back({format_number(fraction) + " x 2/omega_max", amp, "lines"});
    }
    figure(ctx, r, "stability.png",
           {"Free ball on one bond: all modes excited", "step", "log10(|u| / (|v0|/omega_max))", series, 1.0, 1.0});
    r.summary = "omega_max from the 6-DOF stiffness of the ball on one bond (axial, twist, shear-rotation blocks).";
    return r;
}

// Convergence order of the leapfrog: x(T) at omega T = 10 for omega dt = 0.2 ... 0.025.
CaseResult convergence_order(const CaseContext& ctx)
{
    CaseResult r;
    const double v0 = 1.0e-3, omega_t = 10.0;
    Points errs;
    std::vector<double> e;
    for (const double wdt : {0.2, 0.1, 0.05, 0.025, 0.0125}) {
        Oscillator o = oscillator(wdt, 0.0, Vec3(v0, 0, 0), Vec3::Zero());
        const int n = static_cast<int>(std::lround(omega_t / wdt));
        for (int k = 0; k < n; ++k) advance(o.w);
        const double exact = v0 / o.omega * std::sin(o.omega * n * o.w.settings.dt);   // v(0) = v0 at x = 0
        e.push_back(std::abs(o.w.balls[1].position.x() - o.rest - exact) / (v0 / o.omega));
        errs.emplace_back(std::log10(wdt), std::log10(e.back()));
    }
    const double order = std::log2(e[e.size() - 2] / e.back());
    r.checks.push_back(absolute_check("observed order of x(T), last halving", 2.0, order, 0.05, "-"));
    // the leading error of v0 dt sin(n phi)/sin(phi): amplitude (omega dt)^2/8, phase (omega T)(omega dt)^2/24
    const double wdt = 0.0125;
    const double lead = wdt * wdt * std::abs(std::sin(omega_t) / 8.0 + omega_t * std::cos(omega_t) / 24.0);
    r.checks.push_back(relative_check("error at omega dt = 0.0125 vs (omega dt)^2 |sin(wT)/8 + wT cos(wT)/24|", lead,
                                      e.back(), 0.01));
    Points slope;
    for (const auto& pt : errs) slope.emplace_back(pt.first, std::log10(e.back()) + 2.0 * (pt.first - std::log10(0.0125)));
    PlotSpec spec{"Leapfrog convergence at omega T = 10", "log10(omega dt)", "log10(|x - x_exact| / amplitude)",
                  {{"engine", errs, "linespoints pt 7"}, {"slope 2", slope, "lines dt 2"}}, 1.0, 1.0};
    figure(ctx, r, "convergence.png", spec);
    r.summary = "Error of x(T) at omega dt = 0.2, 0.1, 0.05, 0.025, 0.0125: order " + format_number(order) + ".";
    return r;
}

// C7.5 local damping on the oscillator (omega dt = 1e-3: the late sign switch costs a
// first-order period error 4 alpha/(1 - alpha) omega dt/(2 pi), below 2e-3), and free fall.
CaseResult local_damping(const CaseContext& ctx)
{
    CaseResult r;
    const double v0 = 1.0e-3;
    std::vector<PlotSeries> series;
    for (const double alpha : {0.1, 0.3, 0.7}) {
        Oscillator o = oscillator(1.0e-3, alpha, Vec3(v0, 0, 0), Vec3::Zero());
        const double period = pi / o.omega * (1.0 / std::sqrt(1.0 + alpha) + 1.0 / std::sqrt(1.0 - alpha));
        std::vector<double> peaks, crossings;
        double u0 = 0, u1 = 0;
        Points trace;
        for (int n = 0; o.w.time < 3.2 * period; ++n) {
            advance(o.w);
            const double u2 = o.w.balls[1].position.x() - o.rest;
            if (n >= 2 && u1 > u0 && u1 >= u2) {   // parabola through the three samples
                const double den = u0 - 2 * u1 + u2, sh = 0.5 * (u0 - u2) / den;
                peaks.push_back(u1 - 0.25 * (u0 - u2) * sh);
            }
            if (n >= 1 && u1 < 0 && u2 >= 0) crossings.push_back(o.w.time - o.w.settings.dt * u2 / (u2 - u1));
            if (n % 50 == 0) trace.emplace_back(o.w.time / period, u2 * o.omega / v0);
            u0 = u1;
            u1 = u2;
        }
        const std::string tag = " (alpha_d = " + format_number(alpha) + ")";
        if (peaks.size() < 3 || crossings.size() < 2) throw std::runtime_error("local_damping: too few cycles traced");
        r.checks.push_back(relative_check("amplitude ratio per cycle (1-a)/(1+a)" + tag, (1 - alpha) / (1 + alpha),
                                          peaks[2] / peaks[1], 2e-3));
        r.checks.push_back(relative_check("period [s]" + tag, period, crossings[1] - crossings[0], 2e-3));
        series.push_back({"alpha_d = " + format_number(alpha), trace, "lines"});
    }
    {   // free fall from rest: the start half kick v^{1/2} = g dt/2 (theory.md §7.3; sign(0) = 0, undamped),
        // then (1 - alpha) g dt per step
        World w;
        Material mat;
        mat.name = "stone";
        mat.density = 2650.0;
        mat.contact_modulus = 1e9;
        mat.stiffness_ratio = 2.5;
        w.materials.push_back(mat);
        w.balls.push_back(make_ball(Vec3::Zero(), 1e-3, mat.density, 0));
        w.settings.gravity = Vec3(0, 0, -9.81);
        w.settings.local_damping = 0.7;
        w.settings.dt_fixed = 1e-5;
        w.settings.allow_unstable_dt = true;   // no spring: the estimate's limit does not apply
        prepare(w);
        const int n = 1000;
        for (int k = 0; k < n; ++k) advance(w);
        const double expected = -9.81 * 1e-5 * (0.5 + (n - 1) * (1.0 - 0.7));
        r.checks.push_back(relative_check("free fall v after 1000 steps, (1 - alpha) g [m/s] (alpha_d = 0.7)", expected,
                                          w.balls[0].velocity.z(), 1e-12));
    }
    figure(ctx, r, "damped_oscillation.png",
           {"Local damping of one spring", "time / damped period T", "x omega / v0", series, 1.0, 1.0});
    r.summary = "Oscillator of elastic_central_difference at omega dt = 1e-3, alpha_d = 0.1, 0.3, 0.7; one falling ball.";
    return r;
}

}  // namespace

std::vector<Case> elastic_cases()
{
    return {
        {"elastic_contact_stiffness", "Contact stiffness: 4 R E_c per ball, springs in series",
         "theory.md §1.1 (C1.1), seed Eqs. 1, 3", true, contact_stiffness},
        {"elastic_normal_overlap", "Normal overlap: F_n = K_n delta along an oblique normal",
         "theory.md §1.2 (C1.2), seed Eq. 1", true, normal_overlap},
        {"elastic_corotation_slip", "Co-rotation shear, Coulomb slip and elastic back-off",
         "theory.md §1.2-1.3 (C1.3), seed Eq. 1", true, corotation_slip},
        {"elastic_bond_disk", "Bond disk: A, I, J by quadrature; K_nb, K_sb, R_bar",
         "theory.md §2.1 (C2.1), seed Eqs. 2, 4, 5, 8", true, bond_disk_case},
        {"elastic_rim_stress", "Peripheral bond stresses: rim extremes of the stress fields",
         "theory.md §2.3 (C2.2), seed Eqs. 6, 7", true, rim_stress},
        {"elastic_two_ball_stretch", "Two bonded balls pulled apart", "theory.md §3 (a) (C3.1), seed Eq. 5", true,
         two_ball_stretch},
        {"elastic_two_ball_shear", "Two bonded balls sheared by co-rotation", "theory.md §3 (b) (C3.2), seed Eq. 5", true,
         two_ball_shear},
        {"elastic_two_ball_bending", "Two bonded balls bent by counter-rotation", "theory.md §3 (c) (C3.3)", true,
         two_ball_bending},
        {"elastic_two_ball_twist", "Two bonded balls twisted about the bond axis", "theory.md §3 (d) (C3.4)", true,
         two_ball_twist},
        {"elastic_two_ball_compression", "Bond and contact in parallel under compression", "theory.md §3 (f) (C3.7)",
         true, two_ball_compression},
        {"elastic_two_ball_break", "A bond stretched to failure", "theory.md §2.3, §3 (a) (C3.6), seed Eq. 6", true,
         two_ball_break},
        {"elastic_cantilever", "Bonded-ball cantilever by dynamic relaxation", "theory.md §4.1-4.3 (C4.8), §7.4", true,
         cantilever},
        {"elastic_normal_impact", "Head-on impact of two equal spheres", "theory.md §1.1-1.2, §7.1 (linear contact)",
         true, normal_impact},
        {"elastic_wall_impact", "A sphere bouncing on a rigid wall", "theory.md §1.1 (rigid wall), §7.1", true,
         wall_impact},
        {"elastic_oblique_impact", "Oblique impact with sliding friction", "theory.md §1.2 (Coulomb slip), §0.2", true,
         oblique_impact},
        {"elastic_central_difference", "Central difference: the discrete cosine and the limit omega dt = 2",
         "theory.md §7.1, §7.3 (C7.1)", true, central_difference},
        {"elastic_stability_limit", "The true stability limit 2/omega_max of a ball on a bond",
         "theory.md §7.3 (C7.3)", true, stability_limit},
        {"elastic_convergence_order", "Second-order convergence of the leapfrog", "theory.md §7.1, §7.3 (C7.1)", true,
         convergence_order},
        {"elastic_local_damping", "Local non-viscous damping: decay, period, free fall", "theory.md §7.4 (C7.5)", true,
         local_damping},
    };
}

}  // namespace adem::verify
