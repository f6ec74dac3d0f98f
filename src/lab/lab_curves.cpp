// lab/lab_curves.cpp -- see lab_curves.hpp.
#include "lab/lab_curves.hpp"

#include "core/gsl_handle.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>

namespace adem {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;

struct UnitRow {
    const char* name;
    UnitInfo info;
};

const std::vector<UnitRow>& unit_table()
{
    static const std::vector<UnitRow> table = {
        {"Pa", {Dimension::stress, 1.0, 0.0, "Pa"}},
        {"kPa", {Dimension::stress, 1e3, 0.0, "Pa"}},
        {"MPa", {Dimension::stress, 1e6, 0.0, "Pa"}},
        {"GPa", {Dimension::stress, 1e9, 0.0, "Pa"}},
        {"s", {Dimension::time, 1.0, 0.0, "s"}},
        {"ms", {Dimension::time, 1e-3, 0.0, "s"}},
        {"min", {Dimension::time, 60.0, 0.0, "s"}},
        {"h", {Dimension::time, 3600.0, 0.0, "s"}},
        {"-", {Dimension::strain, 1.0, 0.0, "-"}},
        {"%", {Dimension::strain, 1e-2, 0.0, "-"}},
        {"microstrain", {Dimension::strain, 1e-6, 0.0, "-"}},
        {"Hz", {Dimension::frequency, 2.0 * pi, 0.0, "rad/s"}},   // omega = 2 pi f
        {"rad/s", {Dimension::frequency, 1.0, 0.0, "rad/s"}},
        {"deg", {Dimension::angle, deg, 0.0, "rad"}},
        {"rad", {Dimension::angle, 1.0, 0.0, "rad"}},
        {"C", {Dimension::temperature, 1.0, 0.0, "C"}},
        {"K", {Dimension::temperature, 1.0, -273.15, "C"}},
    };
    return table;
}

void check_curve(const std::vector<double>& x, const std::vector<double>& y, const char* which)
{
    const std::string w(which);
    if (x.size() != y.size()) throw std::invalid_argument(w + " curve: x and y differ in length");
    if (x.size() < 2) throw std::invalid_argument(w + " curve: fewer than 2 points");
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
            throw std::invalid_argument(w + " curve: point " + std::to_string(i) + " is not finite");
        if (i && !(x[i] > x[i - 1]))
            throw std::invalid_argument(w + " curve: x is not strictly increasing at point " + std::to_string(i));
    }
}

// ---- the Burger's fit ----

const double modulus_weight = std::log(1.0 + burgers_modulus_misfit_limit_percent / 100.0);   // ln 1.1
const double phase_weight = burgers_phase_misfit_limit_deg * deg;                             // 5 deg

struct FitData {
    const DynamicModulusSweep* sweep;
};

BurgersModuli from_log(const gsl_vector* q)
{
    return {std::exp(gsl_vector_get(q, 0)), std::exp(gsl_vector_get(q, 1)), std::exp(gsl_vector_get(q, 2)),
            std::exp(gsl_vector_get(q, 3))};
}

std::complex<double> compliance(const BurgersModuli& b, double omega)   // J*, theory.md §5
{
    const std::complex<double> i(0.0, 1.0);
    return 1.0 / b.modulus_maxwell + 1.0 / (i * omega * b.viscosity_maxwell)
           + 1.0 / (b.modulus_kelvin + i * omega * b.viscosity_kelvin);
}

int residuals(const gsl_vector* q, void* params, gsl_vector* f)
{
    const DynamicModulusSweep& s = *static_cast<FitData*>(params)->sweep;
    const BurgersModuli b = from_log(q);
    const std::size_t n = s.omega.size();
    for (std::size_t k = 0; k < n; ++k) {
        const std::complex<double> j = compliance(b, s.omega[k]);
        gsl_vector_set(f, k, (-std::log(std::abs(j)) - std::log(s.modulus[k])) / modulus_weight);
        gsl_vector_set(f, n + k, (-std::arg(j) - s.phase[k]) / phase_weight);
    }
    return GSL_SUCCESS;
}

