// # The Burger's point contact
//
// An unbonded contact between two balls of mastic can carry a Burger's law itself: a normal
// and a shear Burger's channel at the contact point, active while the balls overlap, driven by
// the change of overlap and by the shear increment, with Coulomb slip and no tension
// (laws/burgers_contact.hpp, theory.md §20.1). Two closed forms of theory.md §20.2 are checked.
// With both dashpots locked the contact is the linear contact of theory.md §1 with k_n = K_m and
// k_s = K_m / n_b, over approach, shear into slip, and separation. Approached at a constant rate
// v from touching, the normal force is F = v Phi(t) (theory.md §5.2), second order in dt.
//
// The case is sharp because the elastic limit is compared with a different law over a history
// that reaches every branch of both (sticking, slipping, unloading, separating), and because
// the constant approach goes through the whole engine, contact detection included: the contact
// is born at touch, on a step boundary, and from there the trapezoid's bound and its order
// apply.
#include "cases/burgers/burgers_cases.hpp"
#include "cases/burgers/burgers_case_support.hpp"

#include "engine/step.hpp"
#include "geometry/contact_geometry.hpp"
#include "laws/burgers_contact.hpp"
#include "laws/linear_contact.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace adem::verify {

using namespace burgers;

namespace {

// ## Parameters
//
// Unequal balls; a contact channel with tau_m = 2 s, tau_k = 0.5 s and K_k = K_m/2 (in N/m
// and N s/m: a point contact has its constants per contact, theory.md §6.2). The approach is
// slow against the balls' size, and the ladder of steps halves dt twice.
constexpr double r_a = 1e-3;                   // radius of ball a          [m]
constexpr double r_b = 1.5e-3;                 // radius of ball b          [m]
constexpr double n_b = 2.0;                    // shear ratio K_m / K_m,s   [-]
constexpr double mu = 0.4;                     // friction coefficient      [-]
constexpr double dt = 1e-4;                    // step of the elastic limit [s]
constexpr int elastic_steps = 600;             // 200 approach, 200 shear, 200 separation [-]
constexpr Constants channel{1e5, 2e5, 5e4, 2.5e4};   // K_m, C_m, K_k, C_k [N/m, N s/m]
constexpr double density = 2650.0;             // of both balls             [kg/m^3]
constexpr double v = 1e-6;                     // approach rate             [m/s]
constexpr double t_end = 4.0;                  // approach duration, 2 tau_m [s]
constexpr int ladder[] = {100, 200, 400};      // steps: dt = t_end / n     [-]

}  // namespace

