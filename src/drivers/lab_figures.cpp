// drivers/lab_figures.cpp -- see lab_figures.hpp.
#include "drivers/lab_figures.hpp"

#include "io/csv.hpp"
#include "lab/lab_tests.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace adem {

PlotSpec lab_test_figure(const Scene& s, const LabTest& test, const std::vector<LabRecord>& records)
{
    PlotSpec p;
    p.note = time_scaling_note(s.time_scale);
    p.y_scale = 1e-6;
    if (test.kind == LabTest::Kind::uniaxial) {
        // Two panels: the stress and the radial strain, each against the axial strain, with the
        // values the summary reports written in their titles (theory.md §11.3).
        p.title = s.name + ": uniaxial test at " + format_number(test.uniaxial.strain_rate) + " /s";
        const LoadingFit fit = loading_fit(records, test.uniaxial.fit_fraction);
        const double nu_initial = loading_fit(records, 0.1).poisson_ratio;
        const auto fixed = [](double v, int digits) {
            std::ostringstream o;
            o.setf(std::ios::fixed);
            o.precision(digits);
            o << v;
            return o.str();
        };
        const std::string window = format_number(100.0 * test.uniaxial.fit_fraction) + " %";
        PlotSpec stress, radial;
        stress.title = "axial stress";
        stress.note = "E = " + fixed(fit.youngs_modulus * 1e-6, 1) + " MPa (fit to " + window + " of the peak)";
        radial.title = "radial strain";
        radial.note = "nu = " + fixed(nu_initial, 3) + " (first 10 % of the peak), " + fixed(fit.poisson_ratio, 3) +
                      " (fit to " + window + "), " + fixed(poisson_secant(records), 3) + " (secant at the peak)";
        stress.x_label = radial.x_label = axis_label(quantity_of("axial_strain"));
        stress.y_scale = 1e-6;
        stress.y_label = axis_label(quantity_of("axial_stress"), stress.y_scale);
        radial.y_label = axis_label(quantity_of("radial_strain")) + " (expansion positive)";
        PlotSeries load{"loading", {}}, unload{"unloading", {}}, r_load{"loading", {}}, r_unload{"unloading", {}};
        for (const LabRecord& r : records) {
            (r.phase == 0 ? load : unload).points.emplace_back(r.axial_strain, r.stress);
            (r.phase == 0 ? r_load : r_unload).points.emplace_back(r.axial_strain, r.radial_strain);
        }
        stress.series = {load, unload};
        radial.series = {r_load, r_unload};
        stress.width_share = radial.width_share = 700.0 / 900.0;
        p.panels = {stress, radial};
    } else {
        p.title = s.name + ": creep at " + format_number(test.creep.stress * 1e-3) + " kPa";
        p.x_scale = 1e3;
        p.y_scale = 1.0;
        p.x_label = axis_label({"time from the end of the stress ramp", "s"}, p.x_scale);
        p.y_label = axis_label(quantity_of("axial_strain"));
        PlotSeries strain{"axial strain", {}};
        for (const LabRecord& r : records) strain.points.emplace_back(r.time, r.axial_strain);
        p.series = {strain};
    }
    return p;
}

namespace {

// The parameter's axis: each key's quantity name, joined by " = " when the study sets several keys.
Quantity parameter_quantity(const Study& study)
{
    const auto& units = study.variants.front().scene.key_units;
    Quantity q;
    std::set<std::string> unit_set;
    std::stringstream keys(study.parameter);
    for (std::string key; std::getline(keys, key, '+');) {
        const Quantity k = quantity_of(key, units);
        q.name += (q.name.empty() ? "" : " = ") + k.name;
        unit_set.insert(k.unit);
    }
    q.unit = unit_set.size() == 1 ? *unit_set.begin() : "-";
    return q;
}

struct Stats {
    double mean = 0.0, sd = 0.0;
    std::size_t n = 0;
};

Stats stats_of(const std::vector<double>& v)
{
    Stats s;
    s.n = v.size();
    for (double x : v) s.mean += x / static_cast<double>(s.n);
    if (s.n > 1) {
        double ss = 0.0;
        for (double x : v) ss += (x - s.mean) * (x - s.mean);
        s.sd = std::sqrt(ss / static_cast<double>(s.n - 1));   // sample standard deviation
    }
    return s;
}

}  // namespace

