// core/progress.hpp -- one progress line for a terminal, rewritten in place ('\r', no
// newline) at once, then at most twice a second: what runs, the step (of how many, when known), the
// simulated time, the rate and the time left. clear() (and the destructor) blanks it, so
// the lines printed after it stay whole. Given no stream it prints nothing.
#pragma once
#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

namespace adem {

class ProgressLine {
public:
    // first_step: the step the timing starts from (the rate counts the steps after it).
    ProgressLine(std::ostream* out, std::string label, std::int64_t first_step = 0);
    ~ProgressLine();
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;

    // steps_total 0: not known; fraction_done in (0, 1] gives the time left, nullopt: not known.
    void update(std::int64_t step, std::int64_t steps_total, double time, std::optional<double> fraction_done,
                const std::string& detail = {});
    void clear();
    // Whether update() would print now (to skip preparing a costly detail): before the first
    // line and every half second.
    bool due() const;

    // The text of one line (no '\r'): "LABEL: step K/N, t = T s, R steps/s, about L s left, DETAIL";
    // the parts not known are left out.
    static std::string text(const std::string& label, std::int64_t step, std::int64_t steps_total, double time,
                            std::optional<double> steps_per_second, std::optional<double> seconds_left,
                            const std::string& detail);

private:
    using clock = std::chrono::steady_clock;
    std::ostream* out_;
    std::string label_;
    clock::time_point start_ = clock::now(), last_ = start_;
    std::int64_t first_step_;
    std::size_t shown_ = 0;   // length of the line on screen
    bool printed_ = false;
};

}  // namespace adem
