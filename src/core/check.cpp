#include "core/check.hpp"

#include <charconv>
#include <sstream>

namespace adem {

static std::string join_problems(const std::string& file, const std::vector<Problem>& problems)
{
    std::ostringstream out;
    for (std::size_t i = 0; i < problems.size(); ++i) {
        const Problem& p = problems[i];
        if (i) out << '\n';
        out << "input error: " << file << ": " << p.field;
        if (!p.value.empty()) out << " = " << p.value;
        out << ": " << p.allowed;
    }
    return out.str();
}

InputError::InputError(const std::string& file, std::vector<Problem> problems)
    : std::runtime_error(join_problems(file, problems)), problems_(std::move(problems))
{
}

std::string format_number(double x)
{
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, r.ptr);
}

}  // namespace adem
