// io/csv_out.hpp -- the history as CSV (private to io/): one header line of
// "name [unit]" per column, then one line per record, every value as %.17g so
// it reads back to the same double.
#pragma once
#include "io/results.hpp"

#include <filesystem>
#include <string>

namespace adem {

// %.17g, independent of the C locale.
std::string full_precision(double x);

// Throws std::runtime_error naming the path when it cannot be written.
void write_history_csv(const std::filesystem::path& path, const History& history);

}  // namespace adem
