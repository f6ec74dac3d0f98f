// drivers/paper.cpp -- see paper.hpp.
#include "drivers/paper.hpp"

#include "drivers/study.hpp"
#include "io/text_file.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace adem {

namespace fs = std::filesystem;

PlotSpec history_overlay(const std::vector<CurveSource>& sources, const std::string& x_column, const std::string& y_column)
{
    PlotSpec p;
    for (const CurveSource& src : sources) {
        const History t = read_history_csv(src.csv);
        const std::size_t ix = t.column(x_column), iy = t.column(y_column);
        PlotSeries s;
        s.title = src.title;
        for (const auto& r : t.rows) s.points.emplace_back(r[ix], r[iy]);
        p.series.push_back(std::move(s));
    }
    return p;
}

PlotSpec stress_strain_overlay(const std::vector<CurveSource>& sources)
{
    PlotSpec p = history_overlay(sources, "axial_strain", "axial_stress");
    p.title = "uniaxial loading and unloading at several strain rates";
    p.x_label = "axial strain [-]";
    p.y_label = "axial stress [MPa]";
    p.y_scale = 1e-6;
    return p;
}

PlotSpec creep_overlay(const std::vector<CurveSource>& sources)
{
    PlotSpec p = history_overlay(sources, "time", "axial_strain");
    p.title = "creep: axial strain under a constant axial stress";
    p.x_label = "time from the end of the stress ramp [ms]";
    p.y_label = "axial strain [-]";
    p.x_scale = 1e3;
    return p;
}

namespace {
std::string short_count(double v)
{
    std::ostringstream s;
    s << static_cast<long long>(v);
    return s.str();
}
}  // namespace

PlotSpec breakage_overlay(const std::vector<CurveSource>& sources)
{
    PlotSpec p = history_overlay(sources, "axial_strain", "bonds_broken");
    p.title = "bond breakage during uniaxial loading and unloading";
    p.x_label = "axial strain [-]";
    p.y_label = "broken bonds [-]";
    bool any = false;
    for (PlotSeries& s : p.series) {
        const double last = s.points.empty() ? 0.0 : s.points.back().second;
        any = any || last > 0.0;
        s.title += " (" + short_count(last) + " broken)";
    }
    if (!any) p.title += ": no bond broke in these runs";
    return p;
}

std::vector<std::string> paper_study_figures(const std::string& study_name)
{
    std::vector<std::string> f{"uniaxial_youngs_modulus"};
    if (study_name == "stiffness_ratio") f.push_back("uniaxial_poisson_ratio");
    if (study_name == "bond_strength" || study_name == "radius_multiplier" || study_name == "loading_speed")
        f.push_back("uniaxial_peak_stress");
    if (study_name == "creep_stress") f.push_back("creep_strain_at_end");
    return f;
}

namespace {

void copy_figure(const fs::path& from, const fs::path& to)
{
    const fs::path partial = to.string() + ".partial";
    fs::copy_file(from, partial, fs::copy_options::overwrite_existing);
    fs::rename(partial, to);
}

// The history CSV of `test` in a variant's run directory (STEM_TEST.csv).
fs::path history_csv(const fs::path& run_dir, const std::string& test)
{
    for (const auto& e : fs::directory_iterator(run_dir)) {
        const std::string n = e.path().filename().string();
        const std::string tail = "_" + test + ".csv";
        if (n.size() > tail.size() && n.compare(n.size() - tail.size(), tail.size(), tail) == 0) return e.path();
    }
    throw std::runtime_error("no *_" + test + ".csv in " + run_dir.string());
}

std::string short_number(double v)
{
    std::ostringstream s;
    s.precision(3);
    s << v;
    return s.str();
}

// The first seed's runs of a study, one curve per value.
std::vector<CurveSource> first_seed_curves(const Study& st, const fs::path& studies_out, const std::string& test,
                                           const std::string& prefix, const std::string& unit, double scale)
{
    std::vector<CurveSource> out;
    if (st.variants.empty()) return out;
    const std::uint64_t seed = st.variants.front().seed;
    const std::string stem = st.name + (st.quick ? "_quick" : "");
    for (const StudyVariant& v : st.variants) {
        if (v.seed != seed) continue;
        const fs::path dir = studies_out / stem / ("value_" + std::to_string(v.value_index) + "_seed_" + std::to_string(seed));
        const std::string value = v.value_number ? short_number(*v.value_number * scale) : v.value_label;
        out.push_back({prefix + value + unit, history_csv(dir, test)});
    }
    return out;
}

// Draws one overlay; a figure without a point is not written, and the reason is printed.
bool draw(const fs::path& png, const PlotSpec& spec, const std::string& why_empty)
{
    if (plot_lines(png, spec)) return true;
    std::cerr << "paper: no " << png.filename().string() << ": " << why_empty << "\n";
    return false;
}

}  // namespace

