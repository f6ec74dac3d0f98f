// verification/suite/suite.cpp -- run the cases, time them, write verification.json and
// report.md (suite.hpp). The JSON is written by hand: numbers with 17 significant digits
// (round trip), NaN and infinities as null.
#include "suite/suite.hpp"

#include "core/check.hpp"
#include "io/text_file.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#ifndef ADEM_SOURCE_DIR
#define ADEM_SOURCE_DIR ""
#endif

namespace adem::verify {

namespace fs = std::filesystem;

namespace {

std::string json_string(const std::string& s)
{
    std::string out = "\"";
    for (const unsigned char ch : s) {
        switch (ch) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\b': out += "\\b"; break;
        case '\f': out += "\\f"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        default:
            if (ch < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", ch);
                out += buf;
            } else {
                out += static_cast<char>(ch);   // UTF-8 passes through
            }
        }
    }
    return out + "\"";
}

std::string json_number(double x)
{
    if (!std::isfinite(x)) return "null";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}

std::string json_bool(bool b) { return b ? "true" : "false"; }

// A table cell: no pipes, no line breaks.
std::string md_cell(const std::string& s)
{
    std::string out;
    for (const char ch : s) {
        if (ch == '|') out += "\\|";
        else if (ch == '\n' || ch == '\r') out += ' ';
        else out += ch;
    }
    return out;
}

std::string md_number(double x)
{
    if (std::isnan(x)) return "NaN";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.6g", x);
    return buf;
}

std::string seconds_text(double s)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", s);
    return buf;
}

// target as seen from the folder `from`; the absolute path when no relative one exists.
std::string path_from(const fs::path& target, const fs::path& from)
{
    std::error_code ec;
    const fs::path rel = fs::relative(target, from, ec);
    if (ec || rel.empty()) return fs::absolute(target, ec).generic_string();
    return rel.generic_string();
}

// A figure as the case listed it: an existing path, else a name inside its folder.
fs::path figure_path(const fs::path& figure, const fs::path& case_dir)
{
    std::error_code ec;
    if (figure.is_absolute() || fs::exists(figure, ec)) return figure;
    return case_dir / figure;
}

const char* status_word(const CaseRecord& r)
{
    if (r.result.skipped) return "SKIP";
    return r.passed ? "PASS" : "FAIL";
}

std::string json_text(const SuiteResult& r, const SuiteOptions& o)
{
    std::ostringstream j;
    j << "{\n  \"suite\": \"asphalt-dem verify\",\n  \"full\": " << json_bool(o.full)
      << ",\n  \"only\": " << json_string(o.only) << ",\n  \"totals\": {\"cases\": " << r.cases.size()
      << ", \"passed\": " << r.passed << ", \"failed\": " << r.failed << ", \"skipped\": " << r.skipped
      << ", \"seconds\": " << json_number(r.seconds) << "},\n  \"passed\": " << json_bool(r.failed == 0)
      << ",\n  \"cases\": [";
    for (std::size_t i = 0; i < r.cases.size(); ++i) {
        const CaseRecord& c = r.cases[i];
        const fs::path case_dir = o.output_dir / c.meta.name;
        j << (i ? ",\n" : "\n") << "    {\"name\": " << json_string(c.meta.name)
          << ", \"title\": " << json_string(c.meta.title) << ", \"reference\": " << json_string(c.meta.reference)
          << ", \"quick\": " << json_bool(c.meta.quick) << ",\n     \"skipped\": " << json_bool(c.result.skipped.has_value())
          << ", \"skip_reason\": " << (c.result.skipped ? json_string(*c.result.skipped) : "null")
          << ", \"passed\": " << json_bool(c.passed) << ", \"seconds\": " << json_number(c.seconds)
          << ", \"error\": " << (c.error.empty() ? "null" : json_string(c.error))
          << ",\n     \"summary\": " << json_string(c.result.summary) << ", \"figures\": [";
        for (std::size_t f = 0; f < c.result.figures.size(); ++f)
            j << (f ? ", " : "") << json_string(path_from(figure_path(c.result.figures[f], case_dir), o.output_dir));
        j << "],\n     \"checks\": [";
        for (std::size_t k = 0; k < c.result.checks.size(); ++k) {
            const Check& ch = c.result.checks[k];
            j << (k ? ",\n" : "\n") << "       {\"quantity\": " << json_string(ch.quantity)
              << ", \"reference\": " << json_number(ch.reference) << ", \"computed\": " << json_number(ch.computed)
              << ", \"error\": " << json_number(ch.error) << ", \"error_kind\": " << json_string(ch.error_kind)
              << ", \"tolerance\": " << json_number(ch.tolerance) << ", \"passed\": " << json_bool(ch.passed) << "}";
        }
        j << (c.result.checks.empty() ? "]}" : "\n     ]}");
    }
    j << (r.cases.empty() ? "]\n}\n" : "\n  ]\n}\n");
    return j.str();
}

