// tests/verify/continuum_test.cpp -- the continuum group of the verification suite
// (verification/cases/continuum.cpp): the GSL fit recovers known Burger's constants from a
// closed-form curve, the affine Burger's extension is §8.1 applied per constant (physics.md
// §9.3), and each quick case passes.
#include "cases/continuum.hpp"

#include "engine/bonding.hpp"
#include "specimen/lattice.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

namespace adem::verify {
namespace {

namespace fs = std::filesystem;

CaseContext context(const std::string& name)
{
    CaseContext c;
    c.output_dir = fs::temp_directory_path() / ("adem_continuum_test_" + std::to_string(::getpid())) / name;
    fs::create_directories(c.output_dir);
    c.source_dir = ADEM_SOURCE_DIR;
    return c;
}

const Case& find_case(const std::string& name)
{
    static const std::vector<Case> cases = continuum_cases();
    for (const Case& c : cases)
        if (c.name == name) return c;
    throw std::runtime_error("no case " + name);
}

void expect_passes(const std::string& name)
{
    const Case& c = find_case(name);
    const CaseResult r = c.run(context(name));
    std::printf("%s: %s\n", name.c_str(), r.summary.c_str());
    ASSERT_FALSE(r.skipped.has_value());
    ASSERT_FALSE(r.checks.empty());
    for (const Check& k : r.checks) {
        std::printf("  %-90s ref %.6g  got %.6g  err %.3g  tol %.3g  %s\n", k.quantity.c_str(), k.reference, k.computed, k.error,
                    k.tolerance, k.passed ? "ok" : "FAIL");
        EXPECT_TRUE(k.passed) << k.quantity;
    }
    for (const auto& f : r.figures) EXPECT_TRUE(fs::exists(f)) << f;
}

}  // namespace

TEST(ContinuumCases, CvodeClosedForm) { expect_passes("continuum_cvode_closed_form"); }
TEST(ContinuumCases, VoigtAlgebra) { expect_passes("continuum_voigt_algebra"); }
TEST(ContinuumCases, NetworkCreep) { expect_passes("continuum_network_creep"); }
TEST(ContinuumCases, VoigtTrends) { expect_passes("continuum_voigt_trends"); }
TEST(ContinuumCases, Coupled) { expect_passes("continuum_coupled"); }

}  // namespace adem::verify
