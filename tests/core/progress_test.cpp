// The progress line of runs, tests and packing (core/progress.hpp): one line rewritten in
// place on a terminal, with step, simulated time, rate and time left.
#include "core/progress.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace adem {
namespace {

TEST(ProgressLine, NamesStepTimeRateAndTimeLeft)
{
    const std::string t = ProgressLine::text("run", 50, 200, 1.5e-3, 1234.0, 12.4, "strain 0.001");
    EXPECT_EQ(t, "run: step 50/200, t = 0.0015 s, 1.23e+03 steps/s, about 12 s left, strain 0.001");
    // Parts not known are left out, not printed as 0.
    EXPECT_EQ(ProgressLine::text("packing", 7, 0, 0.0, std::nullopt, std::nullopt, ""), "packing: step 7, t = 0 s");
}

TEST(ProgressLine, RewritesOneLineAndClearsIt)
{
    std::ostringstream out;
    {
        ProgressLine line(&out, "run");
        line.update(1, 10, 1e-6, 0.1);   // the first update prints at once
        line.update(2, 10, 2e-6, 0.2);   // within half a second: nothing
    }
    const std::string s = out.str();
    EXPECT_EQ(s.rfind("\rrun: step 1/10", 0), 0u) << s;
    EXPECT_EQ(s.find("step 2/10"), std::string::npos) << s;
    EXPECT_EQ(s.find('\n'), std::string::npos) << s;   // never a new line: the terminal keeps one
    EXPECT_EQ(s.back(), '\r');                          // cleared when it goes out of scope
    ProgressLine silent(nullptr, "run");
    silent.update(1, 10, 0.0, 0.1);
    EXPECT_FALSE(silent.due());
}

}  // namespace
}  // namespace adem
