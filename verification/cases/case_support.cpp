// cases/case_support.cpp -- see case_support.hpp.
#include "cases/case_support.hpp"

#include <cmath>
#include <exception>
#include <sstream>

namespace adem::verify {

void figure(const CaseContext& ctx, CaseResult& r, const std::string& file, const PlotSpec& spec)
{
    const auto png = ctx.output_dir / file;
    auto not_drawn = [&](const std::string& why) {   // appended piece by piece (GCC 12 -Wrestrict false alarm)
        if (!r.summary.empty()) r.summary += ' ';
        r.summary += "(figure ";
        r.summary += file;
        r.summary += " not drawn: ";
        r.summary += why;
        r.summary += ')';
    };
    try {
        if (plot_lines(png, spec)) r.figures.push_back(png);
        else not_drawn("no series has a point");
    } catch (const std::exception& e) {
        not_drawn(e.what());
    }
}

PlotSeries series(std::string title, Points points, std::string style)
{
    return {std::move(title), std::move(points), std::move(style)};
}

PlotSeries marker(std::string title, double x, double lo, double hi)
{
    return {std::move(title), {{x, lo}, {x, hi}}, "lines dt 3"};
}

Points zip(const std::vector<double>& x, const std::vector<double>& y)
{
    Points out;
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) out.emplace_back(x[i], y[i]);
    return out;
}

Check within(std::string quantity, double reference, double computed, double error, std::string kind,
             double tolerance)
{
    Check c{std::move(quantity), reference, computed, error, std::move(kind), tolerance, false};
    c.passed = std::isfinite(error) && error <= tolerance;
    return c;
}

std::string fmt(double x, int digits)
{
    std::ostringstream s;
    s.precision(digits);
    s << x;
    return s.str();
}

}  // namespace adem::verify
