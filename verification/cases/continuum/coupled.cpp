// # Graded Burger's specimen vs the homogeneous Burger's continuum (fitted and affine)
//
// Can a bonded Burger's specimen be described as a homogeneous uniaxial Burger's material
// (theory.md §9)? Two ways give the continuum's four constants (E1, eta1, E2, eta2):
//
// - the fit (theory.md §16): least squares of the closed form of §9.2 to the DEM's whole
//   constant-rate test, loading and unloading while the specimen is still pressed; the
//   constants then predict a different test, creep under the DEM's own stress history;
// - the affine prediction (theory.md §9.3): the estimate of §8.1 applied to each Burger's
//   constant of the bonds, which has the mastic's times exactly.
//
// The specimen is a mixture: its aggregate contacts are linear elastic springs in parallel with
// the bonds (theory.md §6.3), so it is not a Burger's material and no exact answer exists. The
// checks are the honest expectation of §9.3 and §16.3: the fit matches the test it was fitted
// to within 10 % of the peak, the creep prediction is bounded only loosely enough to catch a
// broken pipeline, and the fitted E1 lies in the band of §8.2 below the affine modulus of all
// the instantaneous springs. The fit to the loading branch alone (§9.3's recipe, not well posed
// here: see its note) is kept and reported.
//
// The --full case (coupled_refined.cpp) runs the same program on a larger specimen at half the
// time step.
#include "cases/continuum/continuum_cases.hpp"

#include "cases/case_support.hpp"
#include "cases/continuum/continuum_support.hpp"

#include "lab/gauges.hpp"
#include "lab/lab_tests.hpp"

#include <algorithm>
#include <cmath>

namespace adem::verify {

using oracle::BurgersMaterial;

namespace {

// ## The specimen and its tests
//
// paper/scenes/dense_graded.toml as read: its grading, aggregate contacts, Burger's bonds (the
// time-scaled mastic, n_b, lambda, strengths), seed, time-step rule and both of its tests
// (uniaxial loading and unloading; creep with its ramp and hold), each on its own copy of the
// specimen. Only the mould is made smaller, as the studies' --quick versions do
// (paper/studies/*.toml: 30 mm at solid fraction 0.54), and the tests record every 10 steps
// instead of 50, for more points to fit.
constexpr CoupledSize quick{.mould = 0.03, .solid_fraction = 0.54, .time_step_factor = 1.0};
constexpr int record_every = 10;   // steps between records of both tests [-]

// A DEM branch of the test: time and the stress (or strain) increment.
struct Branch {
    std::vector<double> t, value;
};

double rms(const std::vector<double>& a, const std::vector<double>& b)
{
    double s = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
    return std::sqrt(s / static_cast<double>(a.size()));
}

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b)
{
    double s = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) s = std::max(s, std::abs(a[i] - b[i]));
    return s;
}

// What the case measures, checked or reported.
struct CoupledNumbers {
    std::size_t balls = 0, bonds = 0;
    BurgersFit fit;
    BurgersMaterial affine;
    double e_v_inst = 0.0;   // affine axial modulus of all the instantaneous springs (bonds K_m + contacts)
    BurgersFit fit_loading;   // to the loading branch alone
    double fit_rms = 0.0, creep_max = 0.0;                                  // the fit to the whole test
    double loading_rms = 0.0, loading_unload = 0.0, loading_creep = 0.0;   // the loading-only fit
    double affine_load = 0.0, affine_unload = 0.0, affine_creep = 0.0, affine_scaled_load = 0.0;
    double t0_dem = 0.0, t0_fit = 0.0;
    double first_start_chi2_ratio = 1.0;   // chi^2 from the affine start alone / the best chi^2 [-]
};

}  // namespace

CaseResult continuum_coupled(const CaseContext& ctx) { return coupled_at(ctx, quick); }

