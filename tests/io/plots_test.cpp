// io/plots_test.cpp -- what a figure says before gnuplot draws it: axis names with units,
// log axes, seed scatter as error bars, categories without lines, the time scaling, a
// legend clear of the data, and no file for a figure without a point.
#include "drivers/lab_figures.hpp"
#include "io/plots.hpp"
#include "io/scene.hpp"
#include "io/study_file.hpp"
#include "support/cli.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace adem {
namespace {

Study shipped_study(const std::string& name)
{
    return read_study(test::source_path("paper/studies/" + name + ".toml").string(), true);
}

// A study table: for each variant, `quantity` = base(value) + the seed (so seeds scatter).
std::vector<StudyRow> rows_for(const Study& st, const std::string& test, const std::string& quantity,
                               const std::string& unit, const std::vector<std::uint64_t>& seeds)
{
    std::vector<StudyRow> rows;
    for (const StudyVariant& v : st.variants)
        for (std::uint64_t seed : seeds)
            rows.push_back({v.value_text, v.value_number, seed, test, quantity,
                            1e8 * static_cast<double>(v.value_index + 1) + 1e6 * static_cast<double>(seed), unit, "ok", ""});
    return rows;
}

TEST(Plots, AxesNameTheQuantityAndUnitNotTheKeyPath)
{
    const Study st = shipped_study("burgers_kelvin_modulus");
    const auto figures = study_figures(st, rows_for(st, "uniaxial", "youngs_modulus", "Pa", {1}));
    ASSERT_EQ(figures.size(), 1u);
    EXPECT_EQ(figures[0].spec.x_label, "Kelvin modulus E2 of the bonds [Pa]");
    EXPECT_EQ(figures[0].spec.y_label, "Young's modulus E [MPa]");
    EXPECT_EQ(figures[0].spec.title.find("youngs_modulus"), std::string::npos) << figures[0].spec.title;
    // two keys set together, in metres, on a linear axis in mm
    const Study size = shipped_study("particle_count");
    const auto f = study_figures(size, rows_for(size, "uniaxial", "poisson_ratio", "-", {1}));
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].spec.x_label, "specimen diameter = specimen height [mm]");
    EXPECT_EQ(f[0].spec.y_label, "Poisson's ratio nu [-]");
    EXPECT_EQ(axis_label(quantity_of("test[1].stress"), 1e-3), "creep stress [kPa]");
    EXPECT_EQ(axis_label(quantity_of("materials.aggregate.friction")), "friction coefficient [-]");
}

TEST(Plots, ValuesSpanningDecadesAreALogAxisLabelledByDecade)
{
    const Study st = shipped_study("burgers_maxwell_viscosity");   // 1e7 to 1.6e8 Pa s
    const auto figures = study_figures(st, rows_for(st, "uniaxial", "youngs_modulus", "Pa", {1}));
    ASSERT_EQ(figures.size(), 1u);
    const PlotSpec& p = figures[0].spec;
    EXPECT_TRUE(p.log_x);
    EXPECT_EQ(p.x_scale, 1.0);   // plotted in Pa s: ticks 1e7, 1e8, not log10 values
    EXPECT_EQ(p.x_label, "Maxwell viscosity eta1 of the bonds [Pa s]");
    const std::string g = gnuplot_script(p, "out.png");
    EXPECT_NE(g.find("set logscale x 10\n"), std::string::npos) << g;
    EXPECT_NE(g.find("set format x \"%.0te%T\"\n"), std::string::npos) << g;   // "1e7", "1e8"
    EXPECT_NE(g.find("\n1e+07 "), std::string::npos) << g;                      // the data, not its log
    // a linear study stays linear
    const Study lin = shipped_study("friction");
    EXPECT_FALSE(study_figures(lin, rows_for(lin, "uniaxial", "youngs_modulus", "Pa", {1}))[0].spec.log_x);
}

