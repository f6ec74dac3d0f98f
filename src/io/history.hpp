// io/history.hpp -- a run's history: one row per record, one column per quantity with its
// unit, as written to NAME.csv ("name [unit]" headers, %.17g values) and NAME.h5.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace adem {

struct HistoryColumn {
    std::string name;      // e.g. "time", "wall.top.force_z"
    std::string unit;      // e.g. "s", "N", "-"
    std::string meaning{}; // in words, with its sign convention or codes (HDF5 attribute "meaning")
};

struct History {
    std::vector<HistoryColumn> columns;
    std::vector<std::vector<double>> rows;   // one row per record, one value per column

    // The index of the column `name`; std::runtime_error naming it when there is none.
    std::size_t column(const std::string& name) const;
    // Every value of the column `name`, in row order.
    std::vector<double> values(const std::string& name) const;
};

// Writes the history as CSV to `file` (io/csv.hpp; no rename: the caller names the file).
void write_history_csv(const std::filesystem::path& file, const History& history);

// Reads a history CSV back (io/csv.hpp read_csv): InputError naming the file, line and
// column when a header cell has no "[unit]", a row has the wrong number of cells or a
// cell is not a number.
History read_history_csv(const std::filesystem::path& path);

}  // namespace adem
