// io/csv.cpp -- see csv.hpp.
#include "io/csv.hpp"

#include "io/output_files.hpp"

#include "io/text_file.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace adem {

namespace {

std::string trimmed(const std::string& s)
{
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// One record from `text` at `pos` (which moves past it), split at `sep`; `line` counts the
// line breaks consumed. Throws on a quote left open.
std::vector<std::string> next_record(const std::string& text, std::size_t& pos, char sep, int& line,
                                     const std::string& path)
{
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false, was_quoted = false;
    const int start_line = line;
    for (; pos < text.size(); ++pos) {
        const char c = text[pos];
        if (quoted) {
            if (c == '"') {
                if (pos + 1 < text.size() && text[pos + 1] == '"') {
                    cell += '"';
                    ++pos;
                } else {
                    quoted = false;
                }
            } else {
                if (c == '\n') ++line;
                cell += c;
            }
            continue;
        }
        if (c == '"' && trimmed(cell).empty()) {
            quoted = was_quoted = true;
            cell.clear();
        } else if (c == sep) {
            cells.push_back(was_quoted ? cell : trimmed(cell));
            cell.clear();
            was_quoted = false;
        } else if (c == '\n') {
            ++pos;
            ++line;
            break;
        } else if (c != '\r') {
            cell += c;
        }
    }
    if (quoted)
        throw InputError(path, {{"line " + std::to_string(start_line), "", "a quoted field is not closed (\")"}});
    cells.push_back(was_quoted ? cell : trimmed(cell));
    return cells;
}

// The separator of a header line: ';' when it has one and no ',' outside quotes.
char separator_of(const std::string& text, std::size_t pos)
{
    bool quoted = false, comma = false, semicolon = false;
    for (; pos < text.size() && (quoted || text[pos] != '\n'); ++pos) {
        if (text[pos] == '"') quoted = !quoted;
        else if (!quoted && text[pos] == ',') comma = true;
        else if (!quoted && text[pos] == ';') semicolon = true;
    }
    return semicolon && !comma ? ';' : ',';
}

}  // namespace

CsvTable parse_csv(const std::string& text_in, const std::string& path)
{
    CsvTable t;
    t.path = path;
    const std::string bom = "\xEF\xBB\xBF";
    const std::string& text = text_in;
    std::size_t pos = text.compare(0, bom.size(), bom) == 0 ? bom.size() : 0;
    int line = 1;
    bool have_header = false;
    while (pos < text.size()) {
        // Blank and comment lines first (a comment is a whole line, never a record).
        const std::size_t eol = text.find('\n', pos);
        const std::string raw = text.substr(pos, eol == std::string::npos ? std::string::npos : eol - pos);
        const std::string s = trimmed(raw.empty() || raw.back() != '\r' ? raw : raw.substr(0, raw.size() - 1));
        if (s.empty() || s[0] == '#') {
            if (!s.empty()) {
                t.comments.push_back(trimmed(s.substr(1)));
                t.comment_lines.push_back(line);
            }
            pos = eol == std::string::npos ? text.size() : eol + 1;
            ++line;
            continue;
        }
        if (!have_header) {
            t.separator = separator_of(text, pos);
            t.decimal_comma = t.separator == ';';
            t.header_line = line;
            t.header = next_record(text, pos, t.separator, line, path);
            have_header = true;
            continue;
        }
        t.lines.push_back(line);
        t.rows.push_back(next_record(text, pos, t.separator, line, path));
    }
    return t;
}

CsvTable read_csv(const std::filesystem::path& path)
{
    return parse_csv(read_input_file(path), path.string());
}

bool parse_csv_number(const std::string& cell, bool decimal_comma, double& out)
{
    std::string s = cell;
    if (decimal_comma)
        for (char& c : s)
            if (c == ',') c = '.';
    if (s.empty()) return false;
    const char* b = s.data();
    const char* e = s.data() + s.size();
    if (*b == '+') ++b;
    const auto r = std::from_chars(b, e, out);
    return r.ec == std::errc() && r.ptr == e && std::isfinite(out);
}

std::string full_precision(double x)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 17);
    return std::string(buf, r.ptr);
}

std::string csv_field(const std::string& s)
{
    const bool outer_space = !s.empty() && (s.front() == ' ' || s.back() == ' ');
    if (s.find_first_of(",;\"\n\r") == std::string::npos && !outer_space) return s;
    std::string out = "\"";
    for (char c : s) out += (c == '"' ? std::string("\"\"") : std::string(1, c));
    return out + "\"";
}

void write_csv_to(const std::filesystem::path& file, const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows, const std::vector<std::string>& comments)
{
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot open " + file.string() + " for writing");
    for (const std::string& c : comments) out << "# " << c << '\n';
    auto put = [&](const std::vector<std::string>& cells) {
        for (std::size_t j = 0; j < cells.size(); ++j) out << (j ? "," : "") << csv_field(cells[j]);
        out << '\n';
    };
    put(header);
    for (const auto& row : rows) put(row);
    out.close();
    if (!out) throw std::runtime_error("cannot write " + file.string());
}

void write_csv(const std::filesystem::path& path, const std::vector<std::string>& header,
               const std::vector<std::vector<std::string>>& rows, const std::vector<std::string>& comments)
{
    const std::filesystem::path partial = partial_path(path);
    run_files::writing(partial, path);
    try {
        write_csv_to(partial, header, rows, comments);
        std::filesystem::rename(partial, path);
    } catch (...) {
        std::error_code ec;
        std::filesystem::remove(partial, ec);
        run_files::done(partial);
        throw;
    }
    run_files::done(partial);
}

}  // namespace adem
