// # Aligning a simulated curve with a measured one
//
// To compare a DEM test with a laboratory test, align_curves (src/lab/lab_curves.hpp) takes the
// overlap of the two x ranges, interpolates the simulated curve at every measured x in it
// (never the measurements), and reports the RMSE, the peak error and the x-at-peak error
// (theory.md §15.2); linear interpolation of a curve with bounded second derivative on a grid
// of spacing h errs by at most h^2 |y''| / 8 (theory.md §15.3).
//
// The "measured" curve here is a closed form, the stress of a uniaxial Burger's material loaded
// at a constant strain rate to t1 and unloaded at the same rate (theory.md §9.2), written to
// CSV in kPa and read back. The "simulated" curves are the same history scaled by s (A: on the
// same times) and also delayed by a (B: on a 20 times finer grid), so the right RMSE, peak
// error and time-at-peak error are known.
//
// Why it is sharp: A has exact answers (round-off only, 1e-12), so any slip in the common
// range, the interpolation or the peak search shows; B puts the measured times between the
// simulated samples, so the interpolation is exercised and held to its own error bound.
#include "cases/laboratory/laboratory_cases.hpp"

#include "cases/case_support.hpp"
#include "oracles/burgers_closed_form.hpp"

#include "io/lab_tables.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace adem::verify {

namespace {

namespace fs = std::filesystem;

// ## The measured curve and the two simulated ones
//
// The binder of theory.md §9.2 (tau_m = 2 s, tau_k = 0.5 s) loaded at 1e-4 1/s to t1 = 3 s;
// sampled every t1/40 = 0.075 s up to 4.5 s, so t1 is a sample and the stress is still positive
// (it vanishes at t0 = 4.667 s). The scale 1.05 stands for a 5 % stiffness error, the delay
// 0.16 s for a lag; 0.16 s is not a multiple of B's grid step h = t1/800, so the measured times
// fall between simulated samples.
constexpr oracle::BurgersMaterial binder{.e1 = 2e9, .eta1 = 4e9, .e2 = 1e9, .eta2 = 0.5e9};   // [Pa], [Pa s]
constexpr double eps_dot = 1e-4;   // strain rate [1/s]
constexpr double t1 = 3.0;         // turn from loading to unloading [s]
constexpr double s = 1.05;         // scale of the simulated curves [-]
constexpr double a = 0.16;         // delay of simulated curve B [s]

}  // namespace

