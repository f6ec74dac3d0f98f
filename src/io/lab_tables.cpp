// io/lab_tables.cpp -- see lab_tables.hpp.
#include "io/lab_tables.hpp"

#include "core/check.hpp"
#include "io/csv.hpp"
#include "io/plots.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace adem {

namespace {

constexpr std::size_t max_problems = 20;   // a broken file would otherwise list every line

std::string trim(const std::string& s)
{
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

std::string lower(std::string s)
{
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string where(int line, std::size_t column, const std::string& header)
{
    std::string s = "line " + std::to_string(line) + ", column " + std::to_string(column + 1);
    if (!header.empty()) s += " (" + header + ")";
    return s;
}

// "name [unit]" or "name_unit"; false when no unit can be read.
bool split_header(const std::string& cell, std::string& name, std::string& unit)
{
    const auto open = cell.rfind('[');
    if (open != std::string::npos && !cell.empty() && cell.back() == ']') {
        name = trim(cell.substr(0, open));
        unit = trim(cell.substr(open + 1, cell.size() - open - 2));
        return true;
    }
    std::string s;   // "_per_" reads "/"
    for (std::size_t i = 0; i < cell.size();) {
        if (cell.compare(i, 5, "_per_") == 0) {
            s += '/';
            i += 5;
        } else {
            s += cell[i++];
        }
    }
    const auto u = s.rfind('_');
    if (u == std::string::npos || u + 1 >= s.size()) return false;
    UnitInfo info;
    if (!find_unit(s.substr(u + 1), info)) return false;
    name = s.substr(0, u);
    unit = s.substr(u + 1);
    return true;
}

void add(std::vector<Problem>& problems, Problem p)
{
    if (problems.size() < max_problems) problems.push_back(std::move(p));
}

const LabColumn* column_of(const LabTable& t, Dimension d)
{
    for (const LabColumn& c : t.columns)
        if (c.unit_info.dimension == d) return &c;
    return nullptr;
}

std::string units_of(Dimension d)
{
    std::string s;
    for (const char* u : {"Pa", "kPa", "MPa", "GPa", "s", "ms", "min", "h", "-", "%", "microstrain", "Hz", "rad/s",
                          "deg", "rad", "C", "K"}) {
        UnitInfo info;
        find_unit(u, info);
        if (info.dimension == d) s += (s.empty() ? "" : ", ") + std::string(u);
    }
    return s;
}

std::size_t index_of(const LabTable& t, const LabColumn* c) { return static_cast<std::size_t>(c - t.columns.data()); }

// x strictly increasing over rows [begin, end) of the table.
void check_increasing(const LabTable& t, const LabColumn& c, std::size_t begin, std::size_t end,
                      const std::string& what, std::vector<Problem>& problems)
{
    for (std::size_t i = begin + 1; i < end; ++i)
        if (!(c.values[i] > c.values[i - 1]))
            add(problems, {where(t.lines[i], index_of(t, &c), c.header), format_number(c.values[i]),
                           what + " must increase strictly; the previous row (line " + std::to_string(t.lines[i - 1])
                               + ") has " + format_number(c.values[i - 1]) + " [" + c.unit_info.si + "]"});
}

}  // namespace

LabTable read_lab_table(const std::filesystem::path& path, const ReadLabOptions& options)
{
    const CsvTable csv = read_csv(path);
    LabTable t;
    t.path = path.string();
    std::vector<Problem> problems;
    for (std::size_t k = 0; k < csv.comments.size(); ++k) {
        const std::string& text = csv.comments[k];
        t.comments.push_back(text);
        if (lower(text).rfind("source:", 0) == 0 && t.source.empty()) {
            t.source = trim(text.substr(7));
            if (t.source.empty())
                add(problems, {"line " + std::to_string(csv.comment_lines[k]) + " (# source:)", "",
                               "must say where the data come from (a report, a repository and file)"});
        }
    }
    const bool have_header = !csv.header.empty();
    for (std::size_t c = 0; c < csv.header.size(); ++c) {
        LabColumn col;
        col.header = csv.header[c];
        if (!split_header(csv.header[c], col.name, col.unit))
            add(problems, {where(csv.header_line, c, ""), "\"" + csv.header[c] + "\"",
                           "a header cell \"name [unit]\" with a unit: " + known_units()});
        else if (!find_unit(col.unit, col.unit_info))
            add(problems, {where(csv.header_line, c, csv.header[c]), "\"" + col.unit + "\"",
                           "unknown unit; known: " + known_units()});
        t.columns.push_back(std::move(col));
    }
    for (std::size_t r = 0; r < csv.rows.size(); ++r) {
        const std::vector<std::string>& cells = csv.rows[r];
        const int line = csv.lines[r];
        if (cells.size() != t.columns.size()) {
            add(problems, {"line " + std::to_string(line), std::to_string(cells.size()) + " fields",
                           "every row has the header's " + std::to_string(t.columns.size()) + " fields"});
            continue;
        }
        t.lines.push_back(line);
        for (std::size_t c = 0; c < cells.size(); ++c) {
            LabColumn& col = t.columns[c];
            double v = 0.0;
            if (!parse_csv_number(cells[c], csv.decimal_comma, v)) {
                add(problems, {where(line, c, col.header), "\"" + cells[c] + "\"",
                               "a finite number (decimal point, optional exponent)"});
                v = std::nan("");
            }
            col.values.push_back(col.unit_info.factor * v + col.unit_info.offset);
        }
    }
    if (!have_header) add(problems, {"header", "", "a header line \"name [unit],...\" after the comments"});
    else if (t.lines.size() < 2)
        add(problems, {"rows", std::to_string(t.lines.size()), "at least 2 data rows (points)"});
    if (t.source.empty()) {
        if (!options.source.empty()) t.source = options.source;
        else
            add(problems, {"# source:", "missing",
                           "a comment line \"# source: ...\" stating where the data come from (required)"});
    }
    if (!problems.empty()) throw InputError(t.path, std::move(problems));
    return t;
}

LabCurve read_lab_curve(const std::filesystem::path& path, CurveKind kind, const ReadLabOptions& options)
{
    const LabTable t = read_lab_table(path, options);
    Dimension dx = Dimension::strain, dy = Dimension::stress;
    if (kind == CurveKind::strain_time) dx = Dimension::time, dy = Dimension::strain;
    if (kind == CurveKind::stress_time) dx = Dimension::time, dy = Dimension::stress;
    std::vector<Problem> problems;
    const LabColumn* cx = column_of(t, dx);
    const LabColumn* cy = column_of(t, dy);
    for (auto [c, d] : {std::pair{cx, dx}, std::pair{cy, dy}})
        if (!c)
            add(problems, {"columns", "",
                           "a " + curve_kind_name(kind) + " curve needs a " + dimension_name(d) + " column (units "
                               + units_of(d) + ")"});
    if (cx) check_increasing(t, *cx, 0, t.lines.size(), dimension_name(dx), problems);
    if (!problems.empty()) throw InputError(t.path, std::move(problems));
    LabCurve curve;
    curve.kind = kind;
    curve.x_name = cx->name;
    curve.x_unit = cx->unit_info.si;
    curve.y_name = cy->name;
    curve.y_unit = cy->unit_info.si;
    curve.x = cx->values;
    curve.y = cy->values;
    curve.source = t.source;
    return curve;
}

DynamicModulusData read_dynamic_modulus(const std::filesystem::path& path, const ReadLabOptions& options)
{
    const LabTable t = read_lab_table(path, options);
    std::vector<Problem> problems;
    DynamicModulusData data;
    data.source = t.source;
    const LabColumn* freq = column_of(t, Dimension::frequency);
    const LabColumn* phase = column_of(t, Dimension::angle);
    const LabColumn* temp = column_of(t, Dimension::temperature);
    const LabColumn* modulus = nullptr;
    for (const LabColumn& c : t.columns) {
        if (c.unit_info.dimension != Dimension::stress) continue;
        const std::string n = lower(c.name);
        const bool shear = n.find("g_star") != std::string::npos || n.find("g*") != std::string::npos;
        const bool uniaxial = n.find("e_star") != std::string::npos || n.find("e*") != std::string::npos;
        if (shear || uniaxial) {
            modulus = &c;
            data.kind = shear ? ModulusKind::shear : ModulusKind::uniaxial;
            break;
        }
    }
    if (!freq) add(problems, {"columns", "", "a frequency column (units " + units_of(Dimension::frequency) + ")"});
    if (!phase) add(problems, {"columns", "", "a phase angle column (units " + units_of(Dimension::angle) + ")"});
    if (!modulus)
        add(problems, {"columns", "",
                       "a dynamic modulus column of stress units named like |G*|, G_star (shear) or |E*|, E_star"});
    if (!problems.empty()) throw InputError(t.path, std::move(problems));

    // Rows grouped by temperature, in the order the temperatures first appear.
    std::vector<std::vector<std::size_t>> groups;
    std::vector<double> temps;
    for (std::size_t i = 0; i < t.lines.size(); ++i) {
        const double T = temp ? temp->values[i] : std::nan("");
        std::size_t g = 0;
        while (g < temps.size() && !(temps[g] == T || (std::isnan(T) && std::isnan(temps[g])))) ++g;
        if (g == temps.size()) {
            temps.push_back(T);
            groups.emplace_back();
        }
        groups[g].push_back(i);
    }
    for (std::size_t g = 0; g < groups.size(); ++g) {
        DynamicModulusSweep s;
        s.temperature = temps[g];
        const std::vector<std::size_t>& rows = groups[g];
        if (rows.size() < 2)
            add(problems, {where(t.lines[rows[0]], temp ? index_of(t, temp) : 0, temp ? temp->header : ""),
                           format_number(temps[g]), "at least 2 points per temperature"});
        for (std::size_t k = 0; k < rows.size(); ++k) {
            const std::size_t i = rows[k];
            if (k && !(freq->values[i] > freq->values[rows[k - 1]]))
                add(problems, {where(t.lines[i], index_of(t, freq), freq->header), format_number(freq->values[i]),
                               "frequency must increase strictly within one temperature; the previous row (line "
                                   + std::to_string(t.lines[rows[k - 1]]) + ") has "
                                   + format_number(freq->values[rows[k - 1]]) + " [rad/s]"});
            s.omega.push_back(freq->values[i]);
            s.modulus.push_back(modulus->values[i]);
            s.phase.push_back(phase->values[i]);
        }
        data.sweeps.push_back(std::move(s));
    }
    if (!problems.empty()) throw InputError(t.path, std::move(problems));
    return data;
}

void write_lab_csv(const std::filesystem::path& path, const std::string& source,
                   const std::vector<std::string>& headers, const std::vector<std::vector<double>>& columns)
{
    if (headers.size() != columns.size() || columns.empty())
        throw std::invalid_argument("write_lab_csv: one header per column, at least one column");
    std::vector<std::vector<std::string>> rows(columns[0].size());
    for (std::size_t i = 0; i < rows.size(); ++i)
        for (const auto& column : columns) rows[i].push_back(full_precision(column.at(i)));
    write_csv(path, headers, rows, {"source: " + source});
}

void plot_alignment(const std::filesystem::path& png, const LabCurve& measured, const LabCurve& simulated,
                    const CurveAlignment& a)
{
    auto scale_of = [](const std::string& unit, std::string& shown) -> double {
        shown = unit == "Pa" ? "MPa" : unit == "-" ? "%" : unit;
        return unit == "Pa" ? 1e-6 : unit == "-" ? 1e2 : 1.0;
    };
    PlotSpec spec;
    std::string xu, yu;
    spec.x_scale = scale_of(measured.x_unit, xu);
    spec.y_scale = scale_of(measured.y_unit, yu);
    spec.x_label = measured.x_name + " [" + xu + "]";
    spec.y_label = measured.y_name + " [" + yu + "]";
    auto g4 = [](double x) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.4g", x);
        return std::string(buf);
    };
    spec.title = curve_kind_name(measured.kind) + ": RMSE " + g4(a.rmse) + " " + measured.y_unit + " ("
                 + g4(100.0 * a.rmse_relative) + " % of the peak), peak error " + g4(100.0 * a.peak_error_relative)
                 + " %, x at peak error " + g4(a.x_at_peak_error) + " " + measured.x_unit;
    PlotSeries m{"measured", {}, "points pt 7 ps 1"};
    for (std::size_t i = 0; i < measured.x.size(); ++i) m.points.emplace_back(measured.x[i], measured.y[i]);
    PlotSeries s{"simulated", {}, "lines"};
    for (std::size_t i = 0; i < simulated.x.size(); ++i) s.points.emplace_back(simulated.x[i], simulated.y[i]);
    PlotSeries r{"common range", {}, "lines dt 2"};
    const double y0 = std::min(*std::min_element(measured.y.begin(), measured.y.end()), 0.0);
    const double y1 = std::max(a.measured_peak, a.simulated_peak);
    r.points = {{a.x_begin, y0}, {a.x_begin, y1}, {a.x_end, y1}, {a.x_end, y0}};
    spec.series = {m, s, r};
    if (!plot_lines(png, spec)) throw std::invalid_argument("plot_alignment: no point to draw in " + png.string());
}

}  // namespace adem
