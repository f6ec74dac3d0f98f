// Laboratory curves: units named in a CSV header converted to SI, every
// bad input reported with file, line, column, value and what is allowed, the alignment of
// a simulated curve with a measured one (numbers derived by hand), and the Burger's
// complex-modulus fit recovering the constants of closed-form data (theory.md §5).
#include "io/lab_tables.hpp"
#include "lab/lab_curves.hpp"
#include "core/check.hpp"
#include "oracles/burgers_closed_form.hpp"

#include "support/cli.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <unistd.h>

namespace adem {
namespace {

namespace fs = std::filesystem;
constexpr double pi = std::numbers::pi;

fs::path scratch()
{
    static const fs::path dir = test::scratch_dir("lab_curves");   // removed when every test passed
    return dir;
}

fs::path write_file(const std::string& name, const std::string& text)
{
    const fs::path p = scratch() / name;
    std::ofstream(p) << text;
    return p;
}

// The InputError message of reading `text` as `kind` (empty when it reads).
std::string error_of(const std::string& name, const std::string& text, CurveKind kind = CurveKind::stress_strain)
{
    const fs::path p = write_file(name, text);
    try {
        read_lab_curve(p, kind);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

std::string dynamic_error_of(const std::string& name, const std::string& text)
{
    const fs::path p = write_file(name, text);
    try {
        read_dynamic_modulus(p);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// ---- units ----

TEST(InputLabUnits, FactorsToSi)
{
    // Definitions of the units (SI brochure): exact up to one rounding of the factor.
    const std::vector<std::pair<std::string, double>> rows = {
        {"Pa", 1.0},    {"kPa", 1e3}, {"MPa", 1e6},  {"GPa", 1e9},         {"s", 1.0},        {"ms", 1e-3},
        {"min", 60.0},  {"h", 3600.0}, {"-", 1.0},   {"%", 1e-2},          {"microstrain", 1e-6},
        {"Hz", 2 * pi}, {"rad/s", 1.0}, {"deg", pi / 180}, {"rad", 1.0}};
    for (const auto& [name, factor] : rows) {
        UnitInfo u;
        ASSERT_TRUE(find_unit(name, u)) << name;
        EXPECT_DOUBLE_EQ(u.factor, factor) << name;
        EXPECT_EQ(u.offset, 0.0) << name;
    }
    UnitInfo k;
    ASSERT_TRUE(find_unit("K", k));
    EXPECT_DOUBLE_EQ(k.factor * 293.15 + k.offset, 20.0);   // kept in C: T[C] = T[K] - 273.15
    UnitInfo none;
    EXPECT_FALSE(find_unit("psi", none));
    EXPECT_FALSE(find_unit("mpa", none));   // case matters: mPa would be milli-pascal
}

TEST(InputLabUnits, FileValuesInSi)
{
    const fs::path p = write_file("units.csv",
                                  "# source: hand-written for the test\n"
                                  "strain [%],stress [MPa],time [min]\n"
                                  "0.1,0.5,1\n"
                                  "0.2,1.5,2\n");
    const LabCurve c = read_lab_curve(p, CurveKind::stress_strain);
    ASSERT_EQ(c.x.size(), 2u);
    EXPECT_DOUBLE_EQ(c.x[0], 1e-3);   // 0.1 % = 1e-3
    EXPECT_DOUBLE_EQ(c.y[1], 1.5e6);  // 1.5 MPa
    EXPECT_EQ(c.x_unit, "-");
    EXPECT_EQ(c.y_unit, "Pa");
    EXPECT_EQ(c.source, "hand-written for the test");
    const LabCurve t = read_lab_curve(p, CurveKind::strain_time);
    EXPECT_DOUBLE_EQ(t.x[1], 120.0);  // 2 min
    EXPECT_DOUBLE_EQ(t.y[1], 2e-3);
}

TEST(InputLabUnits, SuffixHeadersOfTheDsrFile)
{
    // The header style of ../shared/data/binder_frequency_sweep_lane1_rep1.csv; its
    // provenance is prose, so the caller names the source.
    const std::string text = "# a sweep\n"
                             "temperature_C,angular_frequency_rad_per_s,G_star_abs_Pa,phase_angle_deg\n"
                             "10,0.1,5e6,45\n10,1,1e7,40\n22,0.1,1e5,60\n22,1,1e6,55\n";
    const fs::path p = write_file("suffix.csv", text);
    EXPECT_THROW(read_dynamic_modulus(p), InputError);   // no "# source:" and none given
    const DynamicModulusData d = read_dynamic_modulus(p, {.source = "the README"});
    EXPECT_EQ(d.kind, ModulusKind::shear);
    ASSERT_EQ(d.sweeps.size(), 2u);
    EXPECT_EQ(d.sweeps[1].temperature, 22.0);
    EXPECT_DOUBLE_EQ(d.sweeps[0].phase[1], 40.0 * pi / 180.0);
    EXPECT_DOUBLE_EQ(d.sweeps[1].modulus[1], 1e6);
    EXPECT_EQ(d.source, "the README");
}

TEST(InputLabUnits, HertzIsAngularFrequency)
{
    const fs::path p = write_file("hz.csv", "# source: test\nf [Hz],|E*| [GPa],delta [rad]\n1,2,0.1\n10,3,0.2\n");
    const DynamicModulusData d = read_dynamic_modulus(p);
    EXPECT_EQ(d.kind, ModulusKind::uniaxial);
    EXPECT_DOUBLE_EQ(d.sweeps[0].omega[1], 20.0 * pi);   // omega = 2 pi f
    EXPECT_DOUBLE_EQ(d.sweeps[0].modulus[0], 2e9);
    EXPECT_TRUE(std::isnan(d.sweeps[0].temperature));   // no temperature column
}

// ---- every bad input names file, line, column, value, and what is allowed ----

TEST(InputLabCurve, NonNumericValue)
{
    const std::string e = error_of("nonnum.csv", "# source: t\nstrain [-],stress [Pa]\n0,0\n1e-3,abc\n2e-3,3\n");
    EXPECT_NE(e.find("nonnum.csv"), std::string::npos) << e;
    EXPECT_NE(e.find("line 4, column 2 (stress [Pa])"), std::string::npos) << e;
    EXPECT_NE(e.find("\"abc\""), std::string::npos) << e;
    EXPECT_NE(e.find("a finite number"), std::string::npos) << e;
    EXPECT_NE(error_of("nan.csv", "# source: t\nstrain [-],stress [Pa]\n0,nan\n1,2\n").find("line 3, column 2"),
              std::string::npos);
    EXPECT_NE(error_of("trail.csv", "# source: t\nstrain [-],stress [Pa]\n0,1x\n1,2\n").find("\"1x\""),
              std::string::npos);
}

TEST(InputLabCurve, UnknownUnit)
{
    const std::string e = error_of("unit.csv", "# source: t\nstrain [-],stress [psi]\n0,0\n1,1\n");
    EXPECT_NE(e.find("unit.csv: line 2, column 2 (stress [psi]) = \"psi\": unknown unit; known: Pa, kPa, MPa"),
              std::string::npos)
        << e;
}

TEST(InputLabCurve, MissingUnit)
{
    const std::string e = error_of("nounit.csv", "# source: t\nstrain,stress [Pa]\n0,0\n1,1\n");
    EXPECT_NE(e.find("line 2, column 1 = \"strain\": a header cell \"name [unit]\""), std::string::npos) << e;
}

TEST(InputLabCurve, MissingProvenance)
{
    const std::string e = error_of("nosource.csv", "# measured somewhere\nstrain [-],stress [Pa]\n0,0\n1,1\n");
    EXPECT_NE(e.find("nosource.csv: # source: = missing"), std::string::npos) << e;
    const std::string empty = error_of("emptysource.csv", "# source:   \nstrain [-],stress [Pa]\n0,0\n1,1\n");
    EXPECT_NE(empty.find("line 1 (# source:)"), std::string::npos) << empty;
}

TEST(InputLabCurve, NonMonotonicX)
{
    const std::string e = error_of("mono.csv", "# source: t\nstrain [-],stress [Pa]\n0,0\n2e-3,1\n1e-3,2\n");
    EXPECT_NE(e.find("line 5, column 1 (strain [-]) = 0.001: strain must increase strictly; the previous row "
                     "(line 4) has 0.002 [-]"),
              std::string::npos)
        << e;
    const std::string t = error_of("mono_t.csv", "# source: t\ntime [s],strain [-]\n0,0\n1,1\n1,2\n",
                                   CurveKind::strain_time);
    EXPECT_NE(t.find("line 5, column 1 (time [s]) = 1: time must increase strictly"), std::string::npos) << t;
    const std::string f = dynamic_error_of(
        "mono_f.csv", "# source: t\nT [C],w [rad/s],G* [Pa],d [deg]\n10,1,1,40\n10,2,2,30\n20,1,1,40\n20,0.5,2,30\n");
    EXPECT_NE(f.find("line 6, column 2 (w [rad/s]) = 0.5: frequency must increase strictly within one temperature"),
              std::string::npos)
        << f;
}

TEST(InputLabCurve, FewerThanTwoPoints)
{
    const std::string e = error_of("one.csv", "# source: t\nstrain [-],stress [Pa]\n0,0\n");
    EXPECT_NE(e.find("one.csv: rows = 1: at least 2 data rows"), std::string::npos) << e;
    const std::string f = dynamic_error_of("one_t.csv", "# source: t\nT [C],w [rad/s],G* [Pa],d [deg]\n10,1,1,40\n"
                                                        "10,2,2,30\n20,1,1,40\n");
    EXPECT_NE(f.find("line 5, column 1 (T [C]) = 20: at least 2 points per temperature"), std::string::npos) << f;
}

TEST(InputLabCurve, WrongFieldCountAndMissingColumn)
{
    const std::string e = error_of("fields.csv", "# source: t\nstrain [-],stress [Pa]\n0,0\n1,1,1\n2,2\n");
    EXPECT_NE(e.find("line 4 = 3 fields: every row has the header's 2 fields"), std::string::npos) << e;
    const std::string c = error_of("column.csv", "# source: t\ntime [s],stress [Pa]\n0,0\n1,1\n");
    EXPECT_NE(c.find("a stress-strain curve needs a strain column (units -, %, microstrain)"), std::string::npos) << c;
    const std::string g = dynamic_error_of("nomod.csv", "# source: t\nw [rad/s],G1 [Pa],d [deg]\n1,1,40\n2,2,30\n");
    EXPECT_NE(g.find("a dynamic modulus column"), std::string::npos) << g;
}

TEST(InputLabCurve, AllProblemsAtOnce)
{
    const std::string e = error_of("many.csv", "strain [-],stress [Pa]\n0,x\ny,1\n");
    // two values and the source: three lines, one problem each
    EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 2) << e;
}

// ---- alignment ----

LabCurve curve(std::vector<double> x, std::vector<double> y)
{
    LabCurve c;
    c.x_name = "strain", c.x_unit = "-", c.y_name = "stress", c.y_unit = "Pa";
    c.x = std::move(x);
    c.y = std::move(y);
    return c;
}

TEST(LabAlignment, NumbersByHand)
{
    // Measured (0,0) (1,2) (2,4) (3,2); simulated (0.5,1) (1.5,3) (2.5,5) (3.5,3).
    // Common range [0.5, 3]: measured x = 1, 2, 3; the simulated line gives 2, 4, 4 there,
    // differences 0, 0, 2: RMSE = sqrt(4/3). Peaks: measured 4 at x = 2; simulated 5 at 2.5.
    const CurveAlignment a = align_curves(curve({0, 1, 2, 3}, {0, 2, 4, 2}), curve({0.5, 1.5, 2.5, 3.5}, {1, 3, 5, 3}));
    EXPECT_EQ(a.x_begin, 0.5);
    EXPECT_EQ(a.x_end, 3.0);
    EXPECT_EQ(a.points, 3u);
    EXPECT_NEAR(a.rmse, std::sqrt(4.0 / 3.0), 1e-15);           // round-off of three sums
    EXPECT_NEAR(a.rmse_relative, std::sqrt(4.0 / 3.0) / 4.0, 1e-15);
    EXPECT_EQ(a.measured_peak, 4.0);
    EXPECT_EQ(a.simulated_peak, 5.0);
    EXPECT_EQ(a.peak_error, 1.0);
    EXPECT_EQ(a.peak_error_relative, 0.25);
    EXPECT_EQ(a.x_at_peak_error, 0.5);
    EXPECT_NEAR(a.y_simulated[2], 4.0, 1e-15);                 // (2.5,5)-(3.5,3) at x = 3
}

TEST(LabAlignment, SteffenIsExactOnALine)
{
    // A monotone cubic (Steffen) reproduces linear data exactly: y = 3 x + 1.
    const CurveAlignment a = align_curves(curve({0.25, 0.75, 1.5}, {1.75, 3.25, 5.5}),
                                          curve({0, 0.5, 1, 2}, {1, 2.5, 4, 7}), Interpolation::steffen);
    EXPECT_LT(a.rmse, 1e-15);   // round-off only
}

TEST(LabAlignment, RejectsDisjointRangesAndBadCurves)
{
    EXPECT_THROW(align_curves(curve({0, 1}, {0, 1}), curve({2, 3}, {0, 1})), std::invalid_argument);
    EXPECT_THROW(align_curves(curve({0, 1, 2}, {0, 1, 2}), curve({1.5, 3}, {0, 1})), std::invalid_argument);  // 1 point
    EXPECT_THROW(align_curves(curve({0, 0}, {0, 1}), curve({0, 1}, {0, 1})), std::invalid_argument);
    EXPECT_THROW(align_curves(curve({0}, {0}), curve({0, 1}, {0, 1})), std::invalid_argument);
}

// ---- the Burger's dynamic modulus and its fit ----

oracle::BurgersConstants as_oracle(const BurgersModuli& b)
{
    return {b.modulus_maxwell, b.viscosity_maxwell, b.modulus_kelvin, b.viscosity_kelvin};
}

TEST(BurgersDynamicModulus, AgreesWithTheOracle)
{
    // theory.md §5: the same series compliance, written twice (src/lab and verification/oracles).
    const BurgersModuli b{1e7, 1e6, 3e6, 3e6};
    for (double w : {1e-3, 0.1, 1.0, 10.0, 1e4}) {
        const std::complex<double> g = burgers_complex_modulus(b, w);
        const oracle::ComplexModulus o = oracle::complex_modulus(as_oracle(b), w);
        EXPECT_NEAR(std::abs(g), o.magnitude, 1e-14 * o.magnitude) << w;   // a few ulps
        EXPECT_NEAR(std::arg(g), o.phase, 1e-14) << w;
    }
    // Limits: viscous G* -> i omega eta_m, elastic -> G_m (theory.md §5 complex modulus).
    EXPECT_NEAR(std::arg(burgers_complex_modulus(b, 1e-9)), pi / 2, 1e-6);
    EXPECT_NEAR(std::abs(burgers_complex_modulus(b, 1e12)), 1e7, 1e-4 * 1e7);
}

DynamicModulusSweep closed_form_sweep(const BurgersModuli& b)
{
    DynamicModulusSweep s;
    for (int k = 0; k <= 30; ++k) {
        const double w = 0.1 * std::pow(10.0, k / 10.0);   // 0.1 .. 100 rad/s, the DSR window
        const oracle::ComplexModulus o = oracle::complex_modulus(as_oracle(b), w);
        s.omega.push_back(w);
        s.modulus.push_back(o.magnitude);
        s.phase.push_back(o.phase);
    }
    return s;
}

TEST(BurgersDynamicModulus, FitRecoversClosedFormConstants)
{
    // tau_m = 0.1 s, tau_k = 1 s: both inside 1/omega over 0.1..100 rad/s, so all four are
    // identifiable; exact data: the optimum has zero misfit and the constants to ~1e-6.
    for (const BurgersModuli b : {BurgersModuli{1e7, 1e6, 3e6, 3e6}, BurgersModuli{2e5, 5e4, 1e6, 2e4}}) {
        const BurgersSweepFit f = fit_burgers_dynamic_modulus(closed_form_sweep(b));
        EXPECT_NEAR(f.moduli.modulus_maxwell / b.modulus_maxwell, 1.0, 1e-6);
        EXPECT_NEAR(f.moduli.viscosity_maxwell / b.viscosity_maxwell, 1.0, 1e-6);
        EXPECT_NEAR(f.moduli.modulus_kelvin / b.modulus_kelvin, 1.0, 1e-6);
        EXPECT_NEAR(f.moduli.viscosity_kelvin / b.viscosity_kelvin, 1.0, 1e-6);
        EXPECT_LT(f.rms_log10_modulus, 1e-9);
        EXPECT_LT(f.rms_phase_deg, 1e-7);
        EXPECT_TRUE(burgers_fit_adequate(f));
        EXPECT_GE(f.starts_at_best, 2);
    }
}

TEST(BurgersDynamicModulus, MisfitOfAKnownOffset)
{
    // Data = closed form with |G*| x 10^0.01 and delta + 1 deg at every point. The modulus
    // offset alone is fitted exactly (G* is homogeneous of degree 1 in the four constants),
    // the phase offset is not; the RMS misfits cannot exceed the offsets applied, and the
    // fit is adequate by the 10 % / 5 deg criterion.
    const BurgersModuli b{1e7, 1e6, 3e6, 3e6};
    DynamicModulusSweep s = closed_form_sweep(b);
    for (std::size_t k = 0; k < s.omega.size(); ++k) {
        s.modulus[k] *= std::pow(10.0, 0.01);
        s.phase[k] += pi / 180.0;
    }
    const BurgersSweepFit f = fit_burgers_dynamic_modulus(s);
    EXPECT_LE(f.rms_phase_deg, 1.0);
    EXPECT_GT(f.rms_phase_deg, 0.01);   // a uniform phase shift is not a Burger's material
    EXPECT_LE(f.rms_log10_modulus, 0.01 + 1e-3);
    EXPECT_TRUE(burgers_fit_adequate(f));
    BurgersSweepFit bad = f;
    bad.rms_phase_deg = 5.01;
    EXPECT_FALSE(burgers_fit_adequate(bad));
    bad = f;
    bad.rms_modulus_percent = 10.01;
    EXPECT_FALSE(burgers_fit_adequate(bad));
}

TEST(BurgersDynamicModulus, RejectsSweepsItCannotFit)
{
    DynamicModulusSweep s = closed_form_sweep({1e7, 1e6, 3e6, 3e6});
    DynamicModulusSweep three = s;
    three.omega.resize(3), three.modulus.resize(3), three.phase.resize(3);
    EXPECT_THROW(fit_burgers_dynamic_modulus(three), std::invalid_argument);
    s.phase[4] = pi / 2;   // a Burger's phase is below 90 deg
    EXPECT_THROW(fit_burgers_dynamic_modulus(s), std::invalid_argument);
}

TEST(BurgersDynamicModulus, ShearToUniaxial)
{
    // E = 2 G (1 + nu) for every constant (theory.md §9: proportional operators).
    const BurgersModuli e = uniaxial_from_shear({1.0, 2.0, 3.0, 4.0}, 0.5);
    EXPECT_DOUBLE_EQ(e.modulus_maxwell, 3.0);
    EXPECT_DOUBLE_EQ(e.viscosity_kelvin, 12.0);
    EXPECT_DOUBLE_EQ(uniaxial_from_shear({1.0, 1.0, 1.0, 1.0}, 0.25).modulus_kelvin, 2.5);
    EXPECT_THROW(uniaxial_from_shear({1, 1, 1, 1}, 0.6), std::invalid_argument);
}

TEST(InputLabCurve, WrittenFileReadsBackBitwise)
{
    const fs::path p = scratch() / "roundtrip.csv";
    const std::vector<double> x = {0.0, 1.0 / 3.0, 2.0 / 3.0}, y = {std::sqrt(2.0), pi, 1e-300};
    write_lab_csv(p, "generated for the test (not measured data)", {"time [s]", "stress [Pa]"}, {x, y});
    const LabCurve c = read_lab_curve(p, CurveKind::stress_time);
    EXPECT_EQ(c.x, x);   // %.17g reads back to the same double
    EXPECT_EQ(c.y, y);
    EXPECT_EQ(c.source, "generated for the test (not measured data)");
}

}  // namespace
}  // namespace adem