CaseResult laboratory_curve_alignment(const CaseContext& ctx)
{
    CaseResult r;
    auto sigma = [&](double t) {
        return t <= t1 ? oracle::ramp_stress(binder, eps_dot, t) : oracle::ramp_unload_stress(binder, eps_dot, t1, t);
    };
    std::vector<double> tm, sm_kpa;
    for (int i = 0; i <= 60; ++i) {
        tm.push_back(t1 * i / 40.0);
        sm_kpa.push_back(sigma(tm.back()) / 1e3);
    }
    const fs::path csv = ctx.output_dir / "closed_form_ramp_unload.csv";
    write_lab_csv(csv,
                  "generated from the closed form of a uniaxial Burger's material under loading and unloading "
                  "at 1e-4 1/s (theory.md §9.2; E1 = 2 GPa, eta1 = 4 GPa s, E2 = 1 GPa, eta2 = 0.5 GPa s, "
                  "t1 = 3 s) (not measured data)",
                  {"time [s]", "axial stress [kPa]"}, {tm, sm_kpa});
    const LabCurve measured = read_lab_curve(csv, CurveKind::stress_time);
    const double peak = sigma(t1);

    // ## A: scaled only, on the measured times
    //
    // y_s = s y_m at every point, so RMSE = (s - 1) sqrt(mean y_m^2) exactly, and the peak error
    // is (s - 1) y_peak at the same time: round-off only (1e-12).
    LabCurve sim_a = measured;
    for (double& y : sim_a.y) y *= s;
    const CurveAlignment al_a = align_curves(measured, sim_a);
    double ms = 0.0;
    for (double y : measured.y) ms += y * y;
    const double rmse_a = (s - 1.0) * std::sqrt(ms / static_cast<double>(measured.y.size()));
    const std::string scaled = "scaled by " + format("%.2f", s), delayed = "delayed by " + format("%.2f", a) + " s";
    r.checks.push_back(relative_check("A: RMSE, " + scaled + " [Pa]", rmse_a, al_a.rmse, 1e-12));
    r.checks.push_back(relative_check("A: relative peak error [-]", s - 1.0, al_a.peak_error_relative, 1e-12));
    r.checks.push_back(absolute_check("A: time-at-peak error [s]", 0.0, al_a.x_at_peak_error, 1e-12, "s"));

    // ## B: scaled and delayed, on a grid of h = t1/800
    //
    // The common range is [a, 4.5 s]; the simulated curve is linearly interpolated at the
    // measured times there. The reference RMSE uses the closed form s sigma(t - a) at the same
    // times; the difference is the interpolation error, at most s |sigma''| h^2 / 8 at each
    // point (theory.md §15.3). Here |sigma''| <= 3 eps_dot |G'(0)| (G of §5 decreasing and
    // convex; the unloading branch adds -2 G'(t - t1)), with G'(0) = -(a1 r1 + a2 r2) from the
    // relaxation spectrum. The common range holds the measured times from a on, counted here
    // from the measured grid. The peak and its time are samples of B, hence round-off again.
    LabCurve sim_b = measured;
    sim_b.x.clear(), sim_b.y.clear();
    for (int j = 0; j <= 1200; ++j) {
        const double t = t1 * j / 800.0;
        sim_b.x.push_back(t + a);
        sim_b.y.push_back(s * sigma(t));
    }
    const CurveAlignment al_b = align_curves(measured, sim_b);
    double sum2 = 0.0;
    for (std::size_t i = 0; i < al_b.x_common.size(); ++i) {
        const double d = s * sigma(al_b.x_common[i] - a) - al_b.y_measured[i];
        sum2 += d * d;
    }
    const double rmse_b = std::sqrt(sum2 / static_cast<double>(al_b.points));
    const oracle::RelaxationSpectrum sp = oracle::relaxation_spectrum(oracle::as_constants(binder));
    const double h = t1 / 800.0;
    const double interp_bound = s * 3.0 * eps_dot * (sp.a1 * sp.r1 + sp.a2 * sp.r2) * h * h / 8.0;
    const double inside = static_cast<double>(std::count_if(tm.begin(), tm.end(), [](double t) { return t >= a; }));
    r.checks.push_back(relative_check("B: measured points in the common range [-]", inside,
                                      static_cast<double>(al_b.points), 0.0));
    r.checks.push_back(absolute_check("B: RMSE, " + scaled + " and " + delayed + " [Pa] (tolerance: linear "
                                      "interpolation bound)",
                                      rmse_b, al_b.rmse, interp_bound, "Pa"));
    r.checks.push_back(relative_check("B: peak error [Pa]", (s - 1.0) * peak, al_b.peak_error, 1e-12));
    r.checks.push_back(absolute_check("B: time-at-peak error [s]", a, al_b.x_at_peak_error, 1e-12, "s"));

    // ## The figures: measured points, simulated line and the common range
    plot_alignment(ctx.output_dir / "alignment_scaled.png", measured, sim_a, al_a);
    plot_alignment(ctx.output_dir / "alignment_scaled_delayed.png", measured, sim_b, al_b);
    r.figures = {ctx.output_dir / "alignment_scaled.png", ctx.output_dir / "alignment_scaled_delayed.png"};
    r.summary = "RMSE " + format("%.4g", al_b.rmse) + " Pa (" + format("%.2f", 100 * al_b.rmse_relative)
                + " % of the peak) for " + format("%.2f", s) + "x and " + format("%.2f", a) + " s; peak +"
                + format("%.2f", 100 * al_b.peak_error_relative) + " %, time at peak +"
                + format("%.3f", al_b.x_at_peak_error) + " s, as constructed";
    return r;
}

}  // namespace adem::verify
