// verification/cases/laboratory/laboratory_support.cpp -- see laboratory_support.hpp.
#include "cases/laboratory/laboratory_support.hpp"

#include "cases/case_support.hpp"

#include <cmath>
#include <complex>

namespace adem::verify {

void plot_sweeps(const CaseContext& ctx, CaseResult& r, const std::string& stem, const std::string& what,
                 const std::vector<DynamicModulusSweep>& sweeps, const std::vector<BurgersSweepFit>& fits)
{
    PlotSpec g{what + ": |G*|, measured (points) and Burger's fit (lines)", "angular frequency [rad/s]",
               "dynamic modulus |G*| [Pa]", {}, 1.0, 1.0, true, true};
    PlotSpec d{what + ": phase angle, measured (points) and Burger's fit (lines)", "angular frequency [rad/s]",
               "phase angle [deg]", {}, 1.0, 1.0, true, false};
    for (std::size_t k = 0; k < sweeps.size(); ++k) {
        const DynamicModulusSweep& s = sweeps[k];
        const std::string t = std::isnan(s.temperature) ? "" : format("%g", s.temperature) + " C ";
        static const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2"};
        const std::string lc = std::string(" lc rgb '") + colours[k % 7] + "'";   // data and fit in one colour
        PlotSeries gm{t + "data", {}, "points pt 7 ps 0.8" + lc}, dm{t + "data", {}, "points pt 7 ps 0.8" + lc};
        PlotSeries gf{t + "Burger's", {}, "lines" + lc}, df{t + "Burger's", {}, "lines" + lc};
        for (std::size_t i = 0; i < s.omega.size(); ++i) {
            gm.points.emplace_back(s.omega[i], s.modulus[i]);
            dm.points.emplace_back(s.omega[i], s.phase[i] / deg);
        }
        const double a = std::log10(s.omega.front()), b = std::log10(s.omega.back());
        for (int i = 0; i <= 100; ++i) {
            const double lw = a + (b - a) * i / 100.0;
            const std::complex<double> gs = burgers_complex_modulus(fits[k].moduli, std::pow(10.0, lw));
            gf.points.emplace_back(std::pow(10.0, lw), std::abs(gs));
            df.points.emplace_back(std::pow(10.0, lw), std::arg(gs) / deg);
        }
        g.series.push_back(gm), g.series.push_back(gf);
        d.series.push_back(dm), d.series.push_back(df);
    }
    figure(ctx, r, stem + "_modulus.png", g);
    figure(ctx, r, stem + "_phase.png", d);
}

}  // namespace adem::verify
