// Local non-viscous damping (theory.md §7.4, check C7.5).
//
// Oscillator: a free ball bonded to a fixed ball, axial mode, k = K_nb A (linear
// contact off). With F_d = -alpha |F| sign(v), the outward quarter cycles run at
// omega sqrt(1 + alpha) and the return quarters at omega sqrt(1 - alpha), so
//   amplitude ratio per cycle (1 - alpha)/(1 + alpha),
//   period T = (pi/omega) (1/sqrt(1 + alpha) + 1/sqrt(1 - alpha)).
// Discrete run: the damping takes the sign of v^{n-1/2} (§7.4), so at each turning
// point, where |F| = kA is largest, the jump 2 alpha k A of the damping force lands
// up to one step late. That kick dv <= 2 alpha omega^2 A dt at v ~ 0 shifts the next
// zero crossing by dv / (A omega'^2) <= 2 alpha/(1 - alpha) dt (omega' = omega sqrt(1 - alpha)):
// two turning points per cycle give |dT/T| <= 4 alpha/(1 - alpha) omega dt / (omega T),
// a FIRST-order error (1.1e-2 at alpha = 0.7, omega dt = 0.01). The amplitude is only
// touched at second order (the kick acts at v ~ 0). So C7.5's 2e-3 needs omega dt = 1e-3.
#include "support/world_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace adem {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double radius = 1e-3;

struct Oscillator {
    World w;
    double omega = 0.0;
};

Oscillator oscillator(double alpha, double omega_dt)
{
    Oscillator o;
    o.w = test::world_from_positions({Vec3::Zero(), Vec3(2.0 * radius, 0, 0)}, radius,
                                     test::material(2650.0, 1e9, 2.5, 0.0));
    o.w.ball_ball_law = BallBallLaw::none;
    o.w.balls[0].fixed = true;
    bond_pairs(o.w, test::bond_spec(1e9, 2.5, 0.5, 1e30, 1e30), {{0, 1}});
    const double k = ParallelBond::stiffness(o.w.bonds[0].params).normal;
    o.omega = std::sqrt(k / o.w.balls[1].mass);
    o.w.balls[1].velocity = Vec3(1e-3, 0, 0);
    o.w.settings.local_damping = alpha;
    o.w.settings.dt_fixed = omega_dt / o.omega;
    prepare(o.w);
    return o;
}

// Peaks (parabola through the three samples around each local maximum of x - x_rest)
// and upward zero crossings (linear interpolation), over `cycles` cycles.
struct Trace {
    std::vector<double> peaks;       // [m]
    std::vector<double> crossings;   // [s]
};

Trace trace(Oscillator& o, double cycles, double alpha)
{
    Trace t;
    const double rest = 2.0 * radius;
    const double period = pi / o.omega * (1.0 / std::sqrt(1.0 + alpha) + 1.0 / std::sqrt(1.0 - alpha));
    double u0 = 0.0, u1 = 0.0;
    int n = 0;
    while (o.w.time < cycles * period) {
        advance(o.w);
        const double u2 = o.w.balls[1].position.x() - rest;
        if (n >= 2 && u1 > u0 && u1 >= u2) {
            const double denom = u0 - 2.0 * u1 + u2;
            const double shift = 0.5 * (u0 - u2) / denom;
            t.peaks.push_back(u1 - 0.25 * (u0 - u2) * shift);
        }
        if (n >= 1 && u1 < 0.0 && u2 >= 0.0)
            t.crossings.push_back(o.w.time - o.w.settings.dt * u2 / (u2 - u1));
        u0 = u1;
        u1 = u2;
        ++n;
    }
    return t;
}

TEST(DampingLocal, AmplitudeRatioPerCycleAndPeriod)
{
    for (double alpha : {0.1, 0.3, 0.7}) {
        Oscillator o = oscillator(alpha, 1e-3);
        const Trace t = trace(o, 3.2, alpha);
        ASSERT_GE(t.peaks.size(), 3u) << alpha;
        ASSERT_GE(t.crossings.size(), 2u) << alpha;
        const double ratio = (1.0 - alpha) / (1.0 + alpha);   // theory.md §7.4
        const double period = pi / o.omega * (1.0 / std::sqrt(1.0 + alpha) + 1.0 / std::sqrt(1.0 - alpha));
        for (std::size_t k = 0; k + 1 < t.peaks.size(); ++k)
            EXPECT_NEAR(t.peaks[k + 1] / t.peaks[k] / ratio, 1.0, 2e-3) << "alpha " << alpha << " cycle " << k;
        for (std::size_t k = 0; k + 1 < t.crossings.size(); ++k)
            EXPECT_NEAR((t.crossings[k + 1] - t.crossings[k]) / period, 1.0, 2e-3) << "alpha " << alpha;
        // First peak: the outward quarter at omega sqrt(1 + alpha) from v0.
        EXPECT_NEAR(t.peaks[0] / (1e-3 / (o.omega * std::sqrt(1.0 + alpha))), 1.0, 2e-3) << alpha;
        std::printf("alpha %.1f: ratio err %.2e period err %.2e\n", alpha,
                    t.peaks[1] / t.peaks[0] / ratio - 1.0, (t.crossings[1] - t.crossings[0]) / period - 1.0);
    }
}

// The period error is first order and within the turning-point bound of the file head.
TEST(DampingLocal, PeriodErrorWithinTheSignLagBound)
{
    for (double alpha : {0.3, 0.7})
        for (double omega_dt : {0.02, 0.01, 0.005}) {
            Oscillator o = oscillator(alpha, omega_dt);
            const Trace t = trace(o, 3.2, alpha);
            const double omega_t = pi * (1.0 / std::sqrt(1.0 + alpha) + 1.0 / std::sqrt(1.0 - alpha));
            const double bound = 4.0 * alpha / (1.0 - alpha) * omega_dt / omega_t;
            for (std::size_t k = 0; k + 1 < t.crossings.size(); ++k)
                EXPECT_LE(std::abs((t.crossings[k + 1] - t.crossings[k]) * o.omega / omega_t - 1.0), bound)
                    << "alpha " << alpha << " omega dt " << omega_dt;
        }
}

TEST(DampingLocal, FreeFallAcceleratesAtOneMinusAlphaG)
{
    for (double alpha : {0.0, 0.1, 0.3, 0.7}) {
        World w = test::world_from_positions({Vec3::Zero()}, radius, test::material(2650.0, 1e9, 2.5, 0.0));
        w.ball_ball_law = BallBallLaw::none;
        w.settings.gravity = Vec3(0, 0, -9.81);
        w.settings.local_damping = alpha;
        w.settings.dt_fixed = 1e-6;
        prepare(w);
        advance(w);   // the first kick starts from rest: sign(0) = 0, undamped
        EXPECT_LT(w.balls[0].velocity.z(), 0.0);
        const double v1 = w.balls[0].velocity.z();
        const int steps = 1000;
        for (int n = 0; n < steps; ++n) advance(w);
        const double a = (w.balls[0].velocity.z() - v1) / (steps * w.settings.dt);
        // theory.md §7.4: (1 - alpha) g, exact per step; round-off of 1000 sums
        EXPECT_NEAR(a / (-(1.0 - alpha) * 9.81), 1.0, 1e-10) << alpha;
    }
}

}  // namespace
}  // namespace adem
