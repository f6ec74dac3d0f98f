// io/study_table.cpp -- see study_table.hpp.
#include "io/study_table.hpp"

#include "core/provenance.hpp"
#include "io/csv.hpp"
#include "io/hdf5_file.hpp"
#include "io/output_files.hpp"

#include <charconv>
#include <limits>
#include <map>

namespace adem {

namespace fs = std::filesystem;

void write_study_csv(const fs::path& path, const Study& study, const std::vector<StudyRow>& rows)
{
    std::vector<std::vector<std::string>> cells;
    for (const StudyRow& r : rows)
        cells.push_back({study.name, study.parameter, r.parameter_value,
                         r.parameter_number ? format_number(*r.parameter_number) : "", std::to_string(r.seed), r.test,
                         r.quantity, format_number(r.value), r.unit, r.status, r.error});
    write_csv(path,
              {"study", "parameter", "parameter_value", "parameter_number", "seed", "test", "quantity", "value", "unit",
               "status", "error"},
              cells);
}

void write_study_h5(const fs::path& path, const Study& study, const std::vector<StudyRow>& rows)
{
    const fs::path partial = partial_path(path);
    std::vector<std::string> col_study, col_parameter, col_text, col_test, col_quantity, col_unit, col_status, col_error;
    std::vector<double> col_number, col_value;
    std::vector<std::int64_t> col_seed;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const StudyRow& r : rows) {
        col_study.push_back(study.name);
        col_parameter.push_back(study.parameter);
        col_text.push_back(r.parameter_value);
        col_number.push_back(r.parameter_number.value_or(nan));
        col_seed.push_back(static_cast<std::int64_t>(r.seed));
        col_test.push_back(r.test);
        col_quantity.push_back(r.quantity);
        col_value.push_back(r.value);
        col_unit.push_back(r.unit);
        col_status.push_back(r.status);
        col_error.push_back(r.error);
    }
    const std::vector<hsize_t> dims{rows.size()};
    run_files::writing(partial, path);
    try {
        h5::Id file = h5::create_file(partial);
        h5::write_attribute(file.get(), "program", std::string("asphalt-dem"));
        h5::write_attribute(file.get(), "version", std::string(program_version()));
        h5::write_attribute(file.get(), "commit", std::string(build_commit()));
        h5::write_attribute(file.get(), "study_path", study.path);
        h5::write_attribute(file.get(), "study_text", study.text);
        {
            h5::Id g = h5::create_group(file.get(), "table", true);
            h5::write_strings(g.get(), "study", col_study);
            h5::write_strings(g.get(), "parameter", col_parameter);
            h5::write_strings(g.get(), "parameter_value", col_text);
            h5::write_dataset<double>(g.get(), "parameter_number", col_number, dims);
            h5::write_dataset<std::int64_t>(g.get(), "seed", col_seed, dims);
            h5::write_strings(g.get(), "test", col_test);
            h5::write_strings(g.get(), "quantity", col_quantity);
            h5::write_dataset<double>(g.get(), "value", col_value, dims);
            h5::write_strings(g.get(), "unit", col_unit);
            h5::write_strings(g.get(), "status", col_status);
            h5::write_strings(g.get(), "error", col_error);
            g.close("H5Gclose", "/table");
        }
        h5::close_file(file, partial);
        fs::rename(partial, path);
    } catch (...) {
        std::error_code ec;
        fs::remove(partial, ec);
        run_files::done(partial);
        throw;
    }
    run_files::done(partial);
}

// ---- Shards ----------------------------------------------------------------------------

namespace {

// A whole number in the cell, no sign, no spaces.
template <class Unsigned>
bool whole_number(const std::string& text, Unsigned& out)
{
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return ec == std::errc() && end == text.data() + text.size() && !text.empty();
}

// Shortest round-trip text back to its double; nan and inf too (a failed variant's value).
bool exact_number(const std::string& text, double& out)
{
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return ec == std::errc() && end == text.data() + text.size() && !text.empty();
}

const std::vector<std::string> shard_header = {"variant", "parameter_value", "parameter_number", "seed", "test",
                                               "quantity", "value", "unit", "status", "error"};

}  // namespace

std::optional<StudyShard> parse_shard(const std::string& text)
{
    const std::size_t slash = text.find('/');
    StudyShard s;
    if (slash == std::string::npos || !whole_number(text.substr(0, slash), s.k)
        || !whole_number(text.substr(slash + 1), s.n) || s.k < 1 || s.k > s.n)
        return std::nullopt;
    return s;
}

std::string shard_file_name(const std::string& stem, StudyShard shard)
{
    return stem + ".shard-" + std::to_string(shard.k) + "-of-" + std::to_string(shard.n) + ".csv";
}

