// # Normal overlap: F_n = K_n delta along an oblique normal
//
// The linear contact's normal force is in total form (theory.md §1.2, seed Eq. 1): while
// two balls overlap by delta = R_a + R_b - d > 0 it is F_n = K_n delta, compression
// positive, and the force on A is -F_n n with n pointing from A to B (theory.md §0.2).
// The law applies no couple of its own, and a gap leaves neither force nor memory. This
// is check C1.2 of theory.md §10.
//
// The case calls the law alone, `LinearContact::update`, on geometries built by
// `ball_ball_geometry` along the normal (1, 2, -2)/3, so that every component of the force
// vector is non-zero and a sign or component slip cannot hide.
#include "cases/elastic/elastic_cases.hpp"
#include "cases/elastic/elastic_support.hpp"

#include "laws/linear_contact.hpp"

#include <algorithm>

namespace adem::verify {

namespace {

// ## Parameters
constexpr double k_n = 2.0e6;      // K_n [N/m]
constexpr double k_s = 1.0e6;      // K_s [N/m] (no shear motion here)
constexpr double friction = 0.5;   // mu [-]
constexpr double radius_a = 1.0e-3, radius_b = 2.0e-3;   // R_a, R_b [m]
constexpr double overlap_step = 1.0e-5;   // the overlaps are 1 ... 20 times this [m]
constexpr int overlaps = 20;
constexpr double dt = 1e-6;        // [s]; the normal force does not depend on it

}  // namespace

CaseResult elastic_normal_overlap(const CaseContext& ctx)
{
    CaseResult r;
    const LinearContact::Params p{k_n, k_s, friction};
    const Vec3 n = Vec3(1.0, 2.0, -2.0).normalized();

    // ## The law against K_n delta
    //
    // A sits at the origin and B at (R_a + R_b - delta) n. The overlap the law sees is
    // computed back from the centres, d - R_a - R_b, so it carries a round-off of about
    // eps d / delta, below 1e-13 even at the smallest overlap: a relative tolerance of 1e-12
    // on the force vector. The couple must be exactly zero, since the law never makes one.
    Points computed, reference;
    double worst_force = 0.0, worst_couple = 0.0;
    for (int k = 1; k <= overlaps; ++k) {
        const double delta = overlap_step * k;
        BodyMotion a, b;
        b.centre = a.centre + (radius_a + radius_b - delta) * n;
        const ContactGeometry g = ball_ball_geometry(a, radius_a, b, radius_b);
        const LinearContact::Result res = LinearContact::update(p, {}, g, dt);
        const Vec3 expected = -p.k_n * delta * n;   // theory.md §1.2, on A
        worst_force = std::max(worst_force, (res.force_on_a - expected).norm() / expected.norm());
        worst_couple = std::max(worst_couple, res.couple_on_a.norm());
        computed.emplace_back(delta, res.force_n);
        reference.emplace_back(delta, p.k_n * delta);
        if (k == overlaps)
            r.checks.push_back(relative_check("F_n at delta = 0.2 mm [N]", p.k_n * delta, res.force_n, 1e-12));
    }
    r.checks.push_back(within("|F_on_A + K_n delta n| / |K_n delta| over 20 overlaps", 0.0, worst_force, worst_force,
                              "relative, largest", 1e-12));
    r.checks.push_back(absolute_check("|couple on A| [N m]", 0.0, worst_couple, 0.0, "N m"));

    // ## A gap of 1 nm
    //
    // Apart, the law must return exactly nothing: no force, and no stored shear.
    BodyMotion a, b;
    b.centre = (radius_a + radius_b + 1e-9) * n;
    const LinearContact::Result apart =
        LinearContact::update(p, {}, ball_ball_geometry(a, radius_a, b, radius_b), dt);
    r.checks.push_back(absolute_check("|force| with a 1 nm gap [N]", 0.0, apart.force_on_a.norm(), 0.0, "N"));

    figure(ctx, r, "normal_force.png",
           {"Linear contact, oblique normal: F_n against overlap", "overlap delta [um]", "F_n [N]",
            {series("LinearContact::update", computed, "points pt 7"), series("K_n delta (theory.md §1.2)", reference)},
            1e6, 1.0});
    r.summary = "Normal n = (1, 2, -2)/3, radii 1 and 2 mm, K_n = 2e6 N/m, overlaps " + fmt(overlap_step * 1e6) + "-" +
                fmt(overlaps * overlap_step * 1e6) + " um.";
    return r;
}

}  // namespace adem::verify
