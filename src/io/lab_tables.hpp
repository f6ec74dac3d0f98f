// io/lab_tables.hpp -- measured laboratory curves from CSV files, and their figures.
//
// File format (comma-separated, one header line, then one line per point):
//   # source: FHWA TFHRC, DSR sweep of ... (required: where the numbers come from)
//   # any other comment line
//   strain [-],stress [MPa]
//   0.0001,0.21
// Each header cell is "name [unit]"; the suffix form "name_unit" is also read
// ("G_star_abs_Pa", "angular_frequency_rad_per_s", "temperature_C": "_per_" reads "/").
// Units are those of lab/lab_curves.hpp (find_unit); values are converted to SI. Blank
// lines and lines starting with '#' are skipped. A file without a "# source:" line is
// rejected unless the caller states the provenance (ReadLabOptions::source, e.g. from the
// data folder's README, for a file that records it in prose); the file's own line wins.
//
// Every problem is reported at once as adem::InputError: the file, "line L, column C
// (header)", the value, and what is allowed: a non-numeric value, an unknown or missing
// unit, a missing source line, a row with the wrong number of fields, x not strictly
// increasing (strain of a stress-strain curve, time, frequency within one temperature),
// fewer than 2 points, a missing column of the dimension the kind needs.
#pragma once
#include "lab/lab_curves.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace adem {

struct LabColumn {
    std::string header;   // as written
    std::string name;     // without the unit
    std::string unit;     // as written ("MPa")
    UnitInfo unit_info;
    std::vector<double> values;   // SI
};

struct LabTable {
    std::string path;
    std::string source;                 // the "# source:" text (or ReadLabOptions::source)
    std::vector<std::string> comments;  // every comment line, without '#'
    std::vector<LabColumn> columns;
    std::vector<int> lines;             // file line of each row (1-based)
};

struct ReadLabOptions {
    std::string source;   // provenance when the file has no "# source:" line; empty: required
};

LabTable read_lab_table(const std::filesystem::path& path, const ReadLabOptions& options = {});

// x, y by kind: stress-strain = (strain, stress), strain-time = (time, strain),
// stress-time = (time, stress); the first column of each dimension is used.
LabCurve read_lab_curve(const std::filesystem::path& path, CurveKind kind, const ReadLabOptions& options = {});

// Columns: frequency (Hz or rad/s), a stress column named like G*/G_star (shear) or
// E*/E_star (uniaxial), phase angle; an optional temperature column groups the rows into
// sweeps (in the order of first appearance).
DynamicModulusData read_dynamic_modulus(const std::filesystem::path& path, const ReadLabOptions& options = {});

// Writes a curve file in the format above (values %.17g), .partial then renamed.
void write_lab_csv(const std::filesystem::path& path, const std::string& source,
                   const std::vector<std::string>& headers, const std::vector<std::vector<double>>& columns);

// Overlay of a measured and a simulated curve with the common range of the alignment
// (stress in MPa, strain in %, time in s), RMSE and peak errors in the title.
void plot_alignment(const std::filesystem::path& png, const LabCurve& measured, const LabCurve& simulated,
                    const CurveAlignment& alignment);

}  // namespace adem
