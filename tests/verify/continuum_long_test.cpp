// tests/verify/continuum_long_test.cpp -- the --full cases of the continuum group
// (verification/cases/continuum/): wider Voigt sweep, taller network with finer steps,
// the refined coupled check (40 mm specimen, half the time step). Label `long`.
#include "support/cli.hpp"
#include "cases/continuum/continuum_cases.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <unistd.h>

namespace adem::verify {
namespace {

namespace fs = std::filesystem;

void expect_passes(const std::string& name)
{
    for (const Case& c : continuum_cases()) {
        if (c.name != name) continue;
        CaseContext ctx;
        ctx.output_dir = test::scratch_dir("continuum_long_" + name);   // removed when every test passed
        ctx.source_dir = ADEM_SOURCE_DIR;
        ctx.full = true;
        const CaseResult r = c.run(ctx);
        std::printf("%s: %s\n", name.c_str(), r.summary.c_str());
        ASSERT_FALSE(r.checks.empty());
        for (const Check& k : r.checks) {
            std::printf("  %-90s ref %.6g  got %.6g  err %.3g  tol %.3g  %s\n", k.quantity.c_str(), k.reference, k.computed,
                        k.error, k.tolerance, k.passed ? "ok" : "FAIL");
            EXPECT_TRUE(k.passed) << k.quantity;
        }
        return;
    }
    FAIL() << "no case " << name;
}

}  // namespace

TEST(ContinuumFullCases, VoigtTrends) { expect_passes("continuum_voigt_trends_full"); }
TEST(ContinuumFullCases, NetworkCreep) { expect_passes("continuum_network_creep_full"); }
TEST(ContinuumFullCases, CoupledRefined) { expect_passes("continuum_coupled_refined"); }

}  // namespace adem::verify
