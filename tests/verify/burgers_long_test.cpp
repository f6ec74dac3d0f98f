// The Burger's verification cases with --full (CaseContext::full): the wide sweeps
// (the whole C7.4 grid of dt, tau_m/dt, tau_k/dt and K_k/K_m; C6.3 at alpha_d 0, 0.3, 0.7
// and tau_m = 50, 100, 200 T_n) pass every check, as `asphalt-dem verify --full` runs them.
#include "support/cli.hpp"
#include "cases/burgers/burgers_cases.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace adem::verify {
namespace {

TEST(BurgersVerificationFull, EveryCasePassesWithTheWideSweeps)
{
    for (const Case& c : burgers_cases()) {
        CaseContext ctx;
        ctx.output_dir = test::scratch_dir("verify_burgers_long_" + c.name);   // removed when every test passed
        ctx.source_dir = ADEM_SOURCE_DIR;
        ctx.full = true;
        const CaseResult r = c.run(ctx);
        EXPECT_FALSE(r.checks.empty()) << c.name;
        for (const Check& k : r.checks)
            EXPECT_TRUE(k.passed) << c.name << ": " << k.quantity << ": reference " << k.reference << ", computed "
                                  << k.computed << ", error " << k.error << " (" << k.error_kind << "), tolerance "
                                  << k.tolerance;
        std::printf("[ %s --full ] %zu checks: %s\n", c.name.c_str(), r.checks.size(), r.summary.c_str());
    }
}

}  // namespace
}  // namespace adem::verify
