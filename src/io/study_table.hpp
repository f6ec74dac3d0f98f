// io/study_table.hpp -- the tidy table of a study (drivers/study.hpp): one row per
// (value, seed, test, quantity), as CSV and as HDF5 (one 1-D dataset per column in /table).
#pragma once
#include "io/study_file.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace adem {

struct StudyRow {
    std::string parameter_value;
    std::optional<double> parameter_number;
    std::uint64_t seed = 0;
    std::string test, quantity;
    double value = 0.0;
    std::string unit;
    std::string status = "ok";   // "failed": the variant stopped with `error` (study --keep-going); one row, no test
    std::string error;
};

// study,parameter,parameter_value,parameter_number,seed,test,quantity,value,unit,status,error
// (.partial, renamed).
void write_study_csv(const std::filesystem::path& path, const Study& study, const std::vector<StudyRow>& rows);
// The same columns in /table (strings; parameter_number and value doubles, NaN = not a
// number; seed int64), the study file's text as attribute study_text (.partial, renamed).
void write_study_h5(const std::filesystem::path& path, const Study& study, const std::vector<StudyRow>& rows);

}  // namespace adem
