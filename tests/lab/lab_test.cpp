// Laboratory tests on a prepared specimen (lab/): the affine algebra
// (theory.md §8.1, C8.1), the Voigt trends of an elastic bonded specimen against
// n = k_n/k_s (§8.2: E below the Voigt bound, E falling and nu rising with n), platen
// balance at a quasi-static rate, faster loading stiffer with Burger's bonds, the creep
// servo's stress error, and a reused (saved and loaded) specimen giving the same numbers.
// One small specimen (40 mm x 40 mm, dense PTF grading above 4.75 mm, ~160 balls).
#include "engine/step.hpp"
#include "io/checkpoint.hpp"
#include "lab/affine.hpp"
#include "lab/gauges.hpp"
#include "lab/lab_tests.hpp"
#include "specimen/preparation.hpp"
#include "support/cli.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace adem {
namespace {

// Design gradation of the 9.5 mm dense mixture [PTF2025] (source: tests/specimen/grading_test.cpp).
SpecimenSpec small_specimen(bool burgers)
{
    SpecimenSpec s;
    PackingSpec& p = s.packing;
    for (double x : {12.5, 9.5, 4.75, 2.36}) p.grading.sieve_m.push_back(1e-3 * x);
    p.grading.passing = {99.0, 90.0, 64.0, 41.0};
    p.grading.passing[0] = 100.0;   // top size 12.5 mm (99 % in the design: 1 % above is not modelled)
    p.grading.cutoff_m = 4.75e-3;
    p.mould_diameter_m = 40e-3;
    p.mould_height_m = 40e-3;
    p.solid_fraction = 0.55;
    p.seed = 7;
    p.material = {"aggregate", 2650.0, 1.0e9, 2.0, 0.5};
    BondSpec b;
    b.radius_multiplier = 0.5;
    b.stiffness_ratio = 2.0;
    b.tensile = {StrengthDistribution::Kind::constant, 1e12};
    b.shear = {StrengthDistribution::Kind::constant, 1e12};
    if (burgers) {   // mastic time-scaled: tau_m = 4 ms, tau_k = 1 ms (theory.md §9.2 ratios)
        b.law = BondSpec::Law::burgers_bond;
        b.burgers = MasticBurgers{2.0e9, 8.0e6, 1.0e9, 1.0e6};
    } else {
        b.law = BondSpec::Law::parallel_bond;
        b.modulus = 2.0e9;
    }
    s.bonds = b;
    s.gap_tolerance = 1e-4;
    s.seating_stress = 1e4;
    return s;
}

const World& elastic_specimen()
{
    static const World w = [] {
        SpecimenReport r;
        return prepare_specimen(small_specimen(false), r);
    }();
    return w;
}

const World& burgers_specimen()
{
    static const World w = [] {
        SpecimenReport r;
        return prepare_specimen(small_specimen(true), r);
    }();
    return w;
}

// Every shear spring of the specimen set to k_n / n (contacts, walls and bonds).
World with_stiffness_ratio(const World& base, double n)
{
    World w = base;
    for (auto& c : w.contacts) c.params.k_s = c.params.k_n / n;
    for (auto& c : w.wall_contacts) c.params.k_s = c.params.k_n / n;
    for (auto& b : w.bonds) {
        b.params.k_s = b.params.k_n / n;
    }
    for (Material& m : w.materials) m.stiffness_ratio = n;   // contacts made later
    // prepare() takes the time step from the specimen's rule, with these shear springs.
    return w;
}

TEST(AffineAlgebra, IsotropicFabricGivesTheClosedForms)
{
    // C8.1: the 12 icosahedron vertices are a spherical 5-design, so their fourth moments
    // are exactly isotropic: the projection must equal theory.md §8.1 to round-off.
    const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<AffineSpring> springs;
    const double k_n = 3.0e6, alpha = 0.3, ell = 2.0e-3;   // [N/m], [-], [m]
    for (double s1 : {-1.0, 1.0})
        for (double s2 : {-1.0, 1.0})
            for (const Vec3& v : {Vec3(0, s1, s2 * phi), Vec3(s1, s2 * phi, 0), Vec3(s2 * phi, 0, s1)})
                springs.push_back({ell * v.normalized(), k_n, alpha * k_n});
    const double volume = 1.0e-7;   // [m^3]
    const AffineEstimate e = affine_estimate(springs, volume);
    const double c = springs.size() * ell * ell / volume;   // sum l^2 / V [1/m]
    const double e_closed = c * k_n / 3.0 * (2.0 + 3.0 * alpha) / (4.0 + alpha);
    const double nu_closed = (1.0 - alpha) / (4.0 + alpha);
    std::printf("affine: E %.6e vs %.6e, nu %.6f vs %.6f\n", e.youngs, e_closed, e.poisson, nu_closed);
    EXPECT_NEAR(e.youngs / e_closed, 1.0, 1e-12);
    EXPECT_NEAR(e.poisson, nu_closed, 1e-12);
    EXPECT_NEAR(e.bulk / (c * k_n / 9.0), 1.0, 1e-12);
    // And the full tensor is isotropic: C_11 = lambda + 2 mu, C_12 = lambda, C_44 = mu.
    const double lambda = c * k_n * (1.0 - alpha) / 15.0, mu = c * k_n * (2.0 + 3.0 * alpha) / 30.0;
    EXPECT_NEAR(e.stiffness(0, 0) / (lambda + 2.0 * mu), 1.0, 1e-12);
    EXPECT_NEAR(e.stiffness(0, 1) / lambda, 1.0, 1e-12);
    EXPECT_NEAR(e.stiffness(3, 3) / mu, 1.0, 1e-12);
}

// Axial Young's modulus of the affine tensor: 1 / S_33, S = C^-1 (theory.md §8.2: the
// relaxed assembly is softer in every mode, so its compliance S_33 is larger).
double affine_axial_modulus(const World& w)
{
    const SpecimenGauges g = specimen_gauges(w);
    const AffineEstimate e = affine_estimate(affine_springs(w), g.area0 * g.height0);
    return 1.0 / e.stiffness.inverse()(2, 2);
}

UniaxialSpec small_strain_test(double rate)
{
    UniaxialSpec u;
    u.strain_rate = rate;   // [1/s]
    u.target_strain = 2.0e-4;
    u.record_every = 5;
    u.fit_fraction = 0.6;
    return u;
}

// The radial gauge (lab/gauges.hpp) is the least-squares fit of r = (1 + eps_r) r0 over the
// held lateral shell: a uniform radial stretch by eps gives eps exactly (to round-off,
// 1e-12), and a shell ball whose bonds broke and that flew off (here moved out to 3 r0)
// leaves the gauge instead of adding its 200 % to it.
TEST(LabGauges, RadialStrainIsTheShellStretchAndIgnoresABallBrokenFree)
{
    World w = elastic_specimen();
    const SpecimenGauges g = specimen_gauges(w);
    ASSERT_GT(g.shell.size(), 10u);
    const double eps = 1.0e-3;
    auto stretch = [&](BallId i, double factor) {
        Vec3& x = w.balls[i].position;
        x.x() = g.axis_point.x() + factor * (x.x() - g.axis_point.x());
        x.y() = g.axis_point.y() + factor * (x.y() - g.axis_point.y());
    };
    for (BallId i = 0; i < static_cast<BallId>(w.balls.size()); ++i) stretch(i, 1.0 + eps);
    EXPECT_NEAR(radial_strain(w, g), eps, 1e-12);

    const BallId k = g.shell.front();
    std::erase_if(w.bonds, [k](const auto& b) { return b.a == k || b.b == k; });
    stretch(k, 3.0 / (1.0 + eps));   // r = 3 r0, clear of every neighbour
    EXPECT_FALSE(held_balls(w)[k]);
    EXPECT_NEAR(radial_strain(w, g), eps, 1e-12);
}

TEST(LabVoigt, ElasticSpecimenFollowsTheTrendsAndStaysBelowTheBound)
{
    // theory.md §8.2 (C8.2): E_DEM <= E_V for a linear elastic assembly (no slip: small
    // strain), E increasing with alpha = 1/n (falling with n) and nu decreasing with alpha
    // (rising with n); E_DEM / E_V in the calibrated band (0.2, 1]. E_V is the axial modulus
    // 1/S_33 of the affine tensor of this anisotropic fabric. Quasi-static: rate 0.1/s,
    // loading over 2e-3 s = many wave transits (c ~ 600 m/s over 40 mm: 7e-5 s); the E_kin/W
    // check below keeps inertia out of the comparison. Slip off (mu huge) so the assembly is linear.
    std::vector<double> e, nu, ratio;
    for (double n : {1.0, 2.5, 10.0}) {
        World w = with_stiffness_ratio(elastic_specimen(), n);
        for (auto& c : w.contacts) c.params.mu = 1e9;
        for (auto& c : w.wall_contacts) c.params.mu = 1e9;
        w.settings.local_damping = 0.0;
        const double e_v = affine_axial_modulus(w);
        const UniaxialResult r = run_uniaxial(w, small_strain_test(0.1));
        e.push_back(r.youngs_modulus);
        nu.push_back(r.poisson_ratio);
        ratio.push_back(r.youngs_modulus / e_v);
        std::printf("n = %4.1f: E = %.4e Pa, E_V = %.4e Pa, E/E_V = %.3f, nu = %.3f, E_kin/W = %.2e, fit %g pts\n", n,
                    r.youngs_modulus, e_v, ratio.back(), r.poisson_ratio, r.max_kinetic_to_work, r.fit_points);
        EXPECT_LT(r.max_kinetic_to_work, 0.05);   // quasi-static: kinetic energy a small part of the work
        EXPECT_GT(ratio.back(), 0.2);
        EXPECT_LE(ratio.back(), 1.0);
    }
    EXPECT_GT(e[0], e[1]);   // E falls with n
    EXPECT_GT(e[1], e[2]);
    EXPECT_LT(nu[0], nu[1]);   // nu rises with n
    EXPECT_LT(nu[1], nu[2]);
}

// Poisson's ratio three ways (theory.md §11.3) on synthetic loading records: the specimen
// starts at a seating stress, stiffens nothing, and dilates with nu_1 = 0.2 up to eps_1 and
// nu_2 = 0.6 beyond (a specimen whose lateral response grows as bonds break), then unloads.
// The initial slope (first 10 % of the peak, all below eps_1) is nu_1; the secant at the peak is
// (nu_1 eps_1 + nu_2 (eps_p - eps_1)) / eps_p; the unloading records count for neither.
// Tolerance 1e-12: least squares of exactly collinear points (E: 1e-6, a slope of 1e9 Pa through
// stresses offset by the seating stress, rounded at 1e-16 of 1e4 Pa over strains of 1e-5).
TEST(LabUniaxial, PoissonRatioInitialSlopeAndSecantOfKnownRecords)
{
    const double e_mod = 1.0e9, sigma_s = 1.0e4, nu_1 = 0.2, nu_2 = 0.6, eps_1 = 1.0e-3, eps_p = 5.0e-3;
    std::vector<LabRecord> records;
    // the gauge reads r_0 at the start (a seated specimen), which the secant must count from
    const double r_0 = 1.0e-4;
    const auto radial = [&](double e) { return r_0 + (e <= eps_1 ? nu_1 * e : nu_1 * eps_1 + nu_2 * (e - eps_1)); };
    for (int k = 0; k <= 100; ++k) {
        LabRecord r;
        r.axial_strain = eps_p * k / 100.0;
        r.radial_strain = radial(r.axial_strain);
        r.stress = sigma_s + e_mod * r.axial_strain;
        records.push_back(r);
    }
    for (int k = 1; k <= 50; ++k) {   // unloading, laterally growing: must not count
        LabRecord r;
        r.phase = 1;
        r.axial_strain = eps_p * (1.0 - k / 100.0);
        r.radial_strain = radial(eps_p) + 1.0e-3 * k;
        r.stress = sigma_s + e_mod * (eps_p - r.axial_strain) * 0.1;
        records.push_back(r);
    }
    EXPECT_NEAR(loading_fit(records, 0.1).poisson_ratio, nu_1, 1.0e-12);
    EXPECT_NEAR(loading_fit(records, 0.1).youngs_modulus, e_mod, 1.0e-6 * e_mod);
    const double secant = (nu_1 * eps_1 + nu_2 * (eps_p - eps_1)) / eps_p;
    EXPECT_NEAR(poisson_secant(records), secant, 1.0e-12);
    EXPECT_GT(loading_fit(records, 0.4).poisson_ratio, nu_1);   // the 40 % window reaches past eps_1
    EXPECT_LT(loading_fit(records, 0.4).poisson_ratio, nu_2);
}

TEST(LabUniaxial, PlatensBalanceAtAQuasiStaticRate)
{
    // The specimen's net force is its mass times the acceleration of its centre, about 0 with
    // symmetric platens; what is left is the stress wave: top and bottom differ by about the
    // wave's share of the loading time, 2 H / (c T). At rate 0.3/s to 2e-4 (T = 6.7e-4 s,
    // H/c ~ 7e-5 s) that is < 0.25 at the start, averaged out later: assert the imbalance of
    // the loading stays below 0.1 of the peak once past 10 % of the target.
    World w = elastic_specimen();
    const UniaxialResult r = run_uniaxial(w, small_strain_test(0.3));
    double worst = 0.0;
    for (const LabRecord& rec : r.records)
        if (rec.phase == 0 && rec.axial_strain > 0.1 * 2.0e-4)
            worst = std::max(worst, std::abs(rec.stress_top - rec.stress_bottom) / r.peak_stress);
    std::printf("platen imbalance past 10 %% of the target: %.3e of the peak\n", worst);
    EXPECT_LT(worst, 0.1);
    // Unloading ends when the specimen leaves the platens or is back to zero strain.
    EXPECT_EQ(r.records.back().phase, 1);
    EXPECT_TRUE(r.records.back().stress <= 0.0 || r.records.back().axial_strain <= 0.0);
}

TEST(LabUniaxial, FasterLoadingGivesAStifferBurgersSpecimen)
{
    // A Burger's bond relaxes over tau_m = 4 ms: loading to 2e-4 at 1/s takes 0.2 ms (elastic,
    // E -> the K_m network), at 0.02/s 10 ms > tau_m (relaxed): E must rise with the rate
    // (theory.md §5.2: Phi(t)/t falls with t).
    double e_prev = 0.0;
    for (double rate : {0.02, 0.2, 1.0}) {
        World w = burgers_specimen();
        const UniaxialResult r = run_uniaxial(w, small_strain_test(rate));
        std::printf("rate %.2f /s: E = %.4e Pa (E_kin/W %.1e)\n", rate, r.youngs_modulus, r.max_kinetic_to_work);
        EXPECT_GT(r.youngs_modulus, e_prev);
        e_prev = r.youngs_modulus;
    }
}

TEST(LabCreep, ServoHoldsTheStressWithinItsStatedError)
{
    // Servo gain alpha = 0.5 (lab_tests.hpp): the platen corrects half its stress error per
    // step as seen through its own contacts; over the hold the error is the lag behind the
    // creep, largest at the kink where the ramp ends. Stated in lab_tests.hpp: RMS error
    // <= 2 %, max <= 10 % of the target. The strain must grow (creep).
    World w = burgers_specimen();
    CreepSpec c;
    c.stress = 5.0e4;
    c.ramp_time = 1.0e-3;
    c.duration = 4.0e-3;
    const CreepResult r = run_creep(w, c);
    std::printf("creep: stress error max %.2e, rms %.2e; strain %.3e -> %.3e\n", r.max_stress_error,
                r.rms_stress_error, r.strain_at_hold_start, r.strain_at_end);
    EXPECT_LT(r.rms_stress_error, 0.02);
    EXPECT_LT(r.max_stress_error, 0.10);
    EXPECT_GT(r.strain_at_end, 1.05 * r.strain_at_hold_start);   // Burger's bonds creep
}

TEST(LabRestart, ASavedAndLoadedSpecimenGivesTheSameNumbers)
{
    // The specimen file (io/checkpoint.hpp) stores every double exactly, so a test on the
    // loaded copy repeats the same operations on the same numbers: bitwise equal records.
    const std::filesystem::path dir = test::scratch_dir("lab_restart");
    save_checkpoint(elastic_specimen(), dir / "specimen.h5");
    World a = elastic_specimen();
    World b = load_checkpoint(dir / "specimen.h5");
    const UniaxialResult ra = run_uniaxial(a, small_strain_test(1.0));
    const UniaxialResult rb = run_uniaxial(b, small_strain_test(1.0));
    ASSERT_EQ(ra.records.size(), rb.records.size());
    for (std::size_t k = 0; k < ra.records.size(); ++k) {
        EXPECT_EQ(ra.records[k].stress, rb.records[k].stress) << k;
        EXPECT_EQ(ra.records[k].radial_strain, rb.records[k].radial_strain) << k;
    }
    EXPECT_EQ(ra.youngs_modulus, rb.youngs_modulus);
}

TEST(LabClumps, SpheresReplacedByRigidTwoBallClumpsOfTheSameMass)
{
    // Clumps: every sphere replaced by a two-ball clump of the same volume (aspect
    // ratio 1.5, bodies/clump.hpp): one clump per sphere, two pebbles each, the true solid
    // mass kept (density scaled, theory.md §7.2 choice) to round-off; the clumps stay rigid
    // through a test (pebble distance to 1e-12 of itself: the exact rotation of §7.2).
    SpecimenSpec spec = small_specimen(false);
    spec.packing.mould_diameter_m = spec.packing.mould_height_m = 30e-3;
    // Packed at 0.52, not looser: a 0.50 packing of clumps creeps under the seating platen
    // for 864 200 steps before its unbalanced-force ratio stays below 1e-3 (0.52: 200 100).
    spec.packing.solid_fraction = 0.52;
    spec.clump_fraction = 1.0;
    spec.clump_aspect_ratio = 1.5;
    PackingReport spheres;
    const World packed = pack_specimen(spec.packing, spheres);
    double sphere_mass = 0.0;
    for (const Ball& b : packed.balls) sphere_mass += b.mass;
    SpecimenReport r;
    World w = prepare_specimen(spec, r);
    ASSERT_EQ(r.clumps, packed.balls.size());
    ASSERT_EQ(w.clumps.size(), packed.balls.size());
    EXPECT_EQ(w.balls.size(), 2 * packed.balls.size());
    double clump_mass = 0.0;
    for (const Clump& c : w.clumps) clump_mass += c.mass;
    EXPECT_NEAR(clump_mass / sphere_mass, 1.0, 1e-12);
    std::vector<double> d0;
    for (const Clump& c : w.clumps) d0.push_back((w.balls[c.pebbles[1]].position - w.balls[c.pebbles[0]].position).norm());
    const UniaxialResult u = run_uniaxial(w, small_strain_test(1.0));
    double worst = 0.0;
    for (std::size_t k = 0; k < w.clumps.size(); ++k) {
        const Clump& c = w.clumps[k];
        const double d = (w.balls[c.pebbles[1]].position - w.balls[c.pebbles[0]].position).norm();
        worst = std::max(worst, std::abs(d - d0[k]) / d0[k]);
    }
    std::printf("clump specimen: %zu clumps, %zu bonds, E = %.3e Pa, pebble distance drift %.1e\n", w.clumps.size(),
                w.bond_count(), u.youngs_modulus, worst);
    EXPECT_LT(worst, 1e-12);
    EXPECT_GT(u.youngs_modulus, 0.0);
}

}  // namespace
}  // namespace adem