void write_figures_md(const fs::path& path, const std::vector<PaperFigure>& figures, bool quick)
{
    std::ostringstream s;
    s << "# Paper-comparison figures" << (quick ? " (quick)" : "") << "\n\n"
      << "Written by `asphalt-dem paper" << (quick ? " --quick" : "") << "`; the study runs are in studies/.\n\n"
      << "| figure | what it shows | source |\n|---|---|---|\n";
    for (const PaperFigure& f : figures) s << "| " << f.file << " | " << f.shows << " | " << f.source << " |\n";
    write_file_atomically(path, s.str());
}

PaperResult run_paper(const PaperOptions& options)
{
    const auto start = std::chrono::steady_clock::now();
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(options.studies_dir))
        if (e.path().extension() == ".toml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) throw std::runtime_error("no study file (*.toml) in " + options.studies_dir.string());

    // Every study is read (and validated) before anything runs.
    std::vector<Study> studies;
    for (const fs::path& f : files) studies.push_back(read_study(f.string(), options.quick));

    const fs::path dir = options.output_dir;
    const fs::path studies_out = dir / "studies";
    fs::create_directories(studies_out);
    RunOptions run;
    run.output_directory = studies_out;
    PaperResult result;
    const Study* loading = nullptr;
    const Study* creep = nullptr;
    for (const Study& st : studies) {
        if (!options.quiet) std::cout << "study " << st.name << ": " << st.variants.size() << " variant(s)\n" << std::flush;
        StudyOptions so;
        so.jobs = options.jobs;
        const StudyResult r = run_study(st, run, so);
        const std::string stem = st.name + (st.quick ? "_quick" : "");
        for (const std::string& q : paper_study_figures(st.name)) {
            const fs::path from = studies_out / (stem + "_" + q + ".png");
            if (std::find(r.figures.begin(), r.figures.end(), from) == r.figures.end()) {
                std::cerr << "paper: study " << st.name << " wrote no " << from.filename().string() << ", skipped\n";
                continue;
            }
            const bool first = q == "uniaxial_youngs_modulus";
            const std::string name = "study_" + st.name + (first ? "" : "_" + q.substr(q.find('_') + 1)) + ".png";
            copy_figure(from, dir / name);
            const std::string test = q.substr(0, q.find('_')), quantity = q.substr(q.find('_') + 1);
            result.figures.push_back({name, test + " " + quantity + " against " + st.parameter + " (mean ± standard deviation over seeds)",
                                      "study " + st.name + ", studies/" + stem + ".csv"});
        }
        if (st.name == "loading_speed") loading = &st;
        if (st.name == "creep_stress") creep = &st;
    }

    if (loading) {
        const std::string stem = loading->name + (loading->quick ? "_quick" : "");
        const std::vector<CurveSource> c = first_seed_curves(*loading, studies_out, "uniaxial", "", " /s", 1.0);
        const std::string source = "study loading_speed, first seed: studies/" + stem + "/value_*_seed_*/*_uniaxial.csv";
        PlotSpec ss = stress_strain_overlay(c);
        ss.note = time_scaling_note(loading->variants.front().scene.time_scale);
        if (draw(dir / "stress_strain_speeds.png", ss, "the uniaxial histories have no row"))
            result.figures.push_back({"stress_strain_speeds.png",
                                      "axial stress against axial strain, loading then unloading, one curve per strain rate",
                                      source});
        PlotSpec b = breakage_overlay(c);
        b.note = ss.note;
        if (draw(dir / "breakage_over_time.png", b, "the uniaxial histories have no row"))
            result.figures.push_back({"breakage_over_time.png",
                                      "broken bonds against axial strain (not time: the rates differ tenfold), one curve "
                                      "per strain rate",
                                      source});
    } else {
        std::cerr << "paper: no loading_speed study in " << options.studies_dir.string()
                  << ": no stress_strain_speeds.png, breakage_over_time.png\n";
    }
    if (creep) {
        const std::string stem = creep->name + (creep->quick ? "_quick" : "");
        PlotSpec p = creep_overlay(first_seed_curves(*creep, studies_out, "creep", "", " kPa", 1e-3));
        p.note = time_scaling_note(creep->variants.front().scene.time_scale);
        if (draw(dir / "creep_curves.png", p, "the creep histories have no row"))
            result.figures.push_back({"creep_curves.png",
                                      "axial strain against time under each creep stress (ramp, then held)",
                                      "study creep_stress, first seed: studies/" + stem + "/value_*_seed_*/*_creep.csv"});
    } else {
        std::cerr << "paper: no creep_stress study in " << options.studies_dir.string() << ": no creep_curves.png\n";
    }

    result.figures_md = dir / "figures.md";
    write_figures_md(result.figures_md, result.figures, options.quick);
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace adem
