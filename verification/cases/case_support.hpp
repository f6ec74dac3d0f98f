// cases/case_support.hpp -- what every verification case uses to report: figures, series,
// a check with an error of its own making, and numbers as text.
#pragma once
#include "io/plots.hpp"
#include "suite/case.hpp"

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace adem::verify {

using Points = std::vector<std::pair<double, double>>;   // (x, y)

// Draws ctx.output_dir/FILE (a .png) and lists it among the case's figures. Without
// gnuplot, or with no point in any series, the figure is noted in the summary instead (with
// the reason): a missing plot is not a failed check.
void figure(const CaseContext& ctx, CaseResult& r, const std::string& file, const PlotSpec& spec);

PlotSeries series(std::string title, Points points, std::string style = "lines");
// A vertical line at x from y = lo to y = hi (an event: a break, a zero crossing).
PlotSeries marker(std::string title, double x, double lo, double hi);
// (x_i, y_i) for the common length of x and y.
Points zip(const std::vector<double>& x, const std::vector<double>& y);

// A check whose error the case computed itself (a largest deviation over a history, a
// difference of orders): passed when the error is finite and at most the tolerance.
Check within(std::string quantity, double reference, double computed, double error, std::string kind,
             double tolerance);

// x with `digits` significant digits ("2.35e-06").
std::string fmt(double x, int digits = 3);
// printf-style text, at most 1023 characters.
template <class... T>
std::string format(const char* f, T... values)
{
    char buf[1024];
    std::snprintf(buf, sizeof buf, f, values...);
    return buf;
}

}  // namespace adem::verify
