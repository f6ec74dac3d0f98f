// # Laboratory curves: import, alignment, and a Burger's fit of a real binder
//
// These three cases check the path by which laboratory measurements enter the project
// (io/lab_tables.hpp reads them, lab/lab_curves.hpp aligns and fits them). The first two
// use curves generated from closed forms, so the right answer is known exactly; the
// third fits the Burger's model to a real dynamic shear rheometer (DSR) sweep and reports
// how well four constants can describe a real binder.
#include "cases/laboratory.hpp"

#include "io/lab_tables.hpp"
#include "io/plots.hpp"
#include "lab/lab_curves.hpp"
#include "oracles/burgers_closed_form.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

namespace adem::verify {

namespace {

namespace fs = std::filesystem;
constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;

std::string num(double x, const char* fmt = "%.4g")
{
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, x);
    return buf;
}

oracle::BurgersConstants as_oracle(const BurgersModuli& b)
{
    return {b.modulus_maxwell, b.viscosity_maxwell, b.modulus_kelvin, b.viscosity_kelvin};
}

// Two figures for a set of sweeps and their fits: log10 |G*| and delta against log10 omega.
std::vector<fs::path> plot_sweeps(const fs::path& dir, const std::string& stem, const std::string& what,
                                  const std::vector<DynamicModulusSweep>& sweeps,
                                  const std::vector<BurgersSweepFit>& fits, const std::string& modulus_symbol)
{
    PlotSpec g{what + ": " + modulus_symbol + ", measured (points) and Burger's fit (lines)",
               "log10 angular frequency [rad/s]", "log10 " + modulus_symbol + " [Pa]", {}};
    PlotSpec d{what + ": phase angle, measured (points) and Burger's fit (lines)", "log10 angular frequency [rad/s]",
               "phase angle [deg]", {}};
    for (std::size_t k = 0; k < sweeps.size(); ++k) {
        const DynamicModulusSweep& s = sweeps[k];
        const std::string t = std::isnan(s.temperature) ? "" : num(s.temperature, "%g") + " C ";
        static const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2"};
        const std::string lc = std::string(" lc rgb '") + colours[k % 7] + "'";   // data and fit in one colour
        PlotSeries gm{t + "data", {}, "points pt 7 ps 0.8" + lc}, dm{t + "data", {}, "points pt 7 ps 0.8" + lc};
        PlotSeries gf{t + "Burger's", {}, "lines" + lc}, df{t + "Burger's", {}, "lines" + lc};
        for (std::size_t i = 0; i < s.omega.size(); ++i) {
            gm.points.emplace_back(std::log10(s.omega[i]), std::log10(s.modulus[i]));
            dm.points.emplace_back(std::log10(s.omega[i]), s.phase[i] / deg);
        }
        const double a = std::log10(s.omega.front()), b = std::log10(s.omega.back());
        for (int i = 0; i <= 100; ++i) {
            const double lw = a + (b - a) * i / 100.0;
            const std::complex<double> gs = burgers_complex_modulus(fits[k].moduli, std::pow(10.0, lw));
            gf.points.emplace_back(lw, std::log10(std::abs(gs)));
            df.points.emplace_back(lw, std::arg(gs) / deg);
        }
        g.series.push_back(gm), g.series.push_back(gf);
        d.series.push_back(dm), d.series.push_back(df);
    }
    const fs::path pg = dir / (stem + "_modulus.png"), pd = dir / (stem + "_phase.png");
    plot_lines(pg, g);
    plot_lines(pd, d);
    return {pg, pd};
}

// ## Case 1: the import path, with a sweep generated from the closed form
//
// Two sweeps ("20 C" and "40 C") of the Burger's complex modulus G* = 1/J* of
// theory.md §5, computed by the oracle (verification/oracles/burgers_closed_form.hpp),
// are written as a CSV file in the units a laboratory might use (frequency in Hz, |G*| in
// kPa, phase in degrees) with a `# source:` line that says they are generated. The file is
// read back through the same reader as measured data (units converted to SI) and each
// sweep is fitted. With exact data the fit must return the constants it was made from.
CaseResult import_fit(const CaseContext& ctx)
{
    CaseResult r;
    const std::vector<double> temperatures = {20.0, 40.0};
    // Shear constants G_m, eta_m, G_k, eta_k [Pa, Pa s]: tau_m = 0.25 s, tau_k = 2 s at
    // 20 C; 0.05 s, 0.5 s at 40 C. Both times lie inside 1/omega of the 0.1-100 rad/s window.
    const std::vector<BurgersModuli> truth = {{2e7, 5e6, 8e6, 1.6e7}, {1e6, 5e4, 4e5, 2e5}};
    std::vector<double> col_t, col_f, col_g, col_d;
    std::vector<DynamicModulusSweep> generated(2);
    for (std::size_t k = 0; k < truth.size(); ++k)
        for (int i = 0; i <= 30; ++i) {
            const double w = 0.1 * std::pow(10.0, i / 10.0);
            const oracle::ComplexModulus g = oracle::complex_modulus(as_oracle(truth[k]), w);
            col_t.push_back(temperatures[k]);
            col_f.push_back(w / (2.0 * pi));   // [Hz]
            col_g.push_back(g.magnitude / 1e3);   // [kPa]
            col_d.push_back(g.phase / deg);   // [deg]
            generated[k].omega.push_back(w);
            generated[k].modulus.push_back(g.magnitude);
            generated[k].phase.push_back(g.phase);
        }
    const fs::path csv = ctx.output_dir / "closed_form_sweep.csv";
    write_lab_csv(csv,
                  "generated from the closed form G* = 1/J* of the Burger's model (theory.md §5, "
                  "verification/oracles/burgers_closed_form.hpp), G_m, eta_m, G_k, eta_k = 2e7 Pa, 5e6 Pa s, 8e6 Pa, "
                  "1.6e7 Pa s at 20 C and 1e6, 5e4, 4e5, 2e5 at 40 C (not measured data)",
                  {"temperature [C]", "frequency [Hz]", "|G*| [kPa]", "phase angle [deg]"}, {col_t, col_f, col_g, col_d});

    // ## Reading back: the unit conversions (Hz -> rad/s, kPa -> Pa, deg -> rad) must return
    // the generated SI values to a few ulps (a product and a quotient, each rounded once).
    const DynamicModulusData data = read_dynamic_modulus(csv);
    r.checks.push_back(relative_check("sweeps read [-]", 2.0, static_cast<double>(data.sweeps.size()), 0.0));
    if (data.sweeps.size() != 2) return r;
    double worst = 0.0;
    for (std::size_t k = 0; k < 2; ++k)
        for (std::size_t i = 0; i < generated[k].omega.size(); ++i) {
            worst = std::max(worst, std::abs(data.sweeps[k].omega[i] / generated[k].omega[i] - 1.0));
            worst = std::max(worst, std::abs(data.sweeps[k].modulus[i] / generated[k].modulus[i] - 1.0));
            worst = std::max(worst, std::abs(data.sweeps[k].phase[i] / generated[k].phase[i] - 1.0));
        }
    r.checks.push_back(at_most_check("largest relative change of a value through the CSV file [-] (bound: 8 ulp)",
                                     8.0 * 2.2e-16, worst));

    // ## The fit: each constant to 1e-6 relative. The data are exact to ~1e-16, so this
    // tolerance is the optimiser's stopping rule (steps of 1e-14 in the log constants)
    // amplified by the conditioning of the four-constant problem, with margin.
    std::vector<BurgersSweepFit> fits;
    const char* names[4] = {"G_m [Pa]", "eta_m [Pa s]", "G_k [Pa]", "eta_k [Pa s]"};
    for (std::size_t k = 0; k < 2; ++k) {
        const BurgersSweepFit f = fit_burgers_dynamic_modulus(data.sweeps[k]);
        fits.push_back(f);
        const double got[4] = {f.moduli.modulus_maxwell, f.moduli.viscosity_maxwell, f.moduli.modulus_kelvin,
                               f.moduli.viscosity_kelvin};
        const double want[4] = {truth[k].modulus_maxwell, truth[k].viscosity_maxwell, truth[k].modulus_kelvin,
                                truth[k].viscosity_kelvin};
        const std::string at = " at " + num(temperatures[k], "%g") + " C";
        for (int m = 0; m < 4; ++m) r.checks.push_back(relative_check(names[m] + at, want[m], got[m], 1e-6));
        r.checks.push_back(at_most_check("RMS misfit of log10 |G*|" + at + " [-]", 1e-9, f.rms_log10_modulus));
    }
    r.figures = plot_sweeps(ctx.output_dir, "closed_form_sweep", "generated sweep", data.sweeps, fits, "|G*|");
    r.summary = "closed-form sweep through CSV (Hz, kPa, deg) and back; constants recovered to "
                + num(std::max({std::abs(fits[0].moduli.viscosity_kelvin / truth[0].viscosity_kelvin - 1),
                                std::abs(fits[1].moduli.viscosity_kelvin / truth[1].viscosity_kelvin - 1),
                                std::abs(fits[0].moduli.modulus_kelvin / truth[0].modulus_kelvin - 1),
                                std::abs(fits[1].moduli.modulus_kelvin / truth[1].modulus_kelvin - 1)}),
                      "%.1e")
                + " (Kelvin constants, the worst determined)";
    return r;
}

// ## Case 2: aligning a simulated curve with a measured one
//
// The "measured" curve is the closed-form stress history of a uniaxial Burger's material
// (theory.md §9.2) loaded at a constant strain rate to t1 = 3 s and unloaded at the same
// rate: sigma = eps_dot Phi(t), then eps_dot [Phi(t) - 2 Phi(t - t1)]; its peak is at t1.
// It is written to CSV in kPa and read back. The "simulated" curves are the same history
// scaled by s = 1.05 (A: on the same times) and also delayed by a = 0.16 s (B: on a 20x
// finer grid), so the right RMSE, peak error and time-at-peak error are known.
CaseResult alignment(const CaseContext& ctx)
{
    CaseResult r;
    const oracle::BurgersMaterial m{.e1 = 2e9, .eta1 = 4e9, .e2 = 1e9, .eta2 = 0.5e9};
    const double eps_dot = 1e-4, t1 = 3.0, s = 1.05, a = 0.16;   // a is not a multiple of h below
    auto sigma = [&](double t) {
        return t <= t1 ? oracle::ramp_stress(m, eps_dot, t) : oracle::ramp_unload_stress(m, eps_dot, t1, t);
    };
    std::vector<double> tm, sm_kpa;
    for (int i = 0; i <= 60; ++i) {   // 0 .. 4.5 s, t1 on the grid; sigma > 0 until t0 = 4.667 s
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

    // ### A: scaled only, on the measured times. y_s = s y_m at every point, so
    // RMSE = (s - 1) sqrt(mean y_m^2) exactly, and the peak error is (s - 1) y_peak at the
    // same time: round-off only (1e-12).
    LabCurve sim_a = measured;
    for (double& y : sim_a.y) y *= s;
    const CurveAlignment al_a = align_curves(measured, sim_a);
    double ms = 0.0;
    for (double y : measured.y) ms += y * y;
    const double rmse_a = (s - 1.0) * std::sqrt(ms / static_cast<double>(measured.y.size()));
    r.checks.push_back(relative_check("A: RMSE, scaled by 1.05 [Pa]", rmse_a, al_a.rmse, 1e-12));
    r.checks.push_back(relative_check("A: relative peak error [-]", s - 1.0, al_a.peak_error_relative, 1e-12));
    r.checks.push_back(absolute_check("A: time-at-peak error [s]", 0.0, al_a.x_at_peak_error, 1e-12, "s"));

    // ### B: scaled and delayed, on a grid of h = t1/800. The common range is [a, 4.5 s];
    // the simulated curve is linearly interpolated at the measured times there. The
    // reference RMSE uses the closed form sigma(t - a) at the same times; the difference is
    // the interpolation error, at most s |sigma''| h^2 / 8 at each point. Here
    // |sigma''| <= 3 eps_dot |G'(0)| (G of §5 decreasing and convex; the unloading branch adds
    // -2 G'(t - t1)), with G'(0) = -(a1 r1 + a2 r2) from the relaxation spectrum.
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
    const oracle::RelaxationSpectrum sp = oracle::relaxation_spectrum(oracle::as_constants(m));
    const double h = t1 / 800.0;
    const double interp_bound = s * 3.0 * eps_dot * (sp.a1 * sp.r1 + sp.a2 * sp.r2) * h * h / 8.0;
    r.checks.push_back(relative_check("B: measured points in the common range [-]", 58.0,
                                      static_cast<double>(al_b.points), 0.0));
    r.checks.push_back(absolute_check("B: RMSE, scaled by 1.05 and delayed by 0.16 s [Pa] (tolerance: linear "
                                      "interpolation bound)",
                                      rmse_b, al_b.rmse, interp_bound, "Pa"));
    r.checks.push_back(relative_check("B: peak error [Pa]", (s - 1.0) * peak, al_b.peak_error, 1e-12));
    r.checks.push_back(absolute_check("B: time-at-peak error [s]", a, al_b.x_at_peak_error, 1e-12, "s"));

    plot_alignment(ctx.output_dir / "alignment_scaled.png", measured, sim_a, al_a);
    plot_alignment(ctx.output_dir / "alignment_scaled_delayed.png", measured, sim_b, al_b);
    r.figures = {ctx.output_dir / "alignment_scaled.png", ctx.output_dir / "alignment_scaled_delayed.png"};
    r.summary = "RMSE " + num(al_b.rmse) + " Pa (" + num(100 * al_b.rmse_relative, "%.2f")
                + " % of the peak) for 1.05x and 0.16 s; peak +" + num(100 * al_b.peak_error_relative, "%.2f")
                + " %, time at peak +" + num(al_b.x_at_peak_error, "%.3f") + " s, as constructed";
    return r;
}

// ## Case 3: a real binder, lane 1 of FHWA's Pavement Testing Facility
//
// A DSR frequency sweep (0.1-100 rad/s at 10, 22, 34, 46, 58, 70 and 82 C) of the binder
// recovered from the lane 1 mixture, from ../shared/data (see its README.md for the source
// and licence; the data are never copied into the project). At each temperature the four
// shear constants of the Burger's model are fitted to |G*| and delta. The case reports the
// constants and the misfits, and flags the temperatures where four constants are not
// enough (|G*| misfit above 10 % or phase misfit above 5 deg). The checks are on what can be
// known: the file's columns agree with each other (G' = |G*| cos delta within the rounding
// of the printed digits, a check that the units were read right) and the best fit is
// reached from more than one starting point.
const char* dsr_file = "binder_frequency_sweep_lane1_rep1.csv";
const char* dsr_source =
    "FHWA Turner-Fairbank Highway Research Center asphalt laboratory, public repository "
    "TFHRC-ABML/Pub_TRB_PolymerModified_PTF, file Data.xlsx, sheet \"Binder Frequency Sweep\" (GPL-3.0 licence "
    "file): lane 1 recovered binder, 0 months, replicate 1 (as extracted in ../shared/data, see its README.md)";

CaseResult binder_dsr(const CaseContext& ctx)
{
    CaseResult r;
    if (ctx.data_dir.empty()) {
        r.skipped = "no data folder (../shared/data) was given";
        return r;
    }
    const fs::path path = ctx.data_dir / dsr_file;
    if (!fs::exists(path)) {
        r.skipped = "the data file " + path.string() + " is absent";
        return r;
    }
    const ReadLabOptions options{.source = dsr_source};
    const DynamicModulusData data = read_dynamic_modulus(path, options);

    // ### The columns agree with each other: G' = |G*| cos delta and G'' = |G*| sin delta.
    // Each printed value is rounded to 3 significant figures (half a unit of the third
    // digit: up to 5e-3 relative) and delta to 0.05 deg, so per row
    // |G' - |G*| cos delta| <= 5e-3 |G'| + 5e-3 |G*| cos delta + |G*| sin delta 0.05 deg.
    const LabTable table = read_lab_table(path, options);
    const LabColumn *g_abs = nullptr, *g_store = nullptr, *g_loss = nullptr, *phase = nullptr;
    for (const LabColumn& c : table.columns) {
        if (c.name == "G_star_abs") g_abs = &c;
        if (c.name == "storage_modulus") g_store = &c;
        if (c.name == "loss_modulus") g_loss = &c;
        if (c.name == "phase_angle") phase = &c;
    }
    if (g_abs && g_store && g_loss && phase) {
        double worst = 0.0;
        const double dd = 0.05 * deg;
        for (std::size_t i = 0; i < table.lines.size(); ++i) {
            const double g = g_abs->values[i], d = phase->values[i];
            const double e1 = std::abs(g_store->values[i] - g * std::cos(d))
                              / (5e-3 * g_store->values[i] + 5e-3 * g * std::cos(d) + g * std::sin(d) * dd);
            const double e2 = std::abs(g_loss->values[i] - g * std::sin(d))
                              / (5e-3 * g_loss->values[i] + 5e-3 * g * std::sin(d) + g * std::cos(d) * dd);
            worst = std::max({worst, e1, e2});
        }
        r.checks.push_back(at_most_check("largest |G' - |G*| cos delta|, |G'' - |G*| sin delta| over its rounding "
                                         "bound [-]",
                                         1.0, worst));
    }

    // ### The fits, one per temperature.
    std::vector<BurgersSweepFit> fits;
    std::string good, bad;
    const fs::path table_csv = ctx.output_dir / "binder_burgers_fit.csv";
    std::vector<std::vector<double>> cols(16);
    for (const DynamicModulusSweep& s : data.sweeps) {
        const BurgersSweepFit f = fit_burgers_dynamic_modulus(s);
        fits.push_back(f);
        const std::string t = num(s.temperature, "%g") + " C";
        r.checks.push_back(at_least_check("starting points reaching the best misfit at " + t + " [-]", 2.0,
                                          static_cast<double>(f.starts_at_best)));
        std::string& list = burgers_fit_adequate(f) ? good : bad;
        list += (list.empty() ? "" : ", ") + t;
        const BurgersModuli e = uniaxial_from_shear(f.moduli, 0.5);
        const std::vector<double> row = {s.temperature,
                                         f.moduli.modulus_maxwell,
                                         f.moduli.viscosity_maxwell,
                                         f.moduli.modulus_kelvin,
                                         f.moduli.viscosity_kelvin,
                                         f.moduli.viscosity_maxwell / f.moduli.modulus_maxwell,
                                         f.moduli.viscosity_kelvin / f.moduli.modulus_kelvin,
                                         f.rms_log10_modulus,
                                         f.rms_modulus_percent,
                                         f.rms_phase_deg,
                                         burgers_fit_adequate(f) ? 1.0 : 0.0,
                                         e.modulus_maxwell,
                                         e.viscosity_maxwell,
                                         e.modulus_kelvin,
                                         e.viscosity_kelvin,
                                         static_cast<double>(f.starts_at_best)};
        for (std::size_t j = 0; j < row.size(); ++j) cols[j].push_back(row[j]);
    }
    write_lab_csv(table_csv,
                  std::string("Burger's fits (lab/lab_curves.hpp) of ") + dsr_source
                      + "; E = 3 G columns: the uniaxial constants for nu = 0.5",
                  {"temperature [C]", "G_m [Pa]", "eta_m [Pa s]", "G_k [Pa]", "eta_k [Pa s]", "tau_m [s]",
                   "tau_k [s]", "rms_log10_G [-]", "rms_G [%]", "rms_phase [deg]", "adequate [-]", "E1 [Pa]",
                   "eta1 [Pa s]", "E2 [Pa]", "eta2 [Pa s]", "starts_at_best [-]"},
                  cols);
    r.figures = plot_sweeps(ctx.output_dir, "binder_dsr", "lane 1 binder DSR", data.sweeps, fits, "|G*|");
    r.summary = "Burger's adequate (|G*| <= 10 %, delta <= 5 deg RMS) at: " + (good.empty() ? "none" : good)
                + "; not adequate at: " + (bad.empty() ? "none" : bad) + " (table binder_burgers_fit.csv)";
    return r;
}

}  // namespace

std::vector<Case> laboratory_cases()
{
    return {
        {"laboratory_curve_import_fit", "A closed-form Burger's dynamic-modulus sweep through CSV and back, fitted",
         "theory.md §5 (complex modulus G* = 1/J*), verification/oracles/burgers_closed_form.hpp", true, import_fit},
        {"laboratory_curve_alignment", "A closed-form stress history against itself scaled and delayed",
         "theory.md §9.2 (uniaxial ramp and unload), linear interpolation error bound h^2/8 |y''|", true, alignment},
        {"laboratory_binder_dsr_burgers", "Burger's fit of a real binder DSR frequency sweep, per temperature",
         "theory.md §5 (complex modulus), ../shared/data/README.md (FHWA TFHRC PTF lane 1 binder)", true,
         binder_dsr},
    };
}

}  // namespace adem::verify
