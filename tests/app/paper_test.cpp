// The pure parts of `asphalt-dem paper` (drivers/paper.hpp): history overlays built from lab
// history CSVs written here from closed forms, and the figure list.
#include "drivers/paper.hpp"
#include "support/cli.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>

namespace adem {
namespace {

namespace fs = std::filesystem;

// A lab history CSV (drivers/lab_run.hpp columns, with units) of a linear elastic ramp
// loading to `peak` and back: stress = E * strain, time = strain / rate, `broken`
// bonds growing linearly with time.
void write_ramp(const fs::path& csv, double E, double rate, double peak, int n)
{
    std::ofstream out(csv);
    out.precision(17);
    out << "time [s],axial_strain [-],radial_strain [-],axial_stress [Pa],stress_top [Pa],stress_bottom [Pa],"
           "target_stress [Pa],kinetic_energy [J],work_in [J],bonds_intact [-],bonds_broken [-],phase [-]\n";
    for (int k = 0; k <= 2 * n; ++k) {
        const double strain = k <= n ? peak * k / n : peak * (2 * n - k) / n;
        const double t = peak * k / n / rate;
        out << t << ',' << strain << ",0," << E * strain << ",0,0,0,0,0,100," << k << ',' << (k <= n ? 0 : 1) << '\n';
    }
}

TEST(PaperFigures, StressStrainOverlayHasOneLinearCurvePerRate)
{
    const fs::path dir = test::scratch_dir("paper_overlay");
    const double E[2] = {2.0e8, 3.0e8}, rate[2] = {0.1, 1.0};
    const double peak = 0.002;
    const int n = 10;
    std::vector<CurveSource> sources;
    for (int i = 0; i < 2; ++i) {
        const fs::path csv = dir / ("run_" + std::to_string(i) + "_uniaxial.csv");
        write_ramp(csv, E[i], rate[i], peak, n);
        sources.push_back({std::to_string(i) + " /s", csv});
    }
    const PlotSpec p = stress_strain_overlay(sources);
    ASSERT_EQ(p.series.size(), 2u);
    EXPECT_EQ(p.series[0].title, "0 /s");
    EXPECT_EQ(p.series[1].title, "1 /s");
    EXPECT_DOUBLE_EQ(p.y_scale, 1e-6);   // Pa -> MPa
    for (int i = 0; i < 2; ++i) {
        ASSERT_EQ(p.series[i].points.size(), static_cast<std::size_t>(2 * n + 1));
        // loading then unloading: strain peaks at row n; stress = E strain (closed form written above),
        // read back from 17-digit text: relative error <= 1e-15, 1e-12 leaves room
        EXPECT_NEAR(p.series[i].points[n].first, peak, 1e-12 * peak);
        EXPECT_NEAR(p.series[i].points[2 * n].first, 0.0, 1e-12 * peak);
        for (const auto& [x, y] : p.series[i].points) EXPECT_NEAR(y, E[i] * x, 1e-12 * E[i] * peak);
    }
    // breakage against strain: the unloading branch comes back at the same strains with more breakages
    const PlotSpec b = breakage_overlay(sources);
    ASSERT_EQ(b.series.size(), 2u);
    EXPECT_EQ(b.series[0].title, "0 /s (20 broken)");   // 2n rows after the first, one breakage each
    EXPECT_DOUBLE_EQ(b.series[0].points[n + 3].second, n + 3.0);
    EXPECT_NEAR(b.series[0].points[n + 3].first, peak * (n - 3) / n, 1e-12 * peak);
    // creep overlay: time [ms] on x; time = strain / rate on the loading branch
    const PlotSpec c = creep_overlay(sources);
    EXPECT_DOUBLE_EQ(c.x_scale, 1e3);
    for (int k = 1; k <= n; ++k)
        EXPECT_NEAR(c.series[1].points[k].first, c.series[1].points[k].second / rate[1], 1e-12 * peak / rate[1]);
    fs::remove_all(dir);
}

TEST(PaperFigures, MissingColumnIsAnError)
{
    const fs::path dir = test::scratch_dir("paper_missing");
    const fs::path csv = dir / "bad.csv";
    {
        std::ofstream out(csv);
        out << "time [s],axial_strain [-]\n0,0\n1,0.5\n";
    }
    EXPECT_EQ(read_history_csv(csv).rows.size(), 2u);
    EXPECT_THROW(stress_strain_overlay({{"x", csv}}), std::runtime_error);
    fs::remove_all(dir);
}

TEST(PaperFigures, FigureListNamesTheModulusFirstAndTheStudysPoint)
{
    EXPECT_EQ(paper_study_figures("friction"), (std::vector<std::string>{"uniaxial_youngs_modulus"}));
    EXPECT_EQ(paper_study_figures("stiffness_ratio"),
              (std::vector<std::string>{"uniaxial_youngs_modulus", "uniaxial_poisson_ratio"}));
    EXPECT_EQ(paper_study_figures("bond_strength"),
              (std::vector<std::string>{"uniaxial_youngs_modulus", "uniaxial_peak_stress"}));
    EXPECT_EQ(paper_study_figures("radius_multiplier"),
              (std::vector<std::string>{"uniaxial_youngs_modulus", "uniaxial_peak_stress"}));
    EXPECT_EQ(paper_study_figures("creep_stress"),
              (std::vector<std::string>{"uniaxial_youngs_modulus", "creep_strain_at_end"}));
}

TEST(PaperFigures, FiguresMdListsEveryFigure)
{
    const fs::path dir = test::scratch_dir("paper_md");
    const std::vector<PaperFigure> f{{"study_a.png", "E against a", "study a"}, {"creep_curves.png", "creep", "study c"}};
    write_figures_md(dir / "figures.md", f, true);
    std::ifstream in(dir / "figures.md");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("| study_a.png | E against a | study a |"), std::string::npos);
    EXPECT_NE(text.find("| creep_curves.png | creep | study c |"), std::string::npos);
    EXPECT_FALSE(fs::exists(dir / "figures.md.partial"));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace adem