TEST(Plots, SeedScatterIsMeanWithStandardDeviationAndN)
{
    const Study st = shipped_study("friction");
    const auto figures = study_figures(st, rows_for(st, "uniaxial", "youngs_modulus", "Pa", {1, 2, 3}));
    ASSERT_EQ(figures.size(), 1u);
    const PlotSpec& p = figures[0].spec;
    ASSERT_EQ(p.series.size(), 1u);   // no series per seed, no line through the seeds
    const PlotSeries& s = p.series[0];
    EXPECT_NE(s.title.find("n = 3"), std::string::npos) << s.title;
    ASSERT_EQ(s.points.size(), st.variants.size());
    ASSERT_EQ(s.y_errors.size(), s.points.size());
    // values base + 1e6 seed over seeds 1, 2, 3: mean base + 2e6, sample s.d. 1e6 (exact in binary to 1e-9 relative)
    EXPECT_NEAR(s.points[0].second, 1e8 + 2e6, 1e-9 * 1e8);
    EXPECT_NEAR(s.y_errors[0], 1e6, 1e-9 * 1e6);
    const std::string g = gnuplot_script(p, "out.png");
    EXPECT_NE(g.find("using 1:2:3 with yerrorbars"), std::string::npos) << g;
    EXPECT_EQ(g.find("with lines"), std::string::npos) << g;
    EXPECT_EQ(g.find("linespoints"), std::string::npos) << g;
    // one seed: points, and the legend says there is no scatter to show
    const auto one = study_figures(st, rows_for(st, "uniaxial", "youngs_modulus", "Pa", {1}));
    EXPECT_NE(one[0].spec.series[0].title.find("n = 1"), std::string::npos);
}

TEST(Plots, CategoricalValuesArePointsWithNamedTicksNoLine)
{
    const Study st = shipped_study("bond_strength");   // constant, weibull (quick)
    const auto figures = study_figures(st, rows_for(st, "uniaxial", "peak_stress", "Pa", {1, 2}));
    ASSERT_EQ(figures.size(), 1u);
    const PlotSpec& p = figures[0].spec;
    ASSERT_EQ(p.x_categories, (std::vector<std::string>{"constant", "weibull"}));
    EXPECT_EQ(p.x_label, "bond tensile strength = bond shear strength");
    const std::string g = gnuplot_script(p, "out.png");
    EXPECT_NE(g.find("set xtics (\"constant\" 0, \"weibull\" 1)"), std::string::npos) << g;
    EXPECT_EQ(g.find("lines"), std::string::npos) << g;
    PlotSpec lines = p;
    lines.series[0].y_errors.clear();
    lines.series[0].style = "linespoints";
    EXPECT_THROW(gnuplot_script(lines, "out.png"), std::invalid_argument);
}

TEST(Plots, TimeScaledRunsSayHowOnEveryFigure)
{
    const Scene s = read_scene(test::source_path("paper/scenes/dense_graded.toml").string());
    EXPECT_EQ(s.time_scale, 1e-2);
    for (const LabTest& t : s.tests) {
        const PlotSpec p = lab_test_figure(s, t, {LabRecord{}});
        EXPECT_NE(p.note.find("laboratory time = simulated time × 100"), std::string::npos) << p.note;
        EXPECT_NE(gnuplot_script(p, "out.png").find(p.note), std::string::npos);
    }
    const Study st = shipped_study("loading_speed");
    const auto figures = study_figures(st, rows_for(st, "uniaxial", "youngs_modulus", "Pa", {1}));
    EXPECT_NE(figures.at(0).spec.note.find("× 100"), std::string::npos);
    EXPECT_EQ(time_scaling_note(1.0), "");   // an unscaled run says nothing
    EXPECT_THROW(parse_scene("[scene]\nname = \"a\"\ntime_scale = 0.0\n[run]\nsteps = 1\ndt = 1e-6\n", "x.toml"),
                 InputError);
}

TEST(Plots, LegendGoesWhereTheDataAreNot)
{
    PlotSpec p;
    p.series.push_back({"rising line", {{0.0, 0.0}, {1.0, 1.0}}});
    EXPECT_EQ(legend_position(p), "top left");   // the diagonal leaves the top left free
    p.series[0].points = {{0.0, 1.0}, {1.0, 0.0}};
    EXPECT_EQ(legend_position(p), "top right");  // falling: the top left is taken
    // a line crossing the (ten lines tall) top-left box between two points outside it still counts
    PlotSpec tall = p;
    tall.series[0].points = {{0.0, 0.5}, {0.5, 1.0}, {1.0, 0.0}};
    for (int k = 0; k < 9; ++k) tall.series.push_back({"point", {{1.0, 0.0}}, "points"});
    EXPECT_EQ(legend_position(tall), "top right");
    p.series[0] = {"corners", {{0.0, 0.0}, {0.0, 1.0}, {1.0, 0.0}, {1.0, 1.0}}, "points"};
    EXPECT_EQ(legend_position(p), "below");     // every corner holds data
    EXPECT_NE(gnuplot_script(p, "out.png").find("set key below center horizontal box opaque\nset bmargin 5\n"),
              std::string::npos);   // one legend row under the x label
    // the main job's uniaxial figure, two panels: a radial strain that falls while the stress
    // rises takes the top left of its panel, and each panel's legend goes elsewhere
    const Scene s = read_scene(test::source_path("paper/scenes/dense_graded.toml").string());
    std::vector<LabRecord> rec;
    for (int k = 0; k <= 100; ++k) {
        LabRecord r;
        r.axial_strain = 0.005 * k / 100.0;
        r.radial_strain = 0.02 * (1.0 - k / 100.0);
        r.stress = 1.5e6 * k / 100.0;
        rec.push_back(r);
    }
    const PlotSpec fig = lab_test_figure(s, s.tests.at(0), rec);
    ASSERT_EQ(fig.panels.size(), 2u);
    EXPECT_EQ(legend_position(fig.panels[0]), "top left");    // the stress rises along the diagonal
    EXPECT_EQ(legend_position(fig.panels[1]), "top right");   // the radial strain falls from the top left
}

