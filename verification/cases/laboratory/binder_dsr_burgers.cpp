// # Burger's fit of a real binder: a DSR frequency sweep, one temperature at a time
//
// The contact laws of this project carry a Burger's model, four constants per channel
// (theory.md §5, §6). A dynamic shear rheometer (DSR) measures a binder's |G*| and phase angle
// delta over a range of frequencies, and the Burger's model has a closed-form complex modulus
// (theory.md §13.1), so "can four constants describe this binder?" has a sharp answer: fit
// them at each temperature (theory.md §13.2) and look at the misfit (adequate when |G*| is
// within 10 % and delta within 5 deg RMS, theory.md §13.3).
//
// The data: the sweep (0.1-100 rad/s at 10, 22, 34, 46, 58, 70 and 82 C) of the binder
// recovered from the lane 1 mixture of FHWA's Pavement Testing Facility, from ../shared/data
// (see its README.md for the source and licence; the data are never copied into the project).
// Without that folder, or without the file in it, the case is skipped and says why.
//
// What is asserted is what can be known without trusting the model: the file's columns agree
// with each other (G' = |G*| cos delta within the rounding of the printed digits, a check that
// the units were read right) and the best fit is reached from more than one starting point.
// The constants and the misfits are reported, with a flag where four constants are not enough.
#include "cases/laboratory/laboratory_cases.hpp"

#include "cases/case_support.hpp"
#include "cases/laboratory/laboratory_support.hpp"

#include "io/lab_tables.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace adem::verify {

namespace {

namespace fs = std::filesystem;

// ## The data file and its source
//
// The file states its provenance in prose rather than in a `# source:` line, so the case names
// the source for the reader and for the table it writes.
const char* dsr_file = "binder_frequency_sweep_lane1_rep1.csv";
const char* dsr_source =
    "FHWA Turner-Fairbank Highway Research Center asphalt laboratory, public repository "
    "TFHRC-ABML/Pub_TRB_PolymerModified_PTF, file Data.xlsx, sheet \"Binder Frequency Sweep\" (GPL-3.0 licence "
    "file): lane 1 recovered binder, 0 months, replicate 1 (as extracted in ../shared/data, see its README.md)";

// The file prints |G*|, G' and G'' to 3 significant figures, so each is rounded by at most
// half a unit of the third digit (5e-3 relative, for a leading digit 1), and delta to one
// decimal of a degree, rounded by at most 0.05 deg.
constexpr double printed_rounding = 5e-3;           // of a modulus, relative [-]
constexpr double printed_phase_rounding = 0.05;     // of delta [deg]

// The binder is taken as incompressible when its shear constants are turned into the uniaxial
// ones a contact needs (theory.md §14.1: a factor 2 (1 + nu) = 3).
constexpr double binder_poisson = 0.5;   // nu [-]

}  // namespace

CaseResult laboratory_binder_dsr_burgers(const CaseContext& ctx)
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

    // ## The columns agree with each other: G' = |G*| cos delta and G'' = |G*| sin delta
    //
    // With the rounding of the printed digits (above), per row
    // |G' - |G*| cos delta| <= 5e-3 |G'| + 5e-3 |G*| cos delta + |G*| sin delta 0.05 deg,
    // and the same for G'' with sine and cosine exchanged.
    // The largest ratio of a row's difference to its bound must be at most 1; degrees read as
    // radians, or kPa as Pa, would miss by orders of magnitude.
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
        const double dd = printed_phase_rounding * deg, rel = printed_rounding;
        for (std::size_t i = 0; i < table.lines.size(); ++i) {
            const double g = g_abs->values[i], d = phase->values[i];
            const double e1 = std::abs(g_store->values[i] - g * std::cos(d))
                              / (rel * g_store->values[i] + rel * g * std::cos(d) + g * std::sin(d) * dd);
            const double e2 = std::abs(g_loss->values[i] - g * std::sin(d))
                              / (rel * g_loss->values[i] + rel * g * std::sin(d) + g * std::cos(d) * dd);
            worst = std::max({worst, e1, e2});
        }
        r.checks.push_back(at_most_check("largest |G' - |G*| cos delta|, |G'' - |G*| sin delta| over its rounding "
                                         "bound [-]",
                                         1.0, worst));
    }

    // ## The fits, one per temperature
    //
    // The fit runs from 36 starting points built from the data (theory.md §13.2) and keeps the
    // best; at least two of them must reach it, evidence that the minimum is the global one.
    // Each fit's constants, times, misfits, adequacy and uniaxial constants go to a table.
    std::vector<BurgersSweepFit> fits;
    std::string good, bad;
    const fs::path table_csv = ctx.output_dir / "binder_burgers_fit.csv";
    std::vector<std::vector<double>> cols(16);
    for (const DynamicModulusSweep& s : data.sweeps) {
        const BurgersSweepFit f = fit_burgers_dynamic_modulus(s);
        fits.push_back(f);
        const std::string t = format("%g", s.temperature) + " C";
        r.checks.push_back(at_least_check("starting points reaching the best misfit at " + t + " [-]", 2.0,
                                          static_cast<double>(f.starts_at_best)));
        std::string& list = burgers_fit_adequate(f) ? good : bad;
        list += (list.empty() ? "" : ", ") + t;
        const BurgersModuli e = uniaxial_from_shear(f.moduli, binder_poisson);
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
    r.summary = "Burger's adequate (|G*| <= 10 %, delta <= 5 deg RMS) at: " + (good.empty() ? "none" : good)
                + "; not adequate at: " + (bad.empty() ? "none" : bad) + " (table binder_burgers_fit.csv)";

    // ## The figures: measured points and fitted curves, modulus and phase, per temperature
    plot_sweeps(ctx, r, "binder_dsr", "lane 1 binder DSR", data.sweeps, fits);
    return r;
}

}  // namespace adem::verify