std::vector<StudyFigure> study_figures(const Study& study, const std::vector<StudyRow>& rows)
{
    std::vector<StudyFigure> out;
    if (study.variants.empty()) return out;
    const bool numeric = std::all_of(study.variants.begin(), study.variants.end(),
                                     [](const StudyVariant& v) { return v.value_number.has_value(); });
    const Quantity parameter = parameter_quantity(study);
    // Values spanning a decade or more (a geometric series of moduli, viscosities): a log axis in SI units.
    double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    if (numeric)
        for (const StudyVariant& v : study.variants) lo = std::min(lo, *v.value_number), hi = std::max(hi, *v.value_number);
    const bool log_x = numeric && lo > 0.0 && hi >= 10.0 * lo;
    const double x_scale = numeric && !log_x ? readable_scale(parameter.unit) : 1.0;
    std::vector<std::string> categories;
    if (!numeric)
        for (const StudyVariant& v : study.variants)
            if (v.value_index >= categories.size()) categories.resize(v.value_index + 1), categories[v.value_index] = v.value_label;

    std::vector<std::pair<std::string, std::string>> keys;   // (test, quantity), in table order
    const auto& wanted = study_figure_quantities();
    for (const StudyRow& r : rows)
        if (std::find(wanted.begin(), wanted.end(), r.quantity) != wanted.end() &&
            std::find(keys.begin(), keys.end(), std::pair{r.test, r.quantity}) == keys.end())
            keys.emplace_back(r.test, r.quantity);
    for (const auto& [test, quantity] : keys) {
        std::map<double, std::vector<double>> by_x;   // parameter value (or category index) -> one value per seed
        std::string unit;
        for (const StudyRow& r : rows) {
            if (r.test != test || r.quantity != quantity || !std::isfinite(r.value)) continue;
            unit = r.unit;
            std::size_t index = 0;
            for (const StudyVariant& v : study.variants)
                if (v.value_text == r.parameter_value) index = v.value_index;
            by_x[numeric ? *r.parameter_number : static_cast<double>(index)].push_back(r.value);
        }
        Quantity y = quantity_of(quantity);
        if (!unit.empty()) y.unit = unit;
        StudyFigure f{test, quantity, {}};
        PlotSpec& p = f.spec;
        p.title = study.name + ": " + y.name + " (" + test + " test)";
        p.note = time_scaling_note(study.variants.front().scene.time_scale);
        p.x_label = numeric ? axis_label(parameter, x_scale) : parameter.name;
        p.x_scale = x_scale;
        p.log_x = log_x;
        p.x_categories = categories;
        p.y_scale = readable_scale(y.unit);
        p.y_label = axis_label(y, p.y_scale);
        PlotSeries mean{"", {}, "pt 7 ps 1.5"};
        std::size_t n_lo = std::numeric_limits<std::size_t>::max(), n_hi = 0;
        for (const auto& [x, values] : by_x) {
            const Stats s = stats_of(values);
            mean.points.emplace_back(x, s.mean);
            mean.y_errors.push_back(s.sd);
            n_lo = std::min(n_lo, s.n), n_hi = std::max(n_hi, s.n);
        }
        if (n_hi <= 1) {
            mean.title = "one seed per value (n = 1): no scatter to show";
            mean.y_errors.clear();
            mean.style = "points pt 7 ps 1.5";
        } else {
            const std::string n = n_lo == n_hi ? std::to_string(n_hi) : std::to_string(n_lo) + " to " + std::to_string(n_hi);
            mean.title = "mean ± standard deviation over seeds (n = " + n + " per value)";
        }
        p.series = {mean};
        out.push_back(std::move(f));
    }
    return out;
}

}  // namespace adem