// The uniaxial figure (issue 13): the stress and the radial strain on panels of their own, each
// against the axial strain with loading and unloading apart, and E and the three nu of the
// summary (theory.md §11.3) written on them. Records: E = 300 MPa from a seating stress of
// 10 kPa, nu = 0.25 to the peak, then an unloading whose radial strain still grows.
TEST(Plots, UniaxialFigureShowsTheRadialStrainOnItsOwnPanelWithEAndNu)
{
    const Scene s = read_scene(test::source_path("paper/scenes/dense_graded.toml").string());
    std::vector<LabRecord> rec;
    for (int k = 0; k <= 100; ++k) {
        LabRecord r;
        r.axial_strain = 0.005 * k / 100.0;
        r.radial_strain = 0.25 * r.axial_strain;
        r.stress = 1.0e4 + 3.0e8 * r.axial_strain;
        rec.push_back(r);
    }
    for (int k = 1; k <= 40; ++k) {
        LabRecord r = rec.back();
        r.phase = 1;
        r.axial_strain -= 0.0001 * k;
        r.radial_strain += 0.0002 * k;
        r.stress -= 3.0e4 * k;
        rec.push_back(r);
    }
    const PlotSpec fig = lab_test_figure(s, s.tests.at(0), rec);
    ASSERT_EQ(fig.panels.size(), 2u);
    const PlotSpec& stress = fig.panels[0];
    const PlotSpec& radial = fig.panels[1];
    ASSERT_EQ(stress.series.size(), 2u);
    ASSERT_EQ(radial.series.size(), 2u);
    EXPECT_EQ(stress.series[0].points.size(), 101u);   // loading
    EXPECT_EQ(radial.series[1].points.size(), 40u);    // unloading, on the radial panel
    EXPECT_DOUBLE_EQ(radial.series[1].points.back().second, rec.back().radial_strain);
    EXPECT_NE(stress.note.find("E = 300.0 MPa"), std::string::npos) << stress.note;
    EXPECT_NE(radial.note.find("nu = 0.250 (first 10 % of the peak), 0.250 (fit to 40 %), 0.250 (secant at the peak)"),
              std::string::npos)
        << radial.note;
    const std::string g = gnuplot_script(fig, "out.png");
    EXPECT_NE(g.find("set multiplot layout 1,2"), std::string::npos) << g;
    EXPECT_NE(g.find(fig.note), std::string::npos);
    EXPECT_NE(g.find("unset multiplot"), std::string::npos);
}

TEST(Plots, AFigureWithoutAPointIsNotWritten)
{
    const auto dir = test::scratch_dir("plots_empty");
    PlotSpec p;
    p.title = "nothing";
    p.series.push_back({"empty", {}});
    EXPECT_FALSE(plot_lines(dir / "empty.png", p));
    EXPECT_EQ(test::list_files(dir), "");
    // an empty series beside a full one is left out, not drawn as a point at (0, 0)
    p.series.push_back({"full", {{1.0, 2.0}}});
    const std::string g = gnuplot_script(p, "out.png");
    EXPECT_EQ(g.find("\"empty\""), std::string::npos) << g;
    EXPECT_EQ(g.find("\n0 0\n"), std::string::npos) << g;
    ASSERT_TRUE(plot_lines(dir / "full.png", p));
    EXPECT_GT(std::filesystem::file_size(dir / "full.png"), 0u);
}

}  // namespace
}  // namespace adem