CaseResult burgers_point_contact(const CaseContext& ctx)
{
    CaseResult res;
    const Constants& c = channel;

    // ## The elastic limit against the linear contact
    //
    // One BurgersContact with C_m = C_k = inf and one LinearContact, driven by the same
    // kinematics of two balls: ball a approaches for 200 steps, then shears with a slow spin
    // (which brings the contact into slip), then separates. The Burger's normal force sums
    // overlap increments while the linear one multiplies the overlap, so they agree to
    // round-off of a few eps of the peak per step: 1e-12 of the peak force over 600 steps. The
    // history must actually reach slip, or the comparison would not cover that branch.
    const BurgersContact::Params pb = burgers_contact_params({c.k_maxwell, inf, c.k_kelvin, inf}, n_b, mu);
    const LinearContact::Params pl{c.k_maxwell, c.k_maxwell / n_b, mu};
    BodyMotion a{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()}, b{Vec3(r_a + r_b, 0, 0), Vec3::Zero(), Vec3::Zero()};
    BurgersContact::State sb;
    LinearContact::State sl;
    double worst = 0.0, peak = 0.0;
    int slid = 0;
    Points el_b, el_l;
    for (int k = 1; k <= elastic_steps; ++k) {
        a.velocity = k <= 200 ? Vec3(1e-4, 0, 0) : k <= 400 ? Vec3(2e-5, 3e-4, -1e-4) : Vec3(-1.6e-4, 1e-4, 0);
        a.spin = k > 200 ? Vec3(0.5, 0.2, -0.3) : Vec3::Zero();
        const ContactGeometry g = ball_ball_geometry(a, r_a, b, r_b);
        const BurgersContact::Result rb = BurgersContact::update(pb, sb, g, dt);
        const LinearContact::Result rl = LinearContact::update(pl, sl, g, dt);
        sb = rb.state, sl = rl.state;
        slid += rl.sliding;
        peak = std::max(peak, rl.force_on_a.norm());
        worst = std::max(worst, (rb.force_on_a - rl.force_on_a).norm());
        el_b.emplace_back(k, rb.force_on_a.norm()), el_l.emplace_back(k, rl.force_on_a.norm());
        a.centre += dt * a.velocity;
    }
    worst /= peak;
    res.checks.push_back(at_most_check("elastic limit vs linear contact, 600 steps incl. slip and separation (max / peak |F|)", 1e-12, worst));
    res.checks.push_back(at_least_check("steps in Coulomb slip (the history reaches slip)", 1.0, slid));

    // ## Constant approach through the engine
    //
    // Two held balls, the ball-ball law `burgers`, ball a moving towards b at v from touching.
    // The contact's own overlap tells its time, t = overlap / v, so each row is compared with
    // v Phi(t) at exactly the state's time. At the coarsest dt the error must be within the
    // trapezoid's ramp bound (burgers_case_support.hpp); across the ladder the observed order
    // must be at least 1.95, as for the channel alone (theory.md §10, C5.5).
    Points dem, cf;
    std::vector<double> errors, dts;
    for (int n : ladder) {
        const double h = t_end / n;
        World w = two_balls(r_a, r_b, 0.0, density);
        w.ball_ball_law = BallBallLaw::burgers;
        w.burgers_contact = {params_of(c), n_b};
        w.balls[0].fixed = w.balls[1].fixed = true;
        w.balls[0].velocity = Vec3(v, 0, 0);
        w.settings.dt_fixed = h;
        prepare(w);
        double e = 0.0, peak_f = 0.0;
        for (int k = 1; k <= n + 1; ++k) {
            advance(w);
            if (w.burgers_contacts.empty() || w.burgers_contacts[0].state.normal_dir.isZero()) continue;
            const auto& s = w.burgers_contacts[0].state;
            const double t = s.overlap / v;
            const double want = oracle::ramp_force(c, v, t);
            peak_f = std::max(peak_f, want);
            e = std::max(e, std::abs(s.normal.force - want));
            if (n == ladder[0]) dem.emplace_back(t, s.normal.force), cf.emplace_back(t, want);
        }
        errors.push_back(e / peak_f), dts.push_back(h);
        if (n == ladder[0])
            res.checks.push_back(within("engine: F_n vs v Phi(t), dt = " + fmt(h) + " s", 0.0, e, e / ramp_bound(c, v, h),
                                        "max abs error / trapezoid bound v sum w_i (r_i dt)^2/12", 1.0));
    }
    for (std::size_t i = 0; i + 1 < errors.size(); ++i)
        res.checks.push_back(at_least_check("order of F_n = v Phi, dt " + fmt(dts[i]) + " -> " + fmt(dts[i + 1]) + " s", 1.95,
                                            observed_order(errors[i], errors[i + 1])));

    // ## The figures
    //
    // approach.png: the engine's F_n on v Phi(t) at the coarsest dt; elastic_limit.png: |F| of
    // both laws, rising, capped by slip, back to zero at separation.
    figure(ctx, res, "approach.png", {"Burger's point contact approached at a constant rate v = 1 um/s (engine, dt = 0.04 s)",
                                      "t [s]", "F_n [mN]",
                                      {series("DEM", dem, "linespoints pt 7 ps 0.5"), series("v Phi(t)", cf, "lines dt 2")}, 1.0, 1e3});
    figure(ctx, res, "elastic_limit.png", {"Elastic limit of the Burger's contact: |F on A| against the linear contact",
                                           "step", "|F| [N]",
                                           {series("Burger's contact, C = inf", el_b), series("linear contact", el_l, "points pt 6 ps 0.6")}});
    res.summary = "elastic limit " + fmt(worst) + "; F = v Phi error " + fmt(errors[0]) + " of max F, order " +
                  fmt(observed_order(errors[1], errors[2]), 4);
    return res;
}

}  // namespace adem::verify
