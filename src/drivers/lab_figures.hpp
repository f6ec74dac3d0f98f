// drivers/lab_figures.hpp -- the figures of a laboratory run and of a study, described
// (io/plots.hpp PlotSpec) before they are drawn, so a test can read what a figure says.
//
// Every axis names its quantity and unit (quantity_of(): "Kelvin modulus E2 of the bonds [Pa]",
// never a key path); a study's parameter spanning a decade or more is a log axis; seed scatter
// is the mean with error bars of one standard deviation, n stated in the legend; a parameter
// whose values are names (a strength distribution) is a categorical axis with points only; a
// time-scaled scene (scene.time_scale) says so in the title.
#pragma once
#include "io/plots.hpp"
#include "io/scene.hpp"
#include "io/study_file.hpp"
#include "io/study_table.hpp"

#include <string>
#include <vector>

namespace adem {

// A uniaxial test: axial stress against axial strain (loading, unloading) and radial strain
// (plotted negative); a creep test: axial strain against time from the end of the ramp.
PlotSpec lab_test_figure(const Scene& s, const LabTest& test, const std::vector<LabRecord>& records);

// The study quantities drawn against the parameter, as STEM_TEST_QUANTITY.png.
inline const std::vector<std::string>& study_figure_quantities()
{
    static const std::vector<std::string> q{"youngs_modulus", "poisson_ratio", "peak_stress", "strain_at_end",
                                            "broken_tension"};
    return q;
}

struct StudyFigure {
    std::string test, quantity;
    PlotSpec spec;
};

// One figure per (test, quantity of study_figure_quantities()) in rows, in table order.
std::vector<StudyFigure> study_figures(const Study& study, const std::vector<StudyRow>& rows);

}  // namespace adem
