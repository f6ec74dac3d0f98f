// # Co-rotation shear, Coulomb slip and elastic back-off
//
// Spinning two touching balls with one common spin omega t about fixed centres shears
// their contact without changing its geometry (theory.md §1.3): the relative velocity at
// the contact point is d omega (t x n), so after a spin angle phi the incremental shear
// spring holds K_s d phi, capped by Coulomb slip at mu F_n (theory.md §1.2, seed Eq. 1).
// Turning the spin back, the force first backs off elastically and then slips the other
// way: an elastic-perfectly-plastic loop. This is check C1.3 of theory.md §10.
//
// The case is sharp because d, the overlap and n never change, so the incremental law has
// nothing to approximate: it must follow the piecewise-linear closed form to round-off at
// every one of 6000 steps, through the slip, the reversal and the reverse slip.
#include "cases/elastic/elastic_cases.hpp"
#include "cases/elastic/elastic_support.hpp"

#include "laws/linear_contact.hpp"

#include <algorithm>

namespace adem::verify {

namespace {

// ## Parameters
//
// With a spin increment of 1e-6 rad per step, K_s d dphi = 2 mN per step: f = 0.5 caps the
// force at mu K_n delta = 1 N after 500 steps; f = 10 (cap 20 N) never slips in the run,
// and f = 0 never carries any shear.
constexpr double radius = 1.0e-3;       // R_a = R_b [m]
constexpr double overlap = 1.0e-6;      // delta [m]
constexpr double k_n = 2.0e6;           // K_n [N/m]
constexpr double k_s = 1.0e6;           // K_s [N/m]
constexpr double dt = 1.0e-6;           // [s]
constexpr double omega = 1.0;           // common spin about z [rad/s]: dphi = 1e-6 rad per step
constexpr double frictions[] = {0.0, 0.5, 10.0};   // f [-]
constexpr int forward = 2000, back = 4000;         // steps of loading, then of reversal

}  // namespace

CaseResult elastic_corotation_slip(const CaseContext& ctx)
{
    CaseResult r;
    const double r_a = radius, r_b = radius, delta = overlap;
    const double d = r_a + r_b - delta;
    std::vector<PlotSeries> curves;
    for (const double f : frictions) {
        const LinearContact::Params p{k_n, k_s, f};
        const double cap = f * k_n * delta;
        LinearContact::State s;
        Points comp, ref;
        double worst = 0.0, phi = 0.0, phi_turn = 0.0, f_turn = 0.0;

        // ## The law, driven step by step, against the closed form
        //
        // n = x and t = z, so the contact point of A moves along +y while loading and the
        // shear force on A points along -y: F_s,y = -min(K_s d phi, mu K_n delta). After
        // the turn at phi_turn the force backs off by K_s d (phi_turn - phi) until it
        // reaches +mu K_n delta.
        for (int k = 1; k <= forward + back; ++k) {
            const double w = k <= forward ? omega : -omega;
            BodyMotion a, b;
            b.centre = Vec3(d, 0, 0);
            a.spin = b.spin = Vec3(0, 0, w);
            const ContactGeometry g = ball_ball_geometry(a, r_a, b, r_b);
            const LinearContact::Result res = LinearContact::update(p, s, g, dt);
            s = res.state;
            phi += w * dt;
            double expected;
            if (k <= forward) {
                expected = -std::min(k_s * d * phi, cap);
                if (k == forward) {
                    phi_turn = phi;
                    f_turn = expected;
                }
            } else {
                expected = std::min(f_turn + k_s * d * (phi_turn - phi), cap);
            }
            // ## Comparison
            //
            // The deviation is measured against the larger of |F_s| and one increment
            // K_s d dphi, so that the f = 0 run (zero force throughout) is compared on a
            // meaningful scale. The force is a sum of up to 6000 increments; where the
            // back-off crosses zero, the round-off of that sum (~1e-13 N) is compared with
            // one increment (2 mN), so the error there reaches a few 1e-11 (measured 4e-11
            // at f = 0.5). The tolerance 1e-10 is the matrix's (theory.md §10).
            const double got = res.force_on_a.y();
            const double scale = std::max(k_s * d * (omega * dt), std::abs(expected));
            worst = std::max(worst, std::abs(got - expected) / scale);
            if (k % 20 == 0) {
                comp.emplace_back(k * 1.0, got);
                ref.emplace_back(k * 1.0, expected);
            }
        }
        r.checks.push_back(within("F_s along the loading direction, f = " + format_number(f) +
                                      ": largest deviation / max(|F_s|, one increment)",
                                  0.0, worst, worst, "relative, largest over 6000 steps", 1e-10));
        curves.push_back(series("engine law, f = " + format_number(f), comp, "points pt 7 ps 0.5"));
        curves.push_back(series("closed form, f = " + format_number(f), ref));
    }
    figure(ctx, r, "shear_slip.png",
           {"Co-rotation: shear force on A, load 2000 steps then reverse", "step", "F_s,y on A [N]", curves, 1.0, 1.0});
    r.summary = "Overlap 1 um, K_n = 2e6, K_s = 1e6 N/m, d phi = " + fmt(omega * dt) +
                " rad per step: 2000 steps forward, 4000 back.";
    return r;
}

}  // namespace adem::verify