ShardStamp shard_stamp(const Study& study)
{
    ShardStamp st;
    Fnv1a64 text;
    text.add(study.text.data(), study.text.size());
    st.study_checksum = text.hex();
    Fnv1a64 variants;
    for (const StudyVariant& v : study.variants) variants.add(v.scene.text.c_str(), v.scene.text.size() + 1);
    st.variants_checksum = variants.hex();
    st.variants = study.variants.size();
    st.version = program_version();
    st.commit = build_commit();
    st.build = build_description();
    return st;
}

void write_study_shard(const fs::path& path, const Study& study, StudyShard shard, const std::vector<StudyRow>& rows)
{
    const ShardStamp st = shard_stamp(study);
    const std::vector<std::string> comments = {
        "asphalt-dem study shard",
        "format_version 1",
        "study " + study.name,
        "shard " + std::to_string(shard.k) + " of " + std::to_string(shard.n),
        "variants " + std::to_string(st.variants),
        "rows " + std::to_string(rows.size()),
        "study_fnv1a64 " + st.study_checksum,
        "variants_fnv1a64 " + st.variants_checksum,
        "version " + st.version,
        "commit " + st.commit,
        "build " + st.build};
    std::vector<std::vector<std::string>> cells;
    for (const StudyRow& r : rows)
        cells.push_back({std::to_string(r.variant), r.parameter_value,
                         r.parameter_number ? format_number(*r.parameter_number) : "", std::to_string(r.seed), r.test,
                         r.quantity, format_number(r.value), r.unit, r.status, r.error});
    write_csv(path, shard_header, cells, comments);
}

StudyShardFile read_study_shard(const fs::path& path)
{
    const CsvTable t = read_csv(path);
    const std::string allowed = "a study shard file, as `asphalt-dem study FILE --shard K/N` writes it";
    if (t.comments.empty() || t.comments[0] != "asphalt-dem study shard")
        throw InputError(path.string(), {{"(file)", "", "is not " + allowed}});
    std::map<std::string, std::string> field;
    for (const std::string& c : t.comments) {
        const std::size_t space = c.find(' ');
        if (space != std::string::npos) field[c.substr(0, space)] = c.substr(space + 1);
    }
    if (field["format_version"] != "1")
        throw InputError(path.string(), {{"format_version", field["format_version"],
                                          "must be 1 (" + allowed + " by this version)"}});
    const auto need = [&](const std::string& key) -> const std::string& {
        if (field[key].empty())
            throw InputError(path.string(), {{key, "", "is missing: the file is damaged (" + allowed + ")"}});
        return field[key];
    };
    StudyShardFile f;
    f.study = need("study");
    const std::string& shard = need("shard");
    const std::size_t of = shard.find(" of ");
    const std::optional<StudyShard> s =
        of == std::string::npos ? std::nullopt : parse_shard(shard.substr(0, of) + "/" + shard.substr(of + 4));
    if (!s) throw InputError(path.string(), {{"shard", shard, "must be \"K of N\" with 1 <= K <= N"}});
    f.shard = *s;
    std::size_t rows = 0;
    if (!whole_number(need("variants"), f.stamp.variants))
        throw InputError(path.string(), {{"variants", field["variants"], "must be a whole number"}});
    if (!whole_number(need("rows"), rows))
        throw InputError(path.string(), {{"rows", field["rows"], "must be a whole number"}});
    f.stamp.study_checksum = need("study_fnv1a64");
    f.stamp.variants_checksum = need("variants_fnv1a64");
    f.stamp.version = need("version");
    f.stamp.commit = need("commit");
    f.stamp.build = need("build");
    if (t.header != shard_header) {
        std::string header;
        for (const std::string& c : shard_header) header += (header.empty() ? "" : ",") + c;
        throw InputError(path.string(), {{"line " + std::to_string(t.header_line), "", "must be the header " + header}});
    }
    if (t.rows.size() != rows)
        throw InputError(path.string(), {{"rows", field["rows"], "the file holds " + std::to_string(t.rows.size()) +
                                                                     " rows: it is cut or damaged"}});
    for (std::size_t k = 0; k < t.rows.size(); ++k) {
        const auto& c = t.rows[k];
        StudyRow r;
        double number = 0.0;
        const bool ok = c.size() == shard_header.size() && whole_number(c[0], r.variant) && r.variant < f.stamp.variants
                        && (c[2].empty() || exact_number(c[2], number)) && whole_number(c[3], r.seed)
                        && exact_number(c[6], r.value) && (c[8] == "ok" || c[8] == "failed");
        if (!ok)
            throw InputError(path.string(), {{"line " + std::to_string(t.lines[k]), "",
                                              "must be a row of " + std::to_string(shard_header.size()) +
                                                  " cells: variant < " + std::to_string(f.stamp.variants) +
                                                  ", numbers, status ok or failed (" + allowed + ")"}});
        r.parameter_value = c[1];
        if (!c[2].empty()) r.parameter_number = number;
        r.test = c[4];
        r.quantity = c[5];
        r.unit = c[7];
        r.status = c[8];
        r.error = c[9];
        f.rows.push_back(std::move(r));
    }
    return f;
}

}  // namespace adem
