// io/plots.hpp -- PNG line plots drawn by gnuplot through gnuplot-iostream.
//
// Each plot is written as NAME.png.partial-PID and renamed when gnuplot has finished,
// like every other result file. Plotting needs the gnuplot program (Debian package
// gnuplot-nox, installed by .ci/install-deps); without it plot_lines() throws
// std::runtime_error and writes nothing.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace adem {

struct PlotSeries {
    std::string title;
    std::vector<std::pair<double, double>> points;   // (x, y)
    std::string style = "lines";                     // gnuplot "with" style
};

struct PlotSpec {
    std::string title, x_label, y_label;   // labels carry their units, e.g. "axial strain [-]"
    std::vector<PlotSeries> series;
    double x_scale = 1.0, y_scale = 1.0;   // values are plotted times these (e.g. 1e-6 for MPa)
    bool log_x = false, log_y = false;     // logarithmic axes (then every plotted value must be > 0)
    std::string key = "top left";          // gnuplot's legend position: "bottom right", "outside", "off" ...
};

void plot_lines(const std::filesystem::path& png, const PlotSpec& spec);

}  // namespace adem
