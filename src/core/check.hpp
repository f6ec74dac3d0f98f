// core/check.hpp -- invariants and input problems.
// Library code never exits: it throws, and app/main.cpp reports and exits non-zero.
#pragma once
#include <source_location>
#include <stdexcept>
#include <string>
#include <vector>

namespace adem {

// One problem with one input field: where it is, what it holds, what is allowed.
struct Problem {
    std::string field;     // dotted path, e.g. "bonds.radius_multiplier"
    std::string value;     // the offending value as text
    std::string allowed;   // e.g. "must be in (0, 1] [-]"
};

// Thrown for bad input; the message lists every problem, one per line.
class InputError : public std::runtime_error {
public:
    InputError(const std::string& file, std::vector<Problem> problems);
    const std::vector<Problem>& problems() const { return problems_; }
private:
    std::vector<Problem> problems_;
};

// Thrown when a run goes unstable (NaN, energy blow-up, time step above the limit).
class InstabilityError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Thrown when an internal invariant fails: a bug, not bad input.
class InvariantError : public std::logic_error {
public:
    using std::logic_error::logic_error;
};

inline void require(bool condition, const std::string& what,
                    std::source_location where = std::source_location::current())
{
    if (!condition)
        throw InvariantError(std::string(where.file_name()) + ":" + std::to_string(where.line())
                             + ": " + what);
}

std::string format_number(double x);   // shortest round-trip text, e.g. "-2e+07"

}  // namespace adem
