// verification/suite/case.cpp -- the comparison helpers of case.hpp.
#include "suite/case.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace adem::verify {

Check relative_check(std::string quantity, double reference, double computed, double tolerance)
{
    if (reference == 0.0) throw std::invalid_argument("relative_check of '" + quantity + "': reference is 0");
    Check c{std::move(quantity), reference, computed, std::abs(computed - reference) / std::abs(reference),
            "relative", tolerance, false};
    c.passed = std::isfinite(c.error) && c.error <= tolerance;
    return c;
}

Check absolute_check(std::string quantity, double reference, double computed, double tolerance,
                     const std::string& unit)
{
    Check c{std::move(quantity), reference, computed, std::abs(computed - reference), "absolute [" + unit + "]",
            tolerance, false};
    c.passed = std::isfinite(c.error) && c.error <= tolerance;
    return c;
}

Check at_most_check(std::string quantity, double bound, double computed)
{
    Check c{std::move(quantity), bound, computed, computed - bound, "excess over the upper bound", 0.0, false};
    c.passed = std::isfinite(computed) && computed <= bound;
    return c;
}

Check at_least_check(std::string quantity, double bound, double computed)
{
    Check c{std::move(quantity), bound, computed, bound - computed, "shortfall below the lower bound", 0.0, false};
    c.passed = std::isfinite(computed) && computed >= bound;
    return c;
}

}  // namespace adem::verify
