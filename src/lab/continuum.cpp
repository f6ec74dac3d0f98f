// lab/continuum.cpp -- theory.md §9.3 (see continuum.hpp).
#include "lab/continuum.hpp"

#include "core/gsl_handle.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <cmath>
#include <stdexcept>

namespace adem {

namespace {

struct FitData {
    const std::function<double(const std::vector<double>&, std::size_t)>* model;
    const std::vector<double>* y;
    std::vector<double> p;   // scratch
};

int residuals(const gsl_vector* x, void* data, gsl_vector* f)
{
    auto* d = static_cast<FitData*>(data);
    for (std::size_t k = 0; k < d->p.size(); ++k) d->p[k] = std::exp(gsl_vector_get(x, k));
    for (std::size_t i = 0; i < d->y->size(); ++i) {
        const double r = (*d->model)(d->p, i) - (*d->y)[i];
        if (!std::isfinite(r)) return GSL_EDOM;
        gsl_vector_set(f, i, r);
    }
    return GSL_SUCCESS;
}

}  // namespace

PositiveFit fit_positive(const std::function<double(const std::vector<double>& p, std::size_t i)>& model,
                         const std::vector<double>& y, const std::vector<double>& initial, double xtol,
                         std::size_t max_iterations)
{
    const std::size_t n = y.size(), p = initial.size();
    if (p == 0 || n <= p) throw std::invalid_argument("fit_positive: need more data points than parameters");
    for (double v : initial)
        if (!(v > 0.0) || !std::isfinite(v)) throw std::invalid_argument("fit_positive: initial values must be > 0");
    FitData data{&model, &y, std::vector<double>(p)};
    gsl_multifit_nlinear_fdf fdf{};
    fdf.f = residuals;
    fdf.df = nullptr;    // finite-difference Jacobian
    fdf.fvv = nullptr;
    fdf.n = n;
    fdf.p = p;
    fdf.params = &data;
    gsl_multifit_nlinear_parameters settings = gsl_multifit_nlinear_default_parameters();
    settings.trs = gsl_multifit_nlinear_trs_lm;
    settings.scale = gsl_multifit_nlinear_scale_more;
    const GslHandle<gsl_multifit_nlinear_workspace> owned_work =
        gsl_owned(gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &settings, n, p), gsl_multifit_nlinear_free);
    gsl_multifit_nlinear_workspace* work = owned_work.get();
    const GslHandle<gsl_vector> x = gsl_owned(gsl_vector_alloc(p), gsl_vector_free);
    for (std::size_t k = 0; k < p; ++k) gsl_vector_set(x.get(), k, std::log(initial[k]));
    const GslErrorsAsStatus quiet;
    PositiveFit out;
    int status = gsl_multifit_nlinear_init(x.get(), &fdf, work);
    int info = 0;
    if (status == GSL_SUCCESS)
        status = gsl_multifit_nlinear_driver(max_iterations, xtol, 1e-14, 0.0, nullptr, nullptr, &info, work);
    out.status = status;
    out.convergence = info;
    out.iterations = gsl_multifit_nlinear_niter(work);
    const gsl_vector* best = gsl_multifit_nlinear_position(work);
    const gsl_vector* f = gsl_multifit_nlinear_residual(work);
    double chi2 = 0.0;
    gsl_blas_ddot(f, f, &chi2);
    out.chi2 = chi2;
    out.rms_residual = std::sqrt(chi2 / static_cast<double>(n));
    const GslHandle<gsl_matrix> covar = gsl_owned(gsl_matrix_alloc(p, p), gsl_matrix_free);
    gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(work), 0.0, covar.get());
    const double s2 = chi2 / static_cast<double>(n - p);
    for (std::size_t k = 0; k < p; ++k) {
        const double value = std::exp(gsl_vector_get(best, k));
        const double se_log = std::sqrt(s2 * gsl_matrix_get(covar.get(), k, k));
        out.params.push_back(value);
        out.log_standard_errors.push_back(se_log);
        out.standard_errors.push_back(value * se_log);
    }
    return out;
}

std::array<AffineEstimate, 4> affine_burgers_estimates(const World& w, double volume)
{
    std::array<std::vector<AffineSpring>, 4> springs;
    for (const auto& bond : w.burgers_bonds) {
        const Vec3 l = w.balls[bond.b].position - w.balls[bond.a].position;
        const BurgersChannel::Params& n = bond.params.normal;
        const BurgersChannel::Params& s = bond.params.shear;
        springs[0].push_back({l, n.k_maxwell, s.k_maxwell});
        springs[1].push_back({l, n.c_maxwell, s.c_maxwell});
        springs[2].push_back({l, n.k_kelvin, s.k_kelvin});
        springs[3].push_back({l, n.c_kelvin, s.c_kelvin});
    }
    std::array<AffineEstimate, 4> out;
    for (int k = 0; k < 4; ++k) out[k] = affine_estimate(springs[k], volume);
    return out;
}

double axial_modulus(const AffineEstimate& e)
{
    return 1.0 / e.stiffness.inverse()(2, 2);
}

}  // namespace adem
