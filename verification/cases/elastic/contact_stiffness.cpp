// # Contact stiffness: 4 R E_c per ball, springs in series
//
// Every ball carries a normal spring k_n = 4 R E_c (seed Eq. 1) and a shear spring k_n / n
// (seed Eq. 3). Where two bodies touch, their springs act in series, and a rigid wall
// leaves the ball's own spring; the pair's friction is the smaller of the two coefficients
// (theory.md §1.1, check C1.1 of the verification matrix, theory.md §10).
//
// The case is sharp because it reads the pair springs the engine assembled for itself in
// `prepare()`, exactly as in a run, for size ratios 1 and 10 and stiffness ratios from 1 to
// 100, against a wall with a spring of its own and a rigid one. A factor 2 in the series
// rule, a swapped radius or a wall combined the wrong way is an error of order 1.
#include "cases/elastic/elastic_cases.hpp"
#include "cases/elastic/elastic_support.hpp"

#include "engine/step.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace adem::verify {

namespace {

// ## Parameters
//
// Ball A is the small ball; B is as large or ten times larger. The two balls overlap by a
// tenth of a micrometre, and so do the two walls with A, so that `prepare()` finds all
// three pairs.
constexpr double radius_a = 1.0e-3;            // R_a [m]
constexpr double size_ratios[] = {1.0, 10.0};  // R_b / R_a [-]
constexpr double stiffness_ratios[] = {1.0, 2.5, 100.0};   // n [-]
constexpr double contact_modulus = 1.0e9;      // E_c [Pa]
constexpr double density = 2650.0;             // [kg/m^3]
constexpr double ball_friction = 0.5;          // f [-]
constexpr double wall_friction = 0.3;          // f_w of both walls [-]
constexpr double soft_wall_k_n = 3.0e6;        // k_n^w of the soft wall [N/m]
constexpr double soft_wall_k_s = 1.0e6;        // k_s^w of the soft wall [N/m]
constexpr double overlap = 1e-7;               // of every pair [m]

}  // namespace

CaseResult elastic_contact_stiffness(const CaseContext&)
{
    CaseResult r;
    for (const double ratio : size_ratios) {
        for (const double n : stiffness_ratios) {
            // ## The pairs the engine builds
            //
            // A rigid floor below A and a soft ceiling above it; B beside A along x.
            World w;
            w.materials.push_back({.name = "stone", .density = density, .contact_modulus = contact_modulus,
                                   .stiffness_ratio = n, .friction = ball_friction});
            const double r_a = radius_a, r_b = ratio * radius_a;
            w.balls.push_back(make_ball(Vec3::Zero(), r_a, density, 0));
            w.balls.push_back(make_ball(Vec3(r_a + r_b - overlap, 0, 0), r_b, density, 0));
            Wall rigid;
            rigid.name = "rigid";
            rigid.point = Vec3(0, 0, -r_a + overlap);
            rigid.direction = Vec3::UnitZ();
            rigid.friction = wall_friction;
            Wall soft = rigid;
            soft.name = "soft";
            soft.point = Vec3(0, 0, r_a - overlap);
            soft.direction = -Vec3::UnitZ();
            soft.k_n = soft_wall_k_n;
            soft.k_s = soft_wall_k_s;
            w.walls = {rigid, soft};
            w.settings.dt_fixed = 1e-12;
            w.settings.allow_unstable_dt = true;
            prepare(w);
            if (w.contacts.size() != 1 || w.wall_contacts.size() < 2)
                throw std::runtime_error("contact_stiffness: the engine did not find the 1 ball pair and 2 wall pairs");

            // ## The closed form, and the comparison
            //
            // The per-ball springs 4 R E_c, combined in series (theory.md §1.1). The engine
            // does a handful of multiplications and one division, so its round-off is a few
            // 1e-16: a relative tolerance of 1e-12 leaves room for that and for nothing
            // else. The friction is a choice between two given numbers, so it must be exact.
            const std::string tag = " (R_b/R_a = " + format_number(ratio) + ", n = " + format_number(n) + ")";
            const double k_a = 4.0 * r_a * contact_modulus, k_b = 4.0 * r_b * contact_modulus;   // seed Eq. 1
            const double k_n = in_series(k_a, k_b);
            r.checks.push_back(relative_check("ball-ball K_n [N/m]" + tag, k_n, w.contacts[0].params.k_n, 1e-12));
            r.checks.push_back(relative_check("ball-ball K_s = K_n/n [N/m]" + tag, k_n / n, w.contacts[0].params.k_s, 1e-12));
            for (const auto& wc : w.wall_contacts) {
                if (wc.ball != 0) continue;
                const Wall& wall = w.walls[wc.wall];
                r.checks.push_back(relative_check("ball-wall K_n, " + wall.name + " wall [N/m]" + tag,
                                                  in_series(k_a, wall.k_n), wc.params.k_n, 1e-12));
                r.checks.push_back(absolute_check("ball-wall mu = min(f, f_w), " + wall.name + tag,
                                                  std::min(ball_friction, wall.friction), wc.params.mu, 0.0, "-"));
            }
            // Two equal balls give the short form of theory.md §1.1.
            if (ratio == 1.0)
                r.checks.push_back(relative_check("equal balls K_n = 2 R E_c [N/m]" + tag, 2.0 * r_a * contact_modulus,
                                                  w.contacts[0].params.k_n, 1e-12));
        }
    }
    r.summary = "Pair springs built by the engine (prepare) for size ratios 1 and 10, n = 1, 2.5, 100, a rigid "
                "and a soft wall.";
    return r;
}

}  // namespace adem::verify
