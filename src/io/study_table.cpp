// io/study_table.cpp -- see study_table.hpp.
#include "io/study_table.hpp"

#include "core/provenance.hpp"
#include "io/csv.hpp"
#include "io/hdf5_file.hpp"

#include <limits>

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
    const fs::path partial = path.string() + ".partial";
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
}

}  // namespace adem
