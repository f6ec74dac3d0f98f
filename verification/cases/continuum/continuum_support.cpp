// verification/cases/continuum/continuum_support.cpp -- see continuum_support.hpp.
#include "cases/continuum/continuum_support.hpp"

#include <utility>

namespace adem::verify {

oracle::CvodeTolerances continuum_tolerances(double stress_scale, double strain_scale)
{
    return {.rtol = 1e-10, .atol_0 = 1e-10 * stress_scale, .atol_1 = 1e-10 * strain_scale};
}

oracle::CvodeTolerances creep_tolerances(const oracle::BurgersMaterial& m, double sigma, double t_end)
{
    return {.rtol = 1e-10, .atol_0 = 1e-10 * sigma / m.e2, .atol_1 = 1e-10 * sigma * t_end / m.eta1};
}

std::vector<double> cvode_load_unload(const oracle::BurgersMaterial& m, double eps_dot, double t1,
                                      const std::vector<double>& t)
{
    return oracle::integrate_strain_driven(
        m, [=](double s) { return s < t1 ? eps_dot : -eps_dot; }, 0.0, t, {t1},
        continuum_tolerances(eps_dot * m.eta1, eps_dot * t1));
}

BurgersFit fit_burgers_constant_rate(const std::vector<double>& time, const std::vector<double>& stress,
                                     double strain_rate, const oracle::BurgersMaterial& initial, double t_turn)
{
    auto model = [&](const std::vector<double>& p, std::size_t i) {
        const oracle::BurgersMaterial m{p[0], p[1], p[2], p[3]};
        return time[i] <= t_turn ? oracle::ramp_stress(m, strain_rate, time[i])
                                 : oracle::ramp_unload_stress(m, strain_rate, t_turn, time[i]);
    };
    BurgersFit out;
    out.fit = fit_positive(model, stress, {initial.e1, initial.eta1, initial.e2, initial.eta2});
    const auto& p = out.fit.params;
    const auto& s = out.fit.standard_errors;
    out.material = {p[0], p[1], p[2], p[3]};
    out.standard_error = {s[0], s[1], s[2], s[3]};
    return out;
}

BurgersFit fit_burgers_constant_rate_best(const std::vector<double>& time, const std::vector<double>& stress,
                                          double strain_rate, const std::vector<oracle::BurgersMaterial>& starts,
                                          double t_turn, double* first_over_best)
{
    BurgersFit best;
    double first = 0.0;
    for (std::size_t i = 0; i < starts.size(); ++i) {
        BurgersFit f = fit_burgers_constant_rate(time, stress, strain_rate, starts[i], t_turn);
        if (i == 0) first = f.fit.chi2;
        if (i == 0 || f.fit.chi2 < best.fit.chi2) best = std::move(f);
    }
    if (first_over_best) *first_over_best = best.fit.chi2 > 0.0 ? first / best.fit.chi2 : 1.0;
    return best;
}

oracle::BurgersMaterial affine_burgers_material(const World& w, double volume)
{
    const auto e = affine_burgers_estimates(w, volume);
    return {axial_modulus(e[0]), axial_modulus(e[1]), axial_modulus(e[2]), axial_modulus(e[3])};
}

SpecimenSpec scene_specimen(const CaseContext& ctx, const std::string& scene, Scene* out, double mould,
                            double solid_fraction)
{
    Scene s = read_scene((ctx.source_dir / "paper" / "scenes" / scene).string());
    SpecimenSpec spec = *s.specimen;
    spec.packing.mould_diameter_m = mould;
    spec.packing.mould_height_m = mould;
    spec.packing.solid_fraction = solid_fraction;
    if (out) *out = std::move(s);
    return spec;
}

}  // namespace adem::verify