CaseResult coupled_at(const CaseContext& ctx, const CoupledSize& size)
{
    CaseResult r;
    // ## The DEM runs
    Scene scene;
    SpecimenSpec spec = scene_specimen(ctx, "dense_graded.toml", &scene, size.mould, size.solid_fraction);
    spec.dt_safety *= size.time_step_factor;
    SpecimenReport rep;
    const World specimen = prepare_specimen(spec, rep);
    UniaxialSpec u;
    CreepSpec cs;
    for (const LabTest& t : scene.tests) {
        if (t.kind == LabTest::Kind::uniaxial) u = t.uniaxial;
        if (t.kind == LabTest::Kind::creep) cs = t.creep;
    }
    u.record_every = record_every;
    cs.record_every = record_every;
    World wu = specimen;
    const UniaxialResult ur = run_uniaxial(wu, u);
    World wc = specimen;
    const CreepResult cr = run_creep(wc, cs);

    // ## The affine prediction and the instantaneous bound
    //
    // Per Burger's constant, the axial modulus 1/S_33 of the affine tensor of the bonds'
    // channels (theory.md §9.3), over the volume between the platens; and E_V,inst, that of
    // every spring the instantaneous response sees, the bonds' K_m and the touching contacts.
    CoupledNumbers k;
    k.balls = specimen.balls.size();
    k.bonds = specimen.bond_count();
    const SpecimenGauges g = specimen_gauges(specimen);
    const double volume = g.area0 * g.height0;
    k.affine = affine_burgers_material(specimen, volume);
    k.e_v_inst = axial_modulus(affine_estimate(affine_springs(specimen), volume));

    // ## The DEM branches, as increments over the seating stress (the comparison is linear)
    const double sigma_seat = ur.records.front().stress;
    const double eps_dot = u.strain_rate;
    Branch load, unload;
    double t_turn = u.target_strain / u.strain_rate;
    for (const LabRecord& rec : ur.records) {
        if (rec.phase == 0) {
            if (rec.time > 0.0) load.t.push_back(rec.time), load.value.push_back(rec.stress - sigma_seat);
            t_turn = rec.time;
        } else {
            unload.t.push_back(rec.time);
            unload.value.push_back(rec.stress - sigma_seat);
        }
    }
    const double t1_dem = t_turn;   // the DEM turned at the first step with eps >= target
    double peak = 0.0;
    for (double s : load.value) peak = std::max(peak, s);

    // ## The fits (theory.md §16.2)
    //
    // Each is the best of nine starts: the affine constants scaled so that E1 is the DEM's
    // secant modulus at the record one twentieth of the way through the loading, and that start
    // with each of the two times multiplied by 0.1 or 10 (the problem has local minima: a
    // Maxwell fluid with the Kelvin unit locked, a solid with the Maxwell dashpot locked).
    //  - to the whole constant-rate test, loading and unloading while the DEM stress is above the
    //    seating stress: the fit that predicts creep (asserted below);
    //  - to the loading branch alone, theory.md §9.3's recipe: reported. The loading branch does
    //    not pin the four constants down: the quick and refined specimens came out as a solid and
    //    as a fluid (theory.md §9.3, note).
    const double secant = load.value[load.value.size() / 20] / (eps_dot * load.t[load.value.size() / 20]);
    const double s0 = secant / k.affine.e1;
    std::vector<BurgersMaterial> starts;
    for (double fm : {1.0, 0.1, 10.0})
        for (double fk : {1.0, 0.1, 10.0})
            starts.push_back({k.affine.e1 * s0, k.affine.eta1 * s0 * fm, k.affine.e2 * s0, k.affine.eta2 * s0 * fk});
    Branch whole = load;
    for (std::size_t i = 0; i < unload.t.size() && unload.value[i] > 0.0; ++i)
        whole.t.push_back(unload.t[i]), whole.value.push_back(unload.value[i]);
    k.fit = fit_burgers_constant_rate_best(whole.t, whole.value, eps_dot, starts, t1_dem, &k.first_start_chi2_ratio);
    k.fit_loading = fit_burgers_constant_rate_best(load.t, load.value, eps_dot, starts);
    const BurgersMaterial& m = k.fit.material;
    const BurgersMaterial& ml = k.fit_loading.material;

    // ## The uniaxial predictions, by CVODE on the DEM's own times (stop at the DEM's turn)
    std::vector<double> t_all = load.t;
    t_all.insert(t_all.end(), unload.t.begin(), unload.t.end());
    auto predict_uniaxial = [&](const BurgersMaterial& mat) { return cvode_load_unload(mat, eps_dot, t1_dem, t_all); };
    const std::vector<double> s_fit = predict_uniaxial(m), s_load = predict_uniaxial(ml), s_aff = predict_uniaxial(k.affine);
    k.fit_rms = rms(std::vector<double>(s_fit.begin(), s_fit.begin() + whole.t.size()), whole.value) / peak;
    k.loading_rms = rms(std::vector<double>(s_load.begin(), s_load.begin() + load.t.size()), load.value) / peak;
    const std::vector<double> aff_load(s_aff.begin(), s_aff.begin() + load.t.size());
    k.affine_load = max_abs_diff(aff_load, load.value) / peak;
    double saa = 0.0, sad = 0.0;
    for (std::size_t i = 0; i < load.t.size(); ++i) saa += aff_load[i] * aff_load[i], sad += aff_load[i] * load.value[i];
    std::vector<double> aff_scaled;
    for (double s : aff_load) aff_scaled.push_back(s * sad / saa);
    k.affine_scaled_load = rms(aff_scaled, load.value) / peak;
    // The unloading of the loading-only fit and of the affine model, each up to its own
    // zero-stress time t0 (beyond it the model would pull on the platens).
    k.t0_fit = oracle::zero_stress_time(m, t1_dem);
    k.t0_dem = unload.t.empty() ? t1_dem : unload.t.back();
    const double t0_load = oracle::zero_stress_time(ml, t1_dem), t0_aff = oracle::zero_stress_time(k.affine, t1_dem);
    for (std::size_t i = 0; i < unload.t.size(); ++i) {
        const std::size_t j = load.t.size() + i;
        if (unload.t[i] <= t0_load) k.loading_unload = std::max(k.loading_unload, std::abs(s_load[j] - unload.value[i]) / peak);
        if (unload.t[i] <= t0_aff) k.affine_unload = std::max(k.affine_unload, std::abs(s_aff[j] - unload.value[i]) / peak);
    }

    // ## The creep predictions (theory.md §16.3)
    //
    // The DEM's target stress rises from its seating stress over ramp_time and is then held; the
    // model is driven by the same increment, d_sigma min(1, t/t_r), time from the start of the
    // ramp (CVODE, stop at t_r), and compared over the hold with the DEM's strain increment,
    // relative to its final value.
    const double sigma_c0 = cr.records.front().target_stress, d_sigma = cs.stress - sigma_c0, tr = cs.ramp_time;
    Branch creep;
    for (const LabRecord& rec : cr.records)
        if (rec.time + tr > 0.0) creep.t.push_back(rec.time + tr), creep.value.push_back(rec.axial_strain - cr.records.front().axial_strain);
    auto predict_creep = [&](const BurgersMaterial& mat) {
        return oracle::integrate_stress_driven(
            mat, [=](double t) { return d_sigma * std::min(1.0, t / tr); }, 0.0, creep.t, {tr},
            creep_tolerances(mat, d_sigma, creep.t.back()));
    };
    const std::vector<double> e_fit = predict_creep(m), e_load = predict_creep(ml), e_aff = predict_creep(k.affine);
    const double e_end = creep.value.back();
    for (std::size_t i = 0; i < creep.t.size(); ++i)
        if (creep.t[i] >= tr) {   // the hold
            k.creep_max = std::max(k.creep_max, std::abs(e_fit[i] - creep.value[i]) / e_end);
            k.loading_creep = std::max(k.loading_creep, std::abs(e_load[i] - creep.value[i]) / e_end);
            k.affine_creep = std::max(k.affine_creep, std::abs(e_aff[i] - creep.value[i]) / e_end);
        }

    // ## Comparison
    //
    // The fit residuals: 10 % of the peak, what theory.md §9.3 expects of a mixture with elastic
    // aggregate contacts fitted as a Burger's material.
    r.checks.push_back(within("fitted Burger's on loading and unloading: RMS residual / peak [-]", 0.0, k.fit_rms, k.fit_rms,
                              "relative to peak", 0.10));
    r.checks.push_back(within("Burger's fitted to the loading branch alone: RMS residual / peak [-]", 0.0, k.loading_rms,
                              k.loading_rms, "relative to peak", 0.10));
    // Creep is a prediction from another test by a model the mixture is not (elastic contacts in
    // parallel make it partly a solid): the 50 % bound only catches a broken pipeline (a sign, a
    // factor 2, a wrong time origin), which gives errors of order 100 %.
    r.checks.push_back(within("creep predicted by the fit to loading and unloading: max error / final strain [-]", 0.0,
                              k.creep_max, k.creep_max, "relative to final strain", 0.5));
    // The instantaneous modulus is bounded by the affine one of the springs it sees (§8.2), with
    // three standard errors of the fitted E1 as the fit's own slack; and it lies in the
    // calibrated band, at least 0.2 of the bound.
    const double se_rel = k.fit.standard_error.e1 / m.e1;
    r.checks.push_back(at_most_check("fitted E1 <= E_V,inst (1 + 3 s.e.) [Pa]", k.e_v_inst * (1.0 + 3.0 * se_rel), m.e1));
    r.checks.push_back(at_least_check("E1 / E_V,inst >= 0.2 (§8.2 calibrated band) [-]", 0.2, m.e1 / k.e_v_inst));

    auto constants = [](const BurgersFit& f) {
        const BurgersMaterial& x = f.material;
        const BurgersMaterial& e = f.standard_error;
        return format("E1 = %.3g +- %.2g Pa, eta1 = %.3g +- %.2g Pa s, E2 = %.3g +- %.2g Pa, eta2 = %.3g +- %.2g Pa s "
                      "(tau_m %.3g ms, tau_k %.3g ms)",
                      x.e1, e.e1, x.eta1, e.eta1, x.e2, e.e2, x.eta2, e.eta2, 1e3 * x.eta1 / x.e1, 1e3 * x.eta2 / x.e2);
    };
    r.summary = format(
        "%zu balls, %zu bonds. Fit to loading and unloading: %s; RMS residual %.3f of peak, creep prediction %.3f "
        "of final strain, t0 %.3f ms (the DEM left the platen at %.3f ms); best of 9 starts (the affine start alone: "
        "chi^2 %.3g times the best). Fit to loading alone: %s; RMS %.3f, unloading prediction to its t0 %.3f, creep "
        "prediction %.3f. Affine: E1 = %.3g, eta1 = %.3g, E2 = %.3g, eta2 = %.3g (tau_m %.3g ms, tau_k %.3g ms), loading "
        "%.3f (one scale: RMS %.3f), unloading %.3f, creep %.3f; E_V,inst = %.3g Pa, E1/E_V,inst = %.3f, E1/E1_V = %.3f",
        k.balls, k.bonds, constants(k.fit).c_str(), k.fit_rms, k.creep_max, 1e3 * k.t0_fit, 1e3 * k.t0_dem,
        k.first_start_chi2_ratio, constants(k.fit_loading).c_str(), k.loading_rms, k.loading_unload, k.loading_creep,
        k.affine.e1, k.affine.eta1, k.affine.e2, k.affine.eta2, 1e3 * k.affine.eta1 / k.affine.e1,
        1e3 * k.affine.eta2 / k.affine.e2, k.affine_load, k.affine_scaled_load, k.affine_unload, k.affine_creep, k.e_v_inst,
        m.e1 / k.e_v_inst, m.e1 / k.affine.e1);

    // ## The figures: the DEM as points, the three continua as lines
    PlotSpec p{"Coupled check: graded Burger's specimen, loading at " + format("%.2g", eps_dot) + "/s and unloading", "time [ms]",
               "axial stress - seating stress [kPa]", {}, 1e3, 1e-3};
    std::vector<double> dem_all = load.value;
    dem_all.insert(dem_all.end(), unload.value.begin(), unload.value.end());
    p.series.push_back(series("DEM", zip(t_all, dem_all), "points pt 7 ps 0.6"));
    p.series.push_back(series("continuum fitted to loading and unloading (CVODE)", zip(t_all, s_fit), "lines"));
    p.series.push_back(series("continuum fitted to loading alone (CVODE)", zip(t_all, s_load), "lines dt 3"));
    p.series.push_back(series("continuum, affine prediction (CVODE)", zip(t_all, s_aff), "lines dt 2"));
    p.note = time_scaling_note(scene.time_scale);
    figure(ctx, r, "coupled_uniaxial.png", p);
    PlotSpec q{"Coupled check: creep under " + format("%.0f", cs.stress * 1e-3) + " kPa (ramp " + format("%.0f", tr * 1e3) + " ms)",
               "time from the start of the ramp [ms]", "axial strain [1e-3]", {}, 1e3, 1e3};
    q.series.push_back(series("DEM", zip(creep.t, creep.value), "points pt 7 ps 0.6"));
    q.series.push_back(series("predicted by the fit to loading and unloading (CVODE)", zip(creep.t, e_fit), "lines"));
    q.series.push_back(series("predicted by the fit to loading alone (CVODE)", zip(creep.t, e_load), "lines dt 3"));
    q.series.push_back(series("continuum, affine prediction (CVODE)", zip(creep.t, e_aff), "lines dt 2"));
    q.note = p.note;
    figure(ctx, r, "coupled_creep.png", q);
    return r;
}

}  // namespace adem::verify
