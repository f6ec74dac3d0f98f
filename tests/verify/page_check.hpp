// verify/page_check.hpp -- a teaching page shows a real run of its case: the results region
// of verification/pages/NAME.md (written by `asphalt-dem verify --update-pages`) lists the
// case's checks in order, with the run's passed flags, and references within 1e-3 relative
// of the run's (the table prints 6 significant digits; a reference is a closed form, so it
// moves only when the case changes). The computed values are not compared: round-off-sized
// numbers may differ between builds, and a changed result shows up as a failed check anyway.
#pragma once
#include "suite/suite.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace adem::verify {

// The cells of one Markdown table row ("| a | b\| c |" -> {"a", "b| c"}).
inline std::vector<std::string> table_cells(const std::string& row)
{
    std::vector<std::string> cells;
    std::string cell;
    for (std::size_t i = 1; i < row.size(); ++i) {
        if (row[i] == '\\' && i + 1 < row.size() && row[i + 1] == '|') {
            cell += '|';
            ++i;
        } else if (row[i] == '|') {
            const auto b = cell.find_first_not_of(' '), e = cell.find_last_not_of(' ');
            cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
            cell.clear();
        } else {
            cell += row[i];
        }
    }
    return cells;
}

inline void expect_page_shows(const std::filesystem::path& pages, const std::string& name, const CaseResult& r)
{
    std::ifstream in(pages / (name + ".md"));
    ASSERT_TRUE(in) << "no page " << name << ".md";
    std::stringstream s;
    s << in.rdbuf();
    const std::string text = s.str();
    const auto begin = text.find(page_results_begin), end = text.find(page_results_end);
    ASSERT_TRUE(begin != std::string::npos && end != std::string::npos && begin < end)
        << name << ".md has no results region (run asphalt-dem verify --update-pages)";
    std::istringstream region(text.substr(begin, end - begin));
    std::vector<std::vector<std::string>> rows;
    for (std::string line; std::getline(region, line);)
        if (line.rfind("| ", 0) == 0 && line.rfind("| quantity |", 0) != 0) rows.push_back(table_cells(line));
    const std::string hint = " -- regenerate with: asphalt-dem verify --update-pages --only " + name;
    ASSERT_EQ(rows.size(), r.checks.size()) << name << ".md shows another number of checks" << hint;
    for (std::size_t k = 0; k < rows.size(); ++k) {
        ASSERT_EQ(rows[k].size(), 7u) << name << ".md row " << k;
        const Check& c = r.checks[k];
        EXPECT_EQ(rows[k][0], c.quantity) << name << ".md row " << k << hint;
        EXPECT_EQ(rows[k][6] == "yes", c.passed) << name << ".md row " << k << hint;
        const double shown = std::strtod(rows[k][1].c_str(), nullptr);
        if (std::isfinite(c.reference)) {
            EXPECT_LE(std::abs(shown - c.reference), 1e-3 * std::abs(c.reference) + 1e-300)
                << name << ".md row " << k << ": reference " << rows[k][1] << " vs the run's " << c.reference << hint;
        }
    }
}

}  // namespace adem::verify
