// io/csv_out.cpp -- see csv_out.hpp.
#include "io/csv_out.hpp"

#include <charconv>
#include <fstream>
#include <stdexcept>

namespace adem {

std::string full_precision(double x)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 17);
    return std::string(buf, r.ptr);
}

void write_history_csv(const std::filesystem::path& path, const History& history)
{
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot open " + path.string() + " for writing");
    for (std::size_t j = 0; j < history.columns.size(); ++j)
        out << (j ? "," : "") << history.columns[j].name << " [" << history.columns[j].unit << "]";
    out << '\n';
    for (const auto& row : history.rows) {
        for (std::size_t j = 0; j < row.size(); ++j) out << (j ? "," : "") << full_precision(row[j]);
        out << '\n';
    }
    out.close();
    if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace adem