std::string report_text(const SuiteResult& r, const SuiteOptions& o)
{
    const fs::path pages = o.source_dir / "verification" / "pages";
    std::ostringstream m;
    m << "# asphalt-dem verification report\n\n"
      << (r.failed == 0 ? "**PASSED**" : "**FAILED**") << ": " << r.cases.size() << " case(s), " << r.passed
      << " passed, " << r.failed << " failed, " << r.skipped << " skipped ("
      << (o.full ? "full set" : "quick set") << (o.only.empty() ? "" : ", names containing `" + o.only + "`")
      << ").\n\nEach check compares what the engine computed with an independent reference; it passes when "
         "its error is at most its tolerance. A case passes when all its checks pass.\n\n"
      << "| case | result | seconds | checks passed | worst check |\n|---|---|---|---|---|\n";
    for (const CaseRecord& c : r.cases) {
        std::size_t ok = 0;
        for (const Check& ch : c.result.checks) ok += ch.passed ? 1 : 0;
        const Check* w = worst_check(c.result.checks);
        m << "| [" << c.meta.name << "](#" << c.meta.name << ") | " << status_word(c) << " | " << seconds_text(c.seconds)
          << " | " << ok << "/" << c.result.checks.size() << " | "
          << md_cell(w ? describe_check(*w) : (c.result.skipped ? *c.result.skipped : c.error)) << " |\n";
    }
    for (const CaseRecord& c : r.cases) {
        const fs::path case_dir = o.output_dir / c.meta.name;
        m << "\n<a id=\"" << c.meta.name << "\"></a>\n## " << c.meta.title << "\n\n"
          << "`" << c.meta.name << "`: **" << status_word(c) << "** in " << seconds_text(c.seconds) << " s"
          << (c.meta.quick ? "" : " (full set only)") << ". Reference: " << c.meta.reference << ".\n\n";
        if (c.result.skipped) m << "Skipped: " << *c.result.skipped << "\n\n";
        if (!c.error.empty()) m << "Error: the case threw: `" << md_cell(c.error) << "`\n\n";
        if (!c.result.summary.empty()) m << c.result.summary << "\n\n";
        if (!c.result.checks.empty()) {
            m << checks_table(c.result.checks) << "\n";
        } else if (!c.result.skipped) {
            m << "No checks: a case without checks fails.\n\n";
        }
        for (const fs::path& f : c.result.figures) {
            const std::string link = path_from(figure_path(f, case_dir), o.output_dir);
            m << "![" << f.filename().generic_string() << "](" << link << ")\n\n";
        }
        const fs::path page = pages / (c.meta.name + ".md");
        m << "Teaching page: [" << c.meta.name << ".md](" << (o.source_dir.empty() ? page.generic_string()
                                                                                    : path_from(page, o.output_dir))
          << ")\n";
    }
    return m.str();
}

// The results region of a teaching page: everything between the two markers.
void update_page(const fs::path& page, const CaseRecord& c)
{
    std::ifstream in(page, std::ios::binary);
    if (!in) throw std::runtime_error("no teaching page " + page.string());
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    const auto begin = s.find(page_results_begin), end = s.find(page_results_end);
    if (begin == std::string::npos || end == std::string::npos || end < begin)
        throw std::runtime_error(page.string() + " has no results region: add the lines \"" + page_results_begin +
                                 "\" and \"" + page_results_end + "\"");
    const std::size_t from = begin + std::string(page_results_begin).size();
    std::string region = "\n";   // built up: GCC 12 warns (-Wrestrict, a false alarm) on "\n" + std::string&&
    region += page_results_text(c);
    region += '\n';
    s.replace(from, end - from, region);
    write_file_atomically(page, s);
}

}  // namespace

std::string checks_table(const std::vector<Check>& checks)
{
    std::ostringstream m;
    m << "| quantity | reference | computed | error | error kind | tolerance | passed |\n"
         "|---|---|---|---|---|---|---|\n";
    for (const Check& ch : checks)
        m << "| " << md_cell(ch.quantity) << " | " << md_number(ch.reference) << " | " << md_number(ch.computed)
          << " | " << md_number(ch.error) << " | " << md_cell(ch.error_kind) << " | " << md_number(ch.tolerance)
          << " | " << (ch.passed ? "yes" : "**no**") << " |\n";
    return m.str();
}

