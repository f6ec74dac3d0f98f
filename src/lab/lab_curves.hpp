// lab/lab_curves.hpp -- measured laboratory curves: units, alignment of a simulated curve
// with a measured one, and the Burger's fit of a dynamic-modulus sweep (theory.md §5).
// Reading them from CSV is io/lab_tables.hpp; nothing here touches a file.
//
// Units. A column's unit is named in its header; values are converted to SI on reading
// (unit_to_si): stress Pa, kPa, MPa, GPa -> Pa; time s, ms, min, h -> s; strain -, %,
// microstrain -> [-]; frequency Hz -> rad/s (omega = 2 pi f), rad/s; angle deg, rad -> rad.
// Temperature (C or K) is a test condition, not an SI quantity of any equation here: it is
// kept in degrees Celsius.
//
// Alignment (align_curves). Both curves have strictly increasing x. The common range is
// the overlap [max(x_m,first, x_s,first), min(x_m,last, x_s,last)] of the two x ranges;
// the simulated curve is interpolated (GSL, linear by default: DEM curves have kinks at
// load reversals, where a spline would ring) at every measured x inside it. The measured
// points are never interpolated: RMSE = sqrt(mean (y_s(x_i) - y_m(x_i))^2) over those
// x_i, in y's unit, and relative to the measured peak |y_m| in the range. Peaks are the
// largest y of each curve's own samples in the common range (resolution: the sample
// spacing): peak error = y_s,peak - y_m,peak, x-at-peak error = x_s,peak - x_m,peak.
//
// Burger's dynamic modulus (fit_burgers_dynamic_modulus). G*(omega) = 1/J*, with
// J* = 1/G_m + 1/(i omega eta_m) + 1/(G_k + i omega eta_k): the series compliance of
// theory.md §5 with (K_m, C_m, K_k, C_k) -> (G_m, eta_m, G_k, eta_k) for a shear sweep
// (|G*|, DSR) or (E_1, eta_1, E_2, eta_2) for a uniaxial one (|E*|). Unknowns are the
// logarithms of the four constants (positive, over decades). Residuals per point:
// ln(|G*|_fit/|G*|_meas) / ln(1.1) and (delta_fit - delta_meas) / 5 deg, so that a 10 %
// modulus misfit and a 5 deg phase misfit weigh the same (the flag criterion below).
// GSL gsl_multifit_nlinear (trust region, Levenberg-Marquardt, analytic Jacobian) from a
// grid of starting points derived from the data; the lowest cost wins.
#pragma once
#include <complex>
#include <string>
#include <vector>

namespace adem {

// ---- units ----------------------------------------------------------------------

enum class Dimension { stress, time, strain, frequency, angle, temperature };
std::string dimension_name(Dimension d);   // "stress" ...

struct UnitInfo {
    Dimension dimension = Dimension::stress;
    double factor = 1.0;    // SI value = factor * value + offset
    double offset = 0.0;    // only temperature (K -> C)
    std::string si;         // the unit after conversion: "Pa", "s", "-", "rad/s", "rad", "C"
};

// The unit named in a header ("MPa", "%", "rad/s", "deg" ...); false when unknown.
bool find_unit(const std::string& name, UnitInfo& out);
// The accepted unit names, for error messages: "Pa, kPa, MPa, GPa, s, ms, ...".
std::string known_units();

// ---- curves ---------------------------------------------------------------------

enum class CurveKind { stress_strain, strain_time, stress_time };
std::string curve_kind_name(CurveKind k);   // "stress-strain" ...

// One measured (or simulated) curve y(x), SI, x strictly increasing.
struct LabCurve {
    CurveKind kind = CurveKind::stress_strain;
    std::string x_name, x_unit;   // e.g. "strain", "-"
    std::string y_name, y_unit;   // e.g. "stress", "Pa"
    std::vector<double> x, y;
    std::string source;           // provenance (the file's "# source:" line)
};

enum class Interpolation { linear, steffen };

struct CurveAlignment {
    double x_begin = 0.0, x_end = 0.0;   // the common range [x unit]
    std::size_t points = 0;              // measured points inside it
    double rmse = 0.0;                   // [y unit]
    double measured_peak = 0.0;          // largest measured y in the range [y unit]
    double rmse_relative = 0.0;          // rmse / |measured_peak| [-]
    double x_at_measured_peak = 0.0;
    double simulated_peak = 0.0;
    double x_at_simulated_peak = 0.0;
    double peak_error = 0.0;             // simulated - measured [y unit]
    double peak_error_relative = 0.0;    // / |measured_peak| [-]
    double x_at_peak_error = 0.0;        // simulated - measured [x unit]
    std::vector<double> x_common, y_measured, y_simulated;   // the compared pairs
};

// Throws std::invalid_argument when a curve has fewer than 2 points or x not strictly
// increasing, or when the common range holds fewer than 2 measured points.
CurveAlignment align_curves(const LabCurve& measured, const LabCurve& simulated,
                            Interpolation method = Interpolation::linear);

// ---- dynamic modulus and the Burger's fit ---------------------------------------

enum class ModulusKind { shear, uniaxial };   // |G*| (DSR) or |E*|

// One sweep at one temperature, SI: omega [rad/s] strictly increasing, modulus [Pa],
// phase [rad].
struct DynamicModulusSweep {
    double temperature = 0.0;   // [C]
    std::vector<double> omega, modulus, phase;
};

struct DynamicModulusData {
    ModulusKind kind = ModulusKind::shear;
    std::vector<DynamicModulusSweep> sweeps;   // in the file's order of temperatures
    std::string source;
};

// The four Burger's constants: G_m, eta_m, G_k, eta_k in shear (E_1, eta_1, E_2, eta_2
// uniaxially).
struct BurgersModuli {
    double modulus_maxwell = 0.0;     // [Pa]
    double viscosity_maxwell = 0.0;   // [Pa s]
    double modulus_kelvin = 0.0;      // [Pa]
    double viscosity_kelvin = 0.0;    // [Pa s]
};

std::complex<double> burgers_complex_modulus(const BurgersModuli& b, double omega);   // [Pa]

struct BurgersSweepFit {
    BurgersModuli moduli;
    double rms_log10_modulus = 0.0;   // RMS of log10|G*|_fit - log10|G*|_meas [-]
    double rms_modulus_percent = 0.0; // (10^rms_log10 - 1) * 100 [%]
    double rms_phase_deg = 0.0;       // RMS of delta_fit - delta_meas [deg]
    double cost = 0.0;                // 1/2 sum of the weighted squared residuals
    int starts = 0;                   // starting points tried
    int converged_starts = 0;         // of which GSL reported convergence
    int starts_at_best = 0;           // of which ended within 1e-6 (relative, or 1e-12 absolute) of the best cost
};

// Not good enough when the |G*| misfit exceeds 10 % or the phase misfit 5 deg.
constexpr double burgers_modulus_misfit_limit_percent = 10.0;
constexpr double burgers_phase_misfit_limit_deg = 5.0;
bool burgers_fit_adequate(const BurgersSweepFit& f);

// Throws std::invalid_argument for fewer than 4 points, a non-positive modulus or
// frequency, or a phase outside (0, pi/2).
BurgersSweepFit fit_burgers_dynamic_modulus(const DynamicModulusSweep& sweep);

// A shear Burger's material as the uniaxial one of theory.md §9 for a constant Poisson
// ratio nu (all four operators proportional): every constant times 2 (1 + nu), 3 when
// incompressible.
BurgersModuli uniaxial_from_shear(const BurgersModuli& shear, double nu);

}  // namespace adem