// d ln G* / d ln p_j = -(p_j dJ*/dp_j) / J*; its real part moves ln|G*|, its imaginary part delta.
int jacobian(const gsl_vector* q, void* params, gsl_matrix* jac)
{
    const DynamicModulusSweep& s = *static_cast<FitData*>(params)->sweep;
    const BurgersModuli b = from_log(q);
    const std::complex<double> i(0.0, 1.0);
    const std::size_t n = s.omega.size();
    for (std::size_t k = 0; k < n; ++k) {
        const double w = s.omega[k];
        const std::complex<double> j = compliance(b, w);
        const std::complex<double> kelvin = b.modulus_kelvin + i * w * b.viscosity_kelvin;
        const std::array<std::complex<double>, 4> p_dj = {
            -1.0 / b.modulus_maxwell, -1.0 / (i * w * b.viscosity_maxwell),
            -b.modulus_kelvin / (kelvin * kelvin), -i * w * b.viscosity_kelvin / (kelvin * kelvin)};
        for (std::size_t m = 0; m < 4; ++m) {
            const std::complex<double> d = -p_dj[m] / j;
            gsl_matrix_set(jac, k, m, d.real() / modulus_weight);
            gsl_matrix_set(jac, n + k, m, d.imag() / phase_weight);
        }
    }
    return GSL_SUCCESS;
}

void check_sweep(const DynamicModulusSweep& s)
{
    const std::string t = "sweep at " + std::to_string(s.temperature) + " C: ";
    if (s.omega.size() != s.modulus.size() || s.omega.size() != s.phase.size())
        throw std::invalid_argument(t + "omega, modulus and phase differ in length");
    if (s.omega.size() < 4) throw std::invalid_argument(t + "fewer than 4 points for 4 constants");
    for (std::size_t k = 0; k < s.omega.size(); ++k) {
        if (!(s.omega[k] > 0.0) || !(s.modulus[k] > 0.0) || !std::isfinite(s.omega[k]) || !std::isfinite(s.modulus[k]))
            throw std::invalid_argument(t + "point " + std::to_string(k) + ": omega and |G*| must be > 0");
        if (!(s.phase[k] > 0.0 && s.phase[k] < pi / 2))
            throw std::invalid_argument(t + "point " + std::to_string(k)
                                        + ": phase must be in (0, pi/2) rad for a Burger's material");
    }
}

}  // namespace

std::string dimension_name(Dimension d)
{
    switch (d) {
    case Dimension::stress: return "stress";
    case Dimension::time: return "time";
    case Dimension::strain: return "strain";
    case Dimension::frequency: return "frequency";
    case Dimension::angle: return "angle";
    case Dimension::temperature: return "temperature";
    }
    return "?";
}

bool find_unit(const std::string& name, UnitInfo& out)
{
    for (const UnitRow& r : unit_table())
        if (name == r.name) {
            out = r.info;
            return true;
        }
    return false;
}

std::string known_units()
{
    std::string s;
    for (const UnitRow& r : unit_table()) s += (s.empty() ? "" : ", ") + std::string(r.name);
    return s;
}

std::string curve_kind_name(CurveKind k)
{
    switch (k) {
    case CurveKind::stress_strain: return "stress-strain";
    case CurveKind::strain_time: return "strain-time";
    case CurveKind::stress_time: return "stress-time";
    }
    return "?";
}

