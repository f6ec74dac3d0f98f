// The Burger's verification cases (verification/cases/burgers/) run as unit tests:
// every quick case passes every check, writes the figures it lists, and its page shows a run.
// Each case compares the engine with a closed form, CVODE, an order or a bound
// (theory.md §5-§7, matrix §10); the tolerances are reasoned in the case's code.
#include "support/cli.hpp"
#include "cases/burgers/burgers_cases.hpp"
#include "verify/page_check.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>

namespace adem::verify {
namespace {

CaseContext context_for(const Case& c)
{
    CaseContext ctx;
    ctx.output_dir = test::scratch_dir("verify_burgers_" + c.name);   // removed when every test passed
    ctx.source_dir = ADEM_SOURCE_DIR;
    return ctx;
}

TEST(BurgersVerification, CasesAreNamedWithThePrefixAndHavePages)
{
    const std::vector<Case> cases = burgers_cases();
    ASSERT_GE(cases.size(), 10u);
    for (const Case& c : cases) {
        EXPECT_EQ(c.name.rfind("burgers_", 0), 0u) << c.name;
        EXPECT_FALSE(c.reference.empty()) << c.name;
        EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(ADEM_SOURCE_DIR) / "verification" / "pages" / (c.name + ".md")))
            << "missing page for " << c.name;
    }
}

TEST(BurgersVerification, EveryQuickCasePasses)
{
    double total = 0.0;
    for (const Case& c : burgers_cases()) {
        if (!c.quick) continue;
        const CaseContext ctx = context_for(c);
        const auto start = std::chrono::steady_clock::now();
        CaseResult r;
        try {
            r = c.run(ctx);
        } catch (const std::exception& e) {   // the runner marks such a case failed; go on with the rest
            ADD_FAILURE() << c.name << " threw: " << e.what();
            continue;
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        total += seconds;
        EXPECT_FALSE(r.skipped.has_value()) << c.name;
        EXPECT_FALSE(r.checks.empty()) << c.name;   // a case that checks nothing cannot fail
        double worst = 0.0;   // worst error as a fraction of its tolerance (bounds: the excess)
        for (const Check& k : r.checks) {
            EXPECT_TRUE(k.passed) << c.name << ": " << k.quantity << ": reference " << k.reference << ", computed "
                                  << k.computed << ", error " << k.error << " (" << k.error_kind << "), tolerance "
                                  << k.tolerance;
            if (k.tolerance > 0.0) worst = std::max(worst, k.error / k.tolerance);
        }
        expect_page_shows(default_source_dir() / "verification" / "pages", c.name, r);
        EXPECT_FALSE(r.figures.empty()) << c.name;
        for (const auto& f : r.figures) EXPECT_TRUE(std::filesystem::exists(f)) << f;
        std::printf("[ %s ] %.2f s, %zu checks, worst error/tolerance %.3g: %s\n", c.name.c_str(), seconds, r.checks.size(),
                    worst, r.summary.c_str());
    }
    std::printf("[ burgers ] quick cases: %.1f s\n", total);
}

}  // namespace
}  // namespace adem::verify
