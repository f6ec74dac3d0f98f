// # A closed-form dynamic-modulus sweep through the CSV reader, fitted back
//
// Laboratory data enter the project as CSV files read by src/io/lab_tables.hpp, which converts
// each column to SI by its unit (theory.md §15.1), and a frequency sweep is described by the
// Burger's model through its complex modulus G* = 1/J* (theory.md §5, written out in §13.1),
// fitted by src/lab/lab_curves.hpp (theory.md §13.2). This case checks the whole road with data
// whose answer is known: two sweeps ("20 C" and "40 C") computed by the oracle
// (verification/oracles/burgers_closed_form.hpp, independent of src/lab) are written in the
// units a laboratory might use (frequency in Hz, |G*| in kPa, phase in degrees) under a
// `# source:` line that says they are generated, read back as measured data are, and fitted.
//
// Why it is sharp: the data are exact, so the round trip must return every value to a few ulps
// and the fit the constants it was made from; a wrong unit factor (Hz read as rad/s, degrees
// as radians, kPa as Pa), a missing i in J* or a wrong sign in the phase gives errors of order
// one against tolerances of 8 ulp and 1e-6.
#include "cases/laboratory/laboratory_cases.hpp"

#include "cases/case_support.hpp"
#include "cases/laboratory/laboratory_support.hpp"
#include "oracles/burgers_closed_form.hpp"

#include "io/lab_tables.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

namespace adem::verify {

namespace {

namespace fs = std::filesystem;

// ## The generated sweeps
//
// Shear constants G_m, eta_m, G_k, eta_k [Pa, Pa s]: tau_m = 0.25 s, tau_k = 2 s at 20 C;
// 0.05 s, 0.5 s at 40 C. Both times lie inside 1/omega of the 0.1-100 rad/s window, which is
// what makes all four constants identifiable (theory.md §13.2). 31 frequencies per sweep, ten
// per decade.
const std::vector<double> temperatures = {20.0, 40.0};   // [C]
const std::vector<BurgersModuli> truth = {{2e7, 5e6, 8e6, 1.6e7}, {1e6, 5e4, 4e5, 2e5}};

oracle::BurgersConstants as_oracle(const BurgersModuli& b)
{
    return {b.modulus_maxwell, b.viscosity_maxwell, b.modulus_kelvin, b.viscosity_kelvin};
}

}  // namespace

CaseResult laboratory_curve_import_fit(const CaseContext& ctx)
{
    CaseResult r;
    constexpr double pi = std::numbers::pi;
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

    // ## Reading back
    //
    // The rows are grouped into sweeps by the temperature column; two must come back. The unit
    // conversions (Hz -> rad/s, kPa -> Pa, deg -> rad) must return the generated SI values to a
    // few ulps: each value is one quotient written with 17 digits and one product on reading,
    // each rounded once, so 8 ulp is a bound with margin.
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

    // ## The fit: each constant to 1e-6 relative
    //
    // The data are exact to ~1e-16, so this tolerance is the optimiser's stopping rule (steps of
    // 1e-14 in the log constants) amplified by the conditioning of the four-constant problem,
    // with margin. The misfit of log10 |G*| must vanish with the data: 1e-9.
    std::vector<BurgersSweepFit> fits;
    const char* names[4] = {"G_m [Pa]", "eta_m [Pa s]", "G_k [Pa]", "eta_k [Pa s]"};
    for (std::size_t k = 0; k < 2; ++k) {
        const BurgersSweepFit f = fit_burgers_dynamic_modulus(data.sweeps[k]);
        fits.push_back(f);
        const double got[4] = {f.moduli.modulus_maxwell, f.moduli.viscosity_maxwell, f.moduli.modulus_kelvin,
                               f.moduli.viscosity_kelvin};
        const double want[4] = {truth[k].modulus_maxwell, truth[k].viscosity_maxwell, truth[k].modulus_kelvin,
                                truth[k].viscosity_kelvin};
        const std::string at = " at " + format("%g", temperatures[k]) + " C";
        for (int m = 0; m < 4; ++m) r.checks.push_back(relative_check(names[m] + at, want[m], got[m], 1e-6));
        r.checks.push_back(at_most_check("RMS misfit of log10 |G*|" + at + " [-]", 1e-9, f.rms_log10_modulus));
    }
    r.summary = "closed-form sweep through CSV (Hz, kPa, deg) and back; constants recovered to "
                + format("%.1e", std::max({std::abs(fits[0].moduli.viscosity_kelvin / truth[0].viscosity_kelvin - 1),
                                           std::abs(fits[1].moduli.viscosity_kelvin / truth[1].viscosity_kelvin - 1),
                                           std::abs(fits[0].moduli.modulus_kelvin / truth[0].modulus_kelvin - 1),
                                           std::abs(fits[1].moduli.modulus_kelvin / truth[1].modulus_kelvin - 1)}))
                + " (Kelvin constants, the worst determined)";

    // ## The figures: the generated points and the fitted curves, modulus and phase
    plot_sweeps(ctx, r, "closed_form_sweep", "generated sweep", data.sweeps, fits);
    return r;
}

}  // namespace adem::verify
