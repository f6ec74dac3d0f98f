// io/csv.hpp -- every CSV file the program reads or writes goes through here.
//
// Reading (read_csv): RFC 4180 quoted fields ("a, b", "say ""hi""", line breaks inside
// quotes), a UTF-8 byte-order mark, CRLF or LF line ends, blank lines skipped, lines
// starting with '#' kept as comments, and the separator of the first non-comment line:
// ';' when it has a ';' and no ',' outside quotes (a spreadsheet in a decimal-comma locale;
// numbers may then read 1,5e3), else ','. Cells are trimmed of spaces and tabs unless quoted.
// Writing: full-precision numbers (%.17g, locale independent) and fields quoted only when
// they must be; write_csv() writes NAME.partial-PID and renames it when complete.
#pragma once
#include "core/check.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace adem {

struct CsvTable {
    std::string path;                              // for messages
    std::vector<std::string> header;               // the first non-comment, non-blank line
    std::vector<std::vector<std::string>> rows;    // every later one
    std::vector<int> lines;                        // 1-based line where each row starts
    int header_line = 0;
    std::vector<std::string> comments;             // '#' lines, without the '#' and outer spaces
    std::vector<int> comment_lines;                // 1-based line of each comment
    char separator = ',';
    bool decimal_comma = false;                    // separator ';': a ',' in a number is its decimal mark
};

// InputError naming the file when it cannot be read or a quote is not closed.
CsvTable read_csv(const std::filesystem::path& path);
CsvTable parse_csv(const std::string& text, const std::string& path_for_messages);

// A finite number in C syntax (optional '+', exponent), or with a decimal comma when the
// table's separator is ';'. False for anything else, including inf and nan.
bool parse_csv_number(const std::string& cell, bool decimal_comma, double& out);

// %.17g, independent of the C locale: reads back to the same double.
std::string full_precision(double x);

// The cell as CSV: quoted (quotes doubled) when it holds the separator, a quote, a line
// break or outer spaces.
std::string csv_field(const std::string& s);

// Writes header and rows (formatted cells, quoted here where needed) to `file`. Throws
// std::runtime_error naming the file when it cannot be written.
// `comments` become "# ..." lines before the header.
void write_csv_to(const std::filesystem::path& file, const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows, const std::vector<std::string>& comments = {});
// The same into path.partial-PID (io/output_files.hpp), renamed over path when complete.
void write_csv(const std::filesystem::path& path, const std::vector<std::string>& header,
               const std::vector<std::vector<std::string>>& rows, const std::vector<std::string>& comments = {});

}  // namespace adem