CurveAlignment align_curves(const LabCurve& measured, const LabCurve& simulated, Interpolation method)
{
    check_curve(measured.x, measured.y, "measured");
    check_curve(simulated.x, simulated.y, "simulated");
    CurveAlignment a;
    a.x_begin = std::max(measured.x.front(), simulated.x.front());
    a.x_end = std::min(measured.x.back(), simulated.x.back());

    const gsl_interp_type* type = method == Interpolation::linear ? gsl_interp_linear : gsl_interp_steffen;
    if (simulated.x.size() < gsl_interp_type_min_size(type))
        throw std::invalid_argument("simulated curve: too few points for the interpolation");
    const GslHandle<gsl_interp> interp = gsl_owned(gsl_interp_alloc(type, simulated.x.size()), gsl_interp_free);
    const GslHandle<gsl_interp_accel> acc = gsl_owned(gsl_interp_accel_alloc(), gsl_interp_accel_free);
    gsl_interp_init(interp.get(), simulated.x.data(), simulated.y.data(), simulated.x.size());
    auto y_sim = [&](double x) {
        return gsl_interp_eval(interp.get(), simulated.x.data(), simulated.y.data(), x, acc.get());
    };

    double sum2 = 0.0;
    a.measured_peak = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < measured.x.size(); ++i) {
        const double x = measured.x[i];
        if (x < a.x_begin || x > a.x_end) continue;
        const double ys = y_sim(x);
        a.x_common.push_back(x);
        a.y_measured.push_back(measured.y[i]);
        a.y_simulated.push_back(ys);
        sum2 += (ys - measured.y[i]) * (ys - measured.y[i]);
        if (measured.y[i] > a.measured_peak) {
            a.measured_peak = measured.y[i];
            a.x_at_measured_peak = x;
        }
    }
    a.points = a.x_common.size();
    if (a.points < 2)
        throw std::invalid_argument("the common x range [" + std::to_string(a.x_begin) + ", "
                                    + std::to_string(a.x_end) + "] holds fewer than 2 measured points");
    a.rmse = std::sqrt(sum2 / static_cast<double>(a.points));
    a.rmse_relative = a.rmse / std::abs(a.measured_peak);

    // Simulated peak: its samples in the range and its values at the two ends of the range.
    a.simulated_peak = y_sim(a.x_begin);
    a.x_at_simulated_peak = a.x_begin;
    if (const double ye = y_sim(a.x_end); ye > a.simulated_peak) {
        a.simulated_peak = ye;
        a.x_at_simulated_peak = a.x_end;
    }
    for (std::size_t i = 0; i < simulated.x.size(); ++i)
        if (simulated.x[i] >= a.x_begin && simulated.x[i] <= a.x_end && simulated.y[i] > a.simulated_peak) {
            a.simulated_peak = simulated.y[i];
            a.x_at_simulated_peak = simulated.x[i];
        }
    a.peak_error = a.simulated_peak - a.measured_peak;
    a.peak_error_relative = a.peak_error / std::abs(a.measured_peak);
    a.x_at_peak_error = a.x_at_simulated_peak - a.x_at_measured_peak;
    return a;
}

std::complex<double> burgers_complex_modulus(const BurgersModuli& b, double omega)
{
    return 1.0 / compliance(b, omega);
}

bool burgers_fit_adequate(const BurgersSweepFit& f)
{
    return f.rms_modulus_percent <= burgers_modulus_misfit_limit_percent
           && f.rms_phase_deg <= burgers_phase_misfit_limit_deg;
}

