// drivers/paper.hpp -- the paper-comparison figures (`asphalt-dem paper [--quick] [-o DIR]`).
//
// run_paper runs every study of options.studies_dir (*.toml, sorted by name) with its
// output under DIR/studies (drivers/study.hpp), then writes into DIR:
//   study_NAME.png            the study's uniaxial Young's modulus against its parameter
//   study_NAME_QUANTITY.png   a second figure where it is the study's point (paper_study_figures)
//   stress_strain_speeds.png  loading_speed: stress-strain curves (first seed), one per strain rate
//   breakage_over_time.png    loading_speed: broken bonds against axial strain, one per strain rate
//   creep_curves.png          creep_stress: axial strain against time, one per creep stress
//   figures.md                each figure, what it shows and its source run
// Every file is written .partial and renamed when complete.
#pragma once
#include "io/history.hpp"
#include "io/plots.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace adem {

// One curve of an overlay: the series title and the history it is read from.
struct CurveSource {
    std::string title;
    std::filesystem::path csv;
};

// One series per source: (x_column, y_column) of every history row.
PlotSpec history_overlay(const std::vector<CurveSource>& sources, const std::string& x_column,
                         const std::string& y_column);
// axial_strain [-] vs axial_stress [MPa].
PlotSpec stress_strain_overlay(const std::vector<CurveSource>& sources);
// time [ms] vs axial_strain [-].
PlotSpec creep_overlay(const std::vector<CurveSource>& sources);
// axial_strain [-] vs bonds_broken [-].
PlotSpec breakage_overlay(const std::vector<CurveSource>& sources);

// The study quantities (uniaxial test) copied as figures for study NAME: youngs_modulus
// first, then the study's own point (e.g. poisson_ratio for stiffness_ratio), as TEST_QUANTITY.
std::vector<std::string> paper_study_figures(const std::string& study_name);

struct PaperFigure {
    std::string file;     // name inside DIR
    std::string shows;    // one line
    std::string source;   // the study / runs it is drawn from
};

// DIR/figures.md (.partial, renamed).
void write_figures_md(const std::filesystem::path& path, const std::vector<PaperFigure>& figures, bool quick);

struct PaperOptions {
    std::filesystem::path studies_dir = "paper/studies";
    std::filesystem::path output_dir = "results/paper";
    bool quick = false;
    bool quiet = false;
    unsigned jobs = 1;   // variants of a study run at once (drivers/study.hpp); the results do not depend on it
};

struct PaperResult {
    std::vector<PaperFigure> figures;
    std::filesystem::path figures_md;
    double wall_seconds = 0.0;
};

PaperResult run_paper(const PaperOptions& options);

}  // namespace adem