std::string page_results_text(const CaseRecord& c)
{
    std::ostringstream m;
    m << "A run of `asphalt-dem verify" << (c.meta.quick ? "" : " --full") << " --only " << c.meta.name << "`, "
      << (c.passed ? "passed" : "FAILED") << ":\n\n";
    if (!c.result.summary.empty()) m << c.result.summary << "\n\n";
    m << checks_table(c.result.checks);
    return m.str();
}

const Check* worst_check(const std::vector<Check>& checks)
{
    const Check* worst = nullptr;
    double worst_score = -1.0;
    for (const Check& c : checks) {
        // failed first; then error / tolerance (a bound has tolerance 0: its margin, negative, counts as 0)
        double score;
        if (!c.passed) score = 2.0 + (std::isfinite(c.error) ? 0.0 : 1.0);
        else if (c.tolerance > 0.0) score = std::min(1.0, std::max(0.0, c.error / c.tolerance));
        else score = 0.0;
        if (score > worst_score) {
            worst_score = score;
            worst = &c;
        }
    }
    return worst;
}

std::string describe_check(const Check& c)
{
    return c.quantity + ": error " + md_number(c.error) + " (" + c.error_kind + "), tolerance " + md_number(c.tolerance)
           + (c.passed ? "" : " FAILED");
}

fs::path default_source_dir() { return fs::path(ADEM_SOURCE_DIR); }

fs::path default_data_dir(const fs::path& source_dir)
{
    if (source_dir.empty()) return {};
    const fs::path data = source_dir / ".." / "shared" / "data";
    std::error_code ec;
    if (fs::is_directory(data, ec)) return fs::weakly_canonical(data, ec);
    return {};
}

SuiteResult run_suite(const std::vector<Case>& cases, const SuiteOptions& options)
{
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    std::vector<const Case*> selected;
    for (const Case& c : cases)
        if ((options.full || c.quick) && (options.only.empty() || c.name.find(options.only) != std::string::npos))
            selected.push_back(&c);
    if (selected.empty())
        throw InputError("asphalt-dem verify", {{"--only", options.only,
                                     "must be part of the name of at least one " + std::string(options.full ? "" : "quick ")
                                         + "case (" + std::to_string(cases.size()) + " cases in the table)"}});

    fs::create_directories(options.output_dir);
    SuiteResult r;
    for (const Case* c : selected) {
        CaseRecord rec;
        rec.meta = Case{c->name, c->title, c->reference, c->quick, {}};
        CaseContext ctx;
        ctx.output_dir = options.output_dir / c->name;
        ctx.source_dir = options.source_dir;
        ctx.data_dir = options.data_dir;
        ctx.full = options.full;
        const auto start = clock::now();
        try {
            std::error_code ec;
            fs::remove_all(ctx.output_dir, ec);   // no stale figures from an earlier run
            fs::create_directories(ctx.output_dir);
            if (!c->run) throw std::logic_error("case has no run function");
            rec.result = c->run(ctx);
        } catch (const std::exception& e) {
            rec.error = e.what();
            if (rec.error.empty()) rec.error = "exception without a message";
        } catch (...) {
            rec.error = "unknown exception";
        }
        rec.seconds = std::chrono::duration<double>(clock::now() - start).count();
        if (!rec.error.empty()) rec.result.skipped.reset();   // a case that threw failed
        bool all = !rec.result.checks.empty();
        for (const Check& ch : rec.result.checks) all = all && ch.passed;
        rec.passed = rec.error.empty() && !rec.result.skipped && all;
        if (rec.result.skipped) ++r.skipped;
        else if (rec.passed) ++r.passed;
        else ++r.failed;
        if (options.progress) {
            char head[96];
            std::snprintf(head, sizeof head, "%-40s %s %7.2f s  ", rec.meta.name.c_str(), status_word(rec), rec.seconds);
            const Check* w = worst_check(rec.result.checks);
            std::cout << head
                      << (rec.result.skipped ? *rec.result.skipped
                          : !rec.error.empty() ? "error: " + rec.error
                          : w ? "worst: " + describe_check(*w)
                              : std::string("no checks"))
                      << std::endl;
        }
        r.cases.push_back(std::move(rec));
    }
    r.seconds = std::chrono::duration<double>(clock::now() - t0).count();
    r.json = options.output_dir / "verification.json";
    r.report = options.output_dir / "report.md";
    write_file_atomically(r.json, json_text(r, options));
    write_file_atomically(r.report, report_text(r, options));
    if (options.update_pages)   // only what ran and passed or failed on its checks, never a skip or a throw
        for (const CaseRecord& c : r.cases)
            if (!c.result.skipped && c.error.empty())
                update_page(options.source_dir / "verification" / "pages" / (c.meta.name + ".md"), c);
    return r;
}

}  // namespace adem::verify