BurgersSweepFit fit_burgers_dynamic_modulus(const DynamicModulusSweep& sweep)
{
    check_sweep(sweep);
    const GslErrorsAsStatus quiet;
    const std::size_t n = sweep.omega.size();
    FitData data{&sweep};

    // Starting points from the data: the Maxwell viscosity from the low-frequency loss
    // modulus (G'' -> omega eta_m), the springs around the high-frequency |G*|, the
    // Kelvin time across the frequency window.
    const double w_lo = sweep.omega.front(), w_hi = sweep.omega.back();
    const double g_hi = sweep.modulus.back();
    const double eta_lo = sweep.modulus.front() * std::sin(sweep.phase.front()) / w_lo;
    std::vector<std::array<double, 4>> starts;
    for (double gm : {1.0, 10.0, 100.0})
        for (double em : {1.0, 10.0})
            for (double gk : {0.1, 1.0})
                for (double tk : {1.0 / w_hi, 1.0 / std::sqrt(w_lo * w_hi), 1.0 / w_lo})
                    starts.push_back({gm * g_hi, em * eta_lo, gk * g_hi, gk * g_hi * tk});

    gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
    params.trs = gsl_multifit_nlinear_trs_lm;
    params.scale = gsl_multifit_nlinear_scale_more;
    const GslHandle<gsl_multifit_nlinear_workspace> work =
        gsl_owned(gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, 2 * n, 4), gsl_multifit_nlinear_free);
    gsl_multifit_nlinear_fdf fdf{};
    fdf.f = residuals;
    fdf.df = jacobian;
    fdf.fvv = nullptr;
    fdf.n = 2 * n;
    fdf.p = 4;
    fdf.params = &data;

    std::vector<double> costs;
    BurgersSweepFit best;
    best.cost = std::numeric_limits<double>::infinity();
    const GslHandle<gsl_vector> q0 = gsl_owned(gsl_vector_alloc(4), gsl_vector_free);
    for (const auto& s : starts) {
        for (std::size_t m = 0; m < 4; ++m) gsl_vector_set(q0.get(), m, std::log(s[m]));
        ++best.starts;
        if (gsl_multifit_nlinear_init(q0.get(), &fdf, work.get()) != GSL_SUCCESS) continue;
        int info = 0;
        const int status = gsl_multifit_nlinear_driver(1000, 1e-14, 1e-14, 1e-15, nullptr, nullptr, &info, work.get());
        if (status == GSL_SUCCESS) ++best.converged_starts;
        const gsl_vector* r = gsl_multifit_nlinear_residual(work.get());
        double cost = 0.0;
        for (std::size_t k = 0; k < 2 * n; ++k) cost += 0.5 * gsl_vector_get(r, k) * gsl_vector_get(r, k);
        costs.push_back(cost);
        if (std::isfinite(cost) && cost < best.cost) {
            best.cost = cost;
            best.moduli = from_log(gsl_multifit_nlinear_position(work.get()));
        }
    }
    if (!std::isfinite(best.cost))
        throw std::runtime_error("Burger's fit at " + std::to_string(sweep.temperature)
                                 + " C: no starting point gave a finite misfit");

    for (double c : costs)
        if (c <= best.cost * (1.0 + 1e-6) + 1e-12) ++best.starts_at_best;   // 1e-12: exact data

    double s_g = 0.0, s_d = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        const std::complex<double> g = burgers_complex_modulus(best.moduli, sweep.omega[k]);
        const double dg = std::log10(std::abs(g)) - std::log10(sweep.modulus[k]);
        const double dd = (std::arg(g) - sweep.phase[k]) / deg;
        s_g += dg * dg;
        s_d += dd * dd;
    }
    best.rms_log10_modulus = std::sqrt(s_g / static_cast<double>(n));
    best.rms_modulus_percent = (std::pow(10.0, best.rms_log10_modulus) - 1.0) * 100.0;
    best.rms_phase_deg = std::sqrt(s_d / static_cast<double>(n));
    return best;
}

BurgersModuli uniaxial_from_shear(const BurgersModuli& shear, double nu)
{
    if (!(nu > -1.0 && nu <= 0.5)) throw std::invalid_argument("Poisson ratio must be in (-1, 0.5]");
    const double f = 2.0 * (1.0 + nu);   // E = 2 G (1 + nu); 3 G at nu = 0.5
    return {f * shear.modulus_maxwell, f * shear.viscosity_maxwell, f * shear.modulus_kelvin,
            f * shear.viscosity_kelvin};
}

}  // namespace adem
