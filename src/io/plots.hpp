// io/plots.hpp -- PNG figures drawn by gnuplot through gnuplot-iostream.
//
// A figure is described by a PlotSpec (axes with quantity names and units, series,
// scales, categories, a note such as the time scaling); gnuplot_script() turns it into
// the gnuplot commands and data, so a test can read what would be drawn. plot_lines()
// pipes that script to gnuplot, writing NAME.png.partial-PID and renaming it when gnuplot
// has finished, like every other result file. A figure none of whose series has a point is not
// drawn (plot_lines() returns false and writes nothing: the caller says why).
// Plotting needs the gnuplot program (Debian package gnuplot-nox, installed by
// .ci/install-deps); without it plot_lines() throws std::runtime_error and writes nothing.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace adem {

struct PlotSeries {
    std::string title;
    std::vector<std::pair<double, double>> points;   // (x, y)
    std::string style = "lines";                     // gnuplot "with" style
    // Empty, or one per point: the half-length of a vertical error bar (drawn "with yerrorbars";
    // style then names only the point type, e.g. "pt 7").
    std::vector<double> y_errors = {};
};

struct PlotSpec {
    std::string title, x_label, y_label;   // labels carry their units, e.g. "axial strain [-]"
    std::vector<PlotSeries> series;
    double x_scale = 1.0, y_scale = 1.0;   // values are plotted times these (e.g. 1e-6 for MPa)
    bool log_x = false, log_y = false;     // logarithmic axes (then every plotted value must be > 0)
    // Non-empty: x is a category, point x = k stands for x_categories[k] (the tick labels); a
    // series then draws points or bars, never a line between categories.
    std::vector<std::string> x_categories = {};
    std::string note = "";                 // a second title line (e.g. the time scaling), "" for none
    // gnuplot's legend position ("top left", "below", "off" ...); "auto" picks a corner the data
    // leave free, or below the plot when every corner has data (legend_position()).
    std::string key = "auto";
    // Non-empty: the figure is these panels side by side, each with its own title, axes, series
    // and legend; this spec gives the figure's title and note only (its own series are not drawn).
    std::vector<PlotSpec> panels = {};
    double width_share = 1.0;   // a panel's width as a share of a one-panel figure's (legend fitting) [-]
};

// The legend position "auto" resolves to for this figure: the first of top left, top right,
// bottom right, bottom left whose legend box holds no plotted point, line or error bar, else
// "below" (under the x label, the bottom margin widened to hold it).
std::string legend_position(const PlotSpec& spec);

// The gnuplot commands (terminal, labels, axes, legend, plot command, inline data) that draw
// spec into `output`. Throws std::invalid_argument for a series that draws lines across
// categories or a log axis with a value <= 0.
std::string gnuplot_script(const PlotSpec& spec, const std::filesystem::path& output);

// True when some series has a point (a figure worth drawing).
bool has_data(const PlotSpec& spec);

// Draws spec into png; returns false (and writes nothing) when no series has a point.
[[nodiscard]] bool plot_lines(const std::filesystem::path& png, const PlotSpec& spec);

// The name and SI unit of a quantity for an axis label, by key path or summary quantity:
// "bonds.kelvin_modulus" -> {"Kelvin modulus E2 of the bonds", "Pa"}. `units` (Scene::key_units)
// supplies the unit of a key path the table does not list; an unknown key keeps its path as name.
struct Quantity {
    std::string name, unit;
};
Quantity quantity_of(const std::string& key, const std::map<std::string, std::string>& units = {});
// "NAME [UNIT]", with the unit as plotted: "Pa" with scale 1e-6 is "MPa", "m" with 1e3 "mm".
std::string axis_label(const Quantity& q, double scale = 1.0);
// The scale that shows a quantity in readable units on a linear axis (Pa: MPa, m: mm), else 1.
double readable_scale(const std::string& unit);

// The note of a time-scaled run (Scene::time_scale = s != 1): "time-scaled by s: laboratory
// time = simulated time x 1/s, laboratory rate = simulated rate / 1/s"; "" when s is 1.
std::string time_scaling_note(double time_scale);

}  // namespace adem
