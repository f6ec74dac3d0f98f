// core/progress.cpp -- see progress.hpp.
#include "core/progress.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>

namespace adem {

ProgressLine::ProgressLine(std::ostream* out, std::string label, std::int64_t first_step)
    : out_(out), label_(std::move(label)), first_step_(first_step)
{
}

bool ProgressLine::due() const
{
    return out_ && (!printed_ || clock::now() - last_ >= std::chrono::milliseconds(500));
}

ProgressLine::~ProgressLine() { clear(); }

std::string ProgressLine::text(const std::string& label, std::int64_t step, std::int64_t steps_total, double time,
                               std::optional<double> steps_per_second, std::optional<double> seconds_left,
                               const std::string& detail)
{
    std::ostringstream s;
    s.precision(4);
    s << label << ": step " << step;
    if (steps_total > 0) s << '/' << steps_total;
    s << ", t = " << time << " s";
    s.precision(3);
    if (steps_per_second) s << ", " << *steps_per_second << " steps/s";
    if (seconds_left) s << ", about " << std::lround(*seconds_left) << " s left";
    if (!detail.empty()) s << ", " << detail;
    return s.str();
}

void ProgressLine::update(std::int64_t step, std::int64_t steps_total, double time, std::optional<double> fraction_done,
                          const std::string& detail)
{
    if (!due()) return;
    const clock::time_point now = clock::now();
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    std::optional<double> left;
    if (fraction_done && *fraction_done > 0.0) left = elapsed * (1.0 - std::min(*fraction_done, 1.0)) / *fraction_done;
    const std::optional<double> rate =
        elapsed > 0.0 && step > first_step_ ? std::optional<double>(static_cast<double>(step - first_step_) / elapsed)
                                            : std::nullopt;
    const std::string line = text(label_, step, steps_total, time, rate, step > first_step_ ? left : std::nullopt, detail);
    *out_ << '\r' << line;
    if (line.size() < shown_) *out_ << std::string(shown_ - line.size(), ' ');   // blank the longer line before
    *out_ << std::flush;
    shown_ = line.size();
    printed_ = true;
}

void ProgressLine::clear()
{
    if (!out_ || shown_ == 0) return;
    *out_ << '\r' << std::string(shown_, ' ') << '\r' << std::flush;
    shown_ = 0;
}

}  // namespace adem
