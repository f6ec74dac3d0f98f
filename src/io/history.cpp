// io/history.cpp -- see history.hpp.
#include "io/history.hpp"

#include "io/csv.hpp"

#include <limits>
#include <stdexcept>

namespace adem {

std::size_t History::column(const std::string& name) const
{
    for (std::size_t k = 0; k < columns.size(); ++k)
        if (columns[k].name == name) return k;
    throw std::runtime_error("history has no column " + name);
}

std::vector<double> History::values(const std::string& name) const
{
    const std::size_t k = column(name);
    std::vector<double> out;
    out.reserve(rows.size());
    for (const auto& row : rows) out.push_back(row[k]);
    return out;
}

void write_history_csv(const std::filesystem::path& file, const History& history)
{
    std::vector<std::string> header;
    for (const HistoryColumn& c : history.columns) header.push_back(c.name + " [" + c.unit + "]");
    std::vector<std::vector<std::string>> rows;
    rows.reserve(history.rows.size());
    for (const auto& row : history.rows) {
        std::vector<std::string>& cells = rows.emplace_back();
        for (double x : row) cells.push_back(full_precision(x));
    }
    write_csv_to(file, header, rows);
}

History read_history_csv(const std::filesystem::path& path)
{
    const CsvTable t = read_csv(path);
    History h;
    std::vector<Problem> problems;
    for (std::size_t c = 0; c < t.header.size(); ++c) {
        const std::string& cell = t.header[c];
        const auto open = cell.rfind(" [");
        if (open == std::string::npos || cell.back() != ']') {
            problems.push_back({"line " + std::to_string(t.header_line) + ", column " + std::to_string(c + 1),
                                "\"" + cell + "\"", "a header cell \"name [unit]\""});
            continue;
        }
        h.columns.push_back({cell.substr(0, open), cell.substr(open + 2, cell.size() - open - 3)});
    }
    if (t.header.empty()) problems.push_back({"header", "", "a header line \"name [unit],...\""});
    for (std::size_t r = 0; r < t.rows.size() && problems.empty(); ++r) {
        const auto& cells = t.rows[r];
        const std::string line = "line " + std::to_string(t.lines[r]);
        if (cells.size() != h.columns.size()) {
            problems.push_back({line, std::to_string(cells.size()) + " cells",
                                "every row has the header's " + std::to_string(h.columns.size())});
            break;
        }
        std::vector<double>& row = h.rows.emplace_back();
        for (std::size_t c = 0; c < cells.size(); ++c) {
            const double inf = std::numeric_limits<double>::infinity();
            double v = 0.0;
            if (cells[c] == "inf") v = inf;   // %.17g of a non-finite value (a history may hold one)
            else if (cells[c] == "-inf") v = -inf;
            else if (cells[c] == "nan" || cells[c] == "-nan") v = std::numeric_limits<double>::quiet_NaN();
            else if (!parse_csv_number(cells[c], t.decimal_comma, v))
                problems.push_back({line + ", column " + std::to_string(c + 1) + " (" + h.columns[c].name + ")",
                                    "\"" + cells[c] + "\"", "a number"});
            row.push_back(v);
        }
    }
    if (!problems.empty()) throw InputError(path.string(), problems);
    return h;
}

}  // namespace adem
