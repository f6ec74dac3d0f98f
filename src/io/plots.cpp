// io/plots.cpp -- see plots.hpp.
#include "io/plots.hpp"

#include "io/output_files.hpp"

#include <gnuplot-iostream.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace adem {

namespace {

std::string quoted(const std::string& s)
{
    std::string out = "\"";
    for (char c : s) out += (c == '"' ? '\'' : c);
    return out + "\"";
}

std::string number(double v)   // shortest text that reads back to v, independent of the locale
{
    char buf[32];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

// The figure's geometry as gnuplot draws it at 900 x 600 px with an 11 pt sans font: the
// plot area is about 780 x 480 px, a legend line about 17 px high, a character about 7 px
// wide and a line sample with its gap about 8 characters.
constexpr double plot_width_px = 780.0, plot_height_px = 480.0, key_line_px = 17.0, char_px = 7.0;
constexpr int key_sample_chars = 18;   // the line sample, gaps and the box's border (measured on a drawn legend)

bool draws_line(const PlotSeries& s)
{
    return s.y_errors.empty() && (s.style.find("lines") != std::string::npos || s.style.find("steps") != std::string::npos);
}

// A plotted point in the frame of the axes: (0, 0) bottom left, (1, 1) top right of the data's extent.
struct Frame {
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
    bool log_x = false, log_y = false;
    double u(double x) const { return x1 > x0 ? ((log_x ? std::log10(x) : x) - x0) / (x1 - x0) : 0.5; }
    double v(double y) const { return y1 > y0 ? ((log_y ? std::log10(y) : y) - y0) / (y1 - y0) : 0.5; }
};

// Every plotted point, scaled: the series' points and the ends of their error bars.
std::vector<std::vector<std::pair<double, double>>> plotted(const PlotSpec& spec)
{
    std::vector<std::vector<std::pair<double, double>>> out;
    for (const PlotSeries& s : spec.series) {
        std::vector<std::pair<double, double>> p;
        for (std::size_t k = 0; k < s.points.size(); ++k) {
            const double x = s.points[k].first * spec.x_scale, y = s.points[k].second * spec.y_scale;
            p.emplace_back(x, y);
            if (k < s.y_errors.size()) {
                p.emplace_back(x, y - s.y_errors[k] * spec.y_scale);
                p.emplace_back(x, y + s.y_errors[k] * spec.y_scale);
            }
        }
        out.push_back(std::move(p));
    }
    return out;
}

// The axes' extent: the data's extent widened by a twentieth on each side (to whole decades on
// a log axis); the script sets it, so the legend's box is placed in the frame gnuplot draws.
Frame frame_of(const PlotSpec& spec)
{
    Frame f;
    f.log_x = spec.log_x, f.log_y = spec.log_y;
    f.x0 = f.y0 = std::numeric_limits<double>::infinity();
    f.x1 = f.y1 = -std::numeric_limits<double>::infinity();
    for (const auto& p : plotted(spec))
        for (auto [x, y] : p) {
            if ((f.log_x && x <= 0.0) || (f.log_y && y <= 0.0) || !std::isfinite(x) || !std::isfinite(y)) continue;
            const double a = f.log_x ? std::log10(x) : x, b = f.log_y ? std::log10(y) : y;
            f.x0 = std::min(f.x0, a), f.x1 = std::max(f.x1, a), f.y0 = std::min(f.y0, b), f.y1 = std::max(f.y1, b);
        }
    if (!std::isfinite(f.x0)) return Frame{};
    for (auto [lo, hi, log] : {std::tuple{&f.x0, &f.x1, f.log_x}, std::tuple{&f.y0, &f.y1, f.log_y}}) {
        if (log) {   // whole decades, so that at least two labelled ticks show, none on a point
            *lo = std::floor(*lo - 0.1), *hi = std::ceil(*hi + 0.1);
            continue;
        }
        const double pad = *hi > *lo ? 0.05 * (*hi - *lo) : std::max(0.5, 0.1 * std::abs(*lo));
        *lo -= pad, *hi += pad;
    }
    if (!spec.x_categories.empty()) f.x0 = -0.5, f.x1 = static_cast<double>(spec.x_categories.size()) - 0.5;
    return f;
}

}  // namespace

bool has_data(const PlotSpec& spec)
{
    if (!spec.panels.empty()) return std::any_of(spec.panels.begin(), spec.panels.end(), [](const PlotSpec& p) { return has_data(p); });
    return std::any_of(spec.series.begin(), spec.series.end(), [](const PlotSeries& s) { return !s.points.empty(); });
}

std::string legend_position(const PlotSpec& spec)
{
    if (spec.key != "auto") return spec.key;
    if (!has_data(spec)) return "top left";
    const auto pts = plotted(spec);
    const Frame f = frame_of(spec);
    // The legend box as a fraction of the axes, with a margin of one legend line.
    std::size_t longest = 0, lines = 0;
    for (const PlotSeries& s : spec.series)
        if (!s.points.empty()) longest = std::max(longest, s.title.size()), ++lines;
    const double w = std::min(1.0, static_cast<double>(longest + key_sample_chars) * char_px / (plot_width_px * spec.width_share));
    const double h = std::min(1.0, (static_cast<double>(lines) + 1.0) * key_line_px / plot_height_px);
    struct Corner {
        const char* name;
        double u0, v0;   // the box's lower left corner
    };
    const Corner corners[] = {{"top left", 0.0, 1.0 - h}, {"top right", 1.0 - w, 1.0 - h},
                              {"bottom right", 1.0 - w, 0.0}, {"bottom left", 0.0, 0.0}};
    for (const Corner& c : corners) {
        bool free = true;
        for (std::size_t k = 0; k < pts.size() && free; ++k) {
            const auto& p = pts[k];
            const bool line = draws_line(spec.series[k]);
            for (std::size_t i = 0; i < p.size() && free; ++i) {
                // a line is sampled between its points, so a segment crossing the box counts
                const std::size_t samples = line && i + 1 < p.size() ? 16 : 1;
                for (std::size_t j = 0; j < samples && free; ++j) {
                    const double t = static_cast<double>(j) / static_cast<double>(samples);
                    const double u0 = f.u(p[i].first), v0 = f.v(p[i].second);
                    const double u = samples > 1 ? u0 + t * (f.u(p[i + 1].first) - u0) : u0;
                    const double v = samples > 1 ? v0 + t * (f.v(p[i + 1].second) - v0) : v0;
                    free = !(u >= c.u0 && u <= c.u0 + w && v >= c.v0 && v <= c.v0 + h);
                }
            }
        }
        if (free) return c.name;
    }
    return "below";
}

namespace {

// One plot's commands, from its title to its data (gnuplot_script's body; a panel's in a multiplot).
void plot_commands(std::ostringstream& g, const PlotSpec& spec)
{
    const bool categorical = !spec.x_categories.empty();
    g << "set title " << quoted(spec.note.empty() ? spec.title : spec.title + "\\n" + spec.note) << "\n";
    g << "set xlabel " << quoted(spec.x_label) << "\nset ylabel " << quoted(spec.y_label) << "\n";
    g << "set grid\n";
    const std::string key = legend_position(spec);
    if (key == "below") {   // under the x label: gnuplot leaves the legend's rows no room of their own
        std::size_t longest = 0, lines = 0;
        for (const PlotSeries& s : spec.series)
            if (!s.points.empty()) longest = std::max(longest, s.title.size()), ++lines;
        const std::size_t column_px = static_cast<std::size_t>(static_cast<double>(longest + key_sample_chars) * char_px);
        const std::size_t columns = std::max<std::size_t>(1, 860 / std::max<std::size_t>(1, column_px));
        g << "set key below center horizontal box opaque\nset bmargin " << 4 + (lines + columns - 1) / columns << "\n";
    } else {
        g << "set key " << key << " box opaque\n";
    }
    // Log axes: decades labelled 1e7, 1e8 ... (plain numbers between 0.001 and 10000), minor ticks between.
    const auto pts = plotted(spec);
    for (const auto& [on, axis] : {std::pair{spec.log_x, 'x'}, std::pair{spec.log_y, 'y'}}) {
        if (!on) continue;
        double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
        for (const auto& p : pts)
            for (auto [x, y] : p) lo = std::min(lo, axis == 'x' ? x : y), hi = std::max(hi, axis == 'x' ? x : y);
        const bool plain = lo >= 1e-3 && hi <= 1e4;
        g << "set logscale " << axis << " 10\nset m" << axis << "tics 10\n";
        g << "set format " << axis << (plain ? " \"%g\"\n" : " \"%.0te%T\"\n");
    }
    const Frame f = frame_of(spec);
    auto axis_value = [](double a, bool log) { return number(log ? std::pow(10.0, a) : a); };
    if (!categorical) g << "set xrange [" << axis_value(f.x0, f.log_x) << ":" << axis_value(f.x1, f.log_x) << "]\n";
    g << "set yrange [" << axis_value(f.y0, f.log_y) << ":" << axis_value(f.y1, f.log_y) << "]\n";
    if (categorical) {
        g << "set xrange [-0.5:" << number(static_cast<double>(spec.x_categories.size()) - 0.5) << "]\n";
        g << "set xtics (";
        for (std::size_t k = 0; k < spec.x_categories.size(); ++k)
            g << (k ? ", " : "") << quoted(spec.x_categories[k]) << " " << k;
        g << ")\n";
    }
    std::vector<const PlotSeries*> drawn;
    for (const PlotSeries& s : spec.series)
        if (!s.points.empty()) drawn.push_back(&s);
    for (const PlotSeries* s : drawn) {
        if (categorical && draws_line(*s))
            throw std::invalid_argument("figure '" + spec.title + "': series '" + s->title + "' draws '" + s->style +
                                        "' across categories (points or bars only)");
        for (std::size_t k = 0; k < s->points.size(); ++k)
            if ((spec.log_x && !(s->points[k].first * spec.x_scale > 0.0)) ||
                (spec.log_y && !(s->points[k].second * spec.y_scale > 0.0)))
                throw std::invalid_argument("figure '" + spec.title + "': series '" + s->title +
                                            "' has a value <= 0 on a log axis");
    }
    g << "plot ";
    for (std::size_t k = 0; k < drawn.size(); ++k) {
        const PlotSeries& s = *drawn[k];
        g << (k ? ", " : "");
        if (s.y_errors.empty()) g << "'-' using 1:2 with " << s.style << " lw 2";
        else g << "'-' using 1:2:3 with yerrorbars " << s.style << " lw 2";
        g << " title " << quoted(s.title);
    }
    g << "\n";
    for (const PlotSeries* s : drawn) {
        for (std::size_t k = 0; k < s->points.size(); ++k) {
            g << number(s->points[k].first * spec.x_scale) << ' ' << number(s->points[k].second * spec.y_scale);
            if (!s->y_errors.empty()) g << ' ' << number(k < s->y_errors.size() ? s->y_errors[k] * spec.y_scale : 0.0);
            g << '\n';
        }
        g << "e\n";
    }
}

}  // namespace

std::string gnuplot_script(const PlotSpec& spec, const std::filesystem::path& output)
{
    std::ostringstream g;
    g << "set encoding utf8\n";
    if (spec.panels.empty()) {
        g << "set terminal pngcairo size 900,600 font 'sans,11' noenhanced\n";
        g << "set output " << quoted(output.string()) << "\n";
        plot_commands(g, spec);
    } else {   // side by side, each panel about 700 px wide; every setting a panel makes is reset before the next
        g << "set terminal pngcairo size " << 700 * spec.panels.size() << ",640 font 'sans,11' noenhanced\n";
        g << "set output " << quoted(output.string()) << "\n";
        g << "set multiplot layout 1," << spec.panels.size() << " title "
          << quoted(spec.note.empty() ? spec.title : spec.title + "\\n" + spec.note) << "\n";
        for (const PlotSpec& panel : spec.panels) {
            if (!panel.panels.empty()) throw std::invalid_argument("figure '" + spec.title + "': a panel holds panels");
            g << "unset logscale\nset format x '% h'\nset format y '% h'\nset xtics autofreq\nset mxtics default\n"
                 "set mytics default\nset bmargin\n";
            plot_commands(g, panel);
        }
        g << "unset multiplot\n";
    }
    g << "set output\n";
    return g.str();
}

bool plot_lines(const std::filesystem::path& png, const PlotSpec& spec)
{
    if (!has_data(spec)) return false;
    if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
        throw std::runtime_error("cannot draw " + png.string() + ": the gnuplot program is not installed "
                                 "(Debian package gnuplot-nox; .ci/install-deps installs it)");
    const std::filesystem::path partial = partial_path(png);
    const std::string script = gnuplot_script(spec, partial);   // throws before anything is written
    std::filesystem::remove(partial);
    run_files::writing(partial, png);
    {
        Gnuplot gp("gnuplot > /dev/null 2>&1");
        gp << script;
    }   // closing the pipe waits for gnuplot to finish the file
    if (!std::filesystem::exists(partial) || std::filesystem::file_size(partial) == 0) {
        std::error_code ec;
        std::filesystem::remove(partial, ec);   // nothing that looks like a figure is left behind
        run_files::done(partial);
        throw std::runtime_error("gnuplot did not write " + png.string() + " (a plot command it refused?)");
    }
    std::filesystem::rename(partial, png);
    run_files::done(partial);
    return true;
}

namespace {

// Key paths (index "[N]" and material name dropped: "test[1].stress" is "test.stress",
// "materials.aggregate.friction" is "materials.friction") and summary or history quantities.
const std::map<std::string, Quantity>& quantity_table()
{
    static const std::map<std::string, Quantity> table = {
        {"bonds.maxwell_modulus", {"Maxwell modulus E1 of the bonds", "Pa"}},
        {"bonds.maxwell_viscosity", {"Maxwell viscosity eta1 of the bonds", "Pa s"}},
        {"bonds.kelvin_modulus", {"Kelvin modulus E2 of the bonds", "Pa"}},
        {"bonds.kelvin_viscosity", {"Kelvin viscosity eta2 of the bonds", "Pa s"}},
        {"bonds.contact_k_maxwell", {"Maxwell stiffness K_m per bond", "N/m"}},
        {"bonds.contact_c_maxwell", {"Maxwell viscosity C_m per bond", "N s/m"}},
        {"bonds.contact_k_kelvin", {"Kelvin stiffness K_k per bond", "N/m"}},
        {"bonds.contact_c_kelvin", {"Kelvin viscosity C_k per bond", "N s/m"}},
        {"bonds.stiffness_ratio", {"bond stiffness ratio n_b", "-"}},
        {"bonds.radius_multiplier", {"bond radius multiplier lambda", "-"}},
        {"bonds.normal_stiffness", {"bond normal stiffness", "Pa/m"}},
        {"bonds.shear_stiffness", {"bond shear stiffness", "Pa/m"}},
        {"bonds.tensile_strength", {"bond tensile strength", "Pa"}},
        {"bonds.shear_strength", {"bond shear strength", "Pa"}},
        {"bonds.gap_tolerance", {"bond gap tolerance", "m"}},
        {"materials.contact_modulus", {"aggregate contact modulus E_c", "Pa"}},
        {"materials.stiffness_ratio", {"contact stiffness ratio n", "-"}},
        {"materials.friction", {"friction coefficient", "-"}},
        {"materials.density", {"aggregate density", "kg/m^3"}},
        {"specimen.diameter", {"specimen diameter", "m"}},
        {"specimen.height", {"specimen height", "m"}},
        {"specimen.solid_fraction", {"solid fraction", "-"}},
        {"specimen.seating_stress", {"seating stress", "Pa"}},
        {"specimen.clumps.fraction", {"share of two-ball clumps", "-"}},
        {"specimen.clumps.aspect_ratio", {"clump aspect ratio", "-"}},
        {"run.seed", {"packing seed", "-"}},
        {"run.dt_safety", {"time-step safety factor", "-"}},
        {"run.local_damping", {"local damping", "-"}},
        {"test.strain_rate", {"axial strain rate", "1/s"}},
        {"test.target_strain", {"target axial strain", "-"}},
        {"test.stress", {"creep stress", "Pa"}},
        {"test.ramp_time", {"creep ramp time", "s"}},
        {"test.duration", {"creep hold time", "s"}},
        {"youngs_modulus", {"Young's modulus E", "Pa"}},
        {"poisson_ratio", {"Poisson's ratio nu", "-"}},
        {"poisson_ratio_initial", {"Poisson's ratio nu, first 10 % of the peak", "-"}},
        {"poisson_ratio_secant", {"secant Poisson's ratio nu at the peak", "-"}},
        {"peak_stress", {"peak axial stress", "Pa"}},
        {"strain_at_peak", {"axial strain at the peak", "-"}},
        {"strain_at_end", {"axial strain at the end of the hold", "-"}},
        {"strain_at_hold_start", {"axial strain at the start of the hold", "-"}},
        {"broken_tension", {"bonds broken in tension", "-"}},
        {"broken_shear", {"bonds broken in shear", "-"}},
        {"time", {"time", "s"}},
        {"axial_strain", {"axial strain", "-"}},
        {"radial_strain", {"radial strain", "-"}},
        {"axial_stress", {"axial stress", "Pa"}},
        {"bonds_broken", {"broken bonds", "-"}},
        {"bonds_intact", {"intact bonds", "-"}},
    };
    return table;
}

}  // namespace

Quantity quantity_of(const std::string& key, const std::map<std::string, std::string>& units)
{
    std::string k = std::regex_replace(key, std::regex(R"(\[[0-9]+\])"), "");
    k = std::regex_replace(k, std::regex(R"(^materials\.[^.]+\.)"), "materials.");
    const auto& table = quantity_table();
    if (const auto it = table.find(k); it != table.end()) return it->second;
    const auto u = units.find(key);
    return {key, u == units.end() ? "-" : u->second};
}

double readable_scale(const std::string& unit)
{
    if (unit == "Pa") return 1e-6;
    if (unit == "m") return 1e3;
    return 1.0;
}

std::string axis_label(const Quantity& q, double scale)
{
    std::string unit = q.unit;
    if (unit == "Pa" && scale == 1e-6) unit = "MPa";
    else if (unit == "Pa" && scale == 1e-3) unit = "kPa";
    else if (unit == "m" && scale == 1e3) unit = "mm";
    else if (unit == "s" && scale == 1e3) unit = "ms";
    else if (scale != 1.0) unit = unit + " x " + number(1.0 / scale);
    return q.name + " [" + unit + "]";
}

std::string time_scaling_note(double time_scale)
{
    if (time_scale == 1.0) return "";
    const std::string k = number(1.0 / time_scale);
    return "time-scaled by " + number(time_scale) + ": laboratory time = simulated time × " + k +
           ", laboratory rate = simulated rate / " + k;
}

}  // namespace adem
