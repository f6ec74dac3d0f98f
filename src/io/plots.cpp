// io/plots.cpp -- see plots.hpp.
#include "io/plots.hpp"

#include "io/output_files.hpp"

#include <gnuplot-iostream.h>

#include <cstdlib>
#include <stdexcept>

namespace adem {

namespace {

std::string quoted(const std::string& s)
{
    std::string out = "\"";
    for (char c : s) out += (c == '"' ? '\'' : c);
    return out + "\"";
}

}  // namespace

void plot_lines(const std::filesystem::path& png, const PlotSpec& spec)
{
    if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
        throw std::runtime_error("cannot draw " + png.string() + ": the gnuplot program is not installed "
                                 "(Debian package gnuplot-nox; .ci/install-deps installs it)");
    const std::filesystem::path partial = partial_path(png);
    std::filesystem::remove(partial);
    run_files::writing(partial, png);
    {
        Gnuplot gp("gnuplot > /dev/null 2>&1");
        gp << "set terminal pngcairo size 900,600 font 'sans,11' noenhanced\n";
        gp << "set output " << quoted(partial.string()) << "\n";
        gp << "set title " << quoted(spec.title) << "\n";
        gp << "set xlabel " << quoted(spec.x_label) << "\nset ylabel " << quoted(spec.y_label) << "\n";
        gp << "set grid\nset key " << spec.key << "\n";
        if (spec.log_x) gp << "set logscale x\n";
        if (spec.log_y) gp << "set logscale y\n";
        gp << "plot ";
        for (std::size_t k = 0; k < spec.series.size(); ++k)
            gp << (k ? ", " : "") << "'-' using 1:2 with " << spec.series[k].style << " lw 2 title "
               << quoted(spec.series[k].title);
        gp << "\n";
        for (const PlotSeries& s : spec.series) {
            std::vector<std::pair<double, double>> scaled;
            scaled.reserve(s.points.size());
            for (auto [x, y] : s.points) scaled.emplace_back(x * spec.x_scale, y * spec.y_scale);
            if (scaled.empty()) scaled.emplace_back(0.0, 0.0);   // gnuplot needs a point per block
            gp.send1d(scaled);
        }
        gp << "set output\n";
    }   // closing the pipe waits for gnuplot to finish the file
    if (!std::filesystem::exists(partial) || std::filesystem::file_size(partial) == 0) {
        std::error_code ec;
        std::filesystem::remove(partial, ec);   // nothing that looks like a figure is left behind
        run_files::done(partial);
        throw std::runtime_error("gnuplot did not write " + png.string() + " (a plot command it refused?)");
    }
    std::filesystem::rename(partial, png);
    run_files::done(partial);
}

}  // namespace adem
