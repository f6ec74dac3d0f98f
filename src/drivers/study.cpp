// drivers/study.cpp -- see study.hpp.
#include "drivers/study.hpp"

#include "drivers/lab_figures.hpp"
#include "drivers/lab_run.hpp"
#include "io/csv.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>

namespace adem {

namespace fs = std::filesystem;

namespace {

std::uint64_t fnv1a(const std::string& s)
{
    std::uint64_t h = 14695981039346656037ull;
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    return h;
}

bool wall_clock(const std::string& quantity)
{
    return quantity == "seconds" || quantity == "packing_seconds" || quantity == "prepare_seconds";
}

// The specimen's rows (packing, bonds) beside a shared specimen file, replayed on reuse.
void save_specimen_rows(const fs::path& path, const std::vector<LabSummaryRow>& rows)
{
    std::vector<std::vector<std::string>> cells;
    for (const LabSummaryRow& r : rows)
        if (r.test == "specimen") cells.push_back({r.quantity, format_number(r.value), r.unit});
    write_csv(path, {"quantity", "value", "unit"}, cells);
}

std::vector<LabSummaryRow> load_specimen_rows(const fs::path& path)
{
    const CsvTable t = read_csv(path);
    std::vector<LabSummaryRow> rows;
    for (std::size_t k = 0; k < t.rows.size(); ++k) {
        const auto& c = t.rows[k];
        double v = 0.0;
        if (c.size() != 3 || !parse_csv_number(c[1], t.decimal_comma, v))
            throw InputError(path.string(), {{"line " + std::to_string(t.lines[k]), "",
                                              "a row quantity,value,unit (the file is written by asphalt-dem study)"}});
        rows.push_back({"specimen", c[0], v, c[2]});
    }
    return rows;
}

// One figure per quantity of interest present in the table (drivers/lab_figures.hpp).
std::vector<fs::path> plot_study(const fs::path& dir, const std::string& stem, const Study& study,
                                 const std::vector<StudyRow>& rows)
{
    std::vector<fs::path> out;
    for (const StudyFigure& f : study_figures(study, rows)) {
        const fs::path png = dir / (stem + "_" + f.test + "_" + f.quantity + ".png");
        if (plot_lines(png, f.spec)) out.push_back(png);
        else std::cerr << "no figure " << png.filename().string() << ": no finite " << f.quantity << " in the table\n";
    }
    return out;
}

}  // namespace

StudyResult run_study(const Study& study, const RunOptions& options, bool keep_going)
{
    const auto start = std::chrono::steady_clock::now();
    const fs::path dir = options.output_directory.empty() ? study.output_directory : options.output_directory;
    const std::string stem = study.name + (study.quick ? "_quick" : "");
    const fs::path root = dir / stem;
    fs::create_directories(root / "specimens");
    StudyResult result;
    for (std::size_t k = 0; k < study.variants.size(); ++k) {
        const StudyVariant& v = study.variants[k];
        Scene scene = v.scene;
        char hash[17];
        std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(fnv1a(scene.specimen_fingerprint)));
        const fs::path specimen = root / "specimens" / ("specimen_" + std::string(hash) + ".h5");
        const fs::path specimen_rows = root / "specimens" / ("specimen_" + std::string(hash) + ".csv");
        scene.specimen_file = specimen.string();
        RunOptions o = options;
        o.output_directory = root / ("value_" + std::to_string(v.value_index) + "_seed_" + std::to_string(v.seed));
        o.verbose = false;
        const std::string variant = "variant " + std::to_string(k + 1) + "/" + std::to_string(study.variants.size())
                                    + ": " + study.parameter + " = " + v.value_text + ", seed " + std::to_string(v.seed);
        // The variant's own line, ended before its runs show their progress line (stderr, rewritten in place).
        if (options.verbose) std::cout << variant << std::endl;
        LabRunSummary r;
        try {
            r = run_lab_scene(scene, o);
        } catch (const std::exception& e) {
            std::cerr << variant << ": failed: " << e.what() << '\n';
            if (!keep_going) throw;
            result.rows.push_back({v.value_text, v.value_number, v.seed, "", "", std::numeric_limits<double>::quiet_NaN(),
                                   "", "failed", e.what()});
            ++result.failed;
            continue;
        }
        std::vector<LabSummaryRow> rows;   // the specimen's rows, made now or saved when it was made
        if (r.specimen_reused) {
            if (fs::exists(specimen_rows)) rows = load_specimen_rows(specimen_rows);
        } else {
            save_specimen_rows(specimen_rows, r.rows);
        }
        for (const LabSummaryRow& x : r.rows)
            if (!r.specimen_reused || x.test != "specimen") rows.push_back(x);
        for (const LabSummaryRow& x : rows)
            if (!wall_clock(x.quantity))
                result.rows.push_back({v.value_text, v.value_number, v.seed, x.test, x.quantity, x.value, x.unit, "ok", ""});
        if (options.verbose)
            std::cout << "  " << (r.specimen_reused ? "specimen reused, " : "specimen made, ") << r.wall_seconds << " s\n";
    }
    result.csv = dir / (stem + ".csv");
    result.h5 = dir / (stem + ".h5");
    write_study_csv(result.csv, study, result.rows);
    write_study_h5(result.h5, study, result.rows);
    result.figures = plot_study(dir, stem, study, result.rows);
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace adem
