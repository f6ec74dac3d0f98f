// verification/cases/continuum/continuum_cases.hpp -- the continuum group of `asphalt-dem
// verify`: the elastic micromechanics (theory.md §8: C8.1 the affine algebra, C8.2 the Voigt
// trends of an elastic bonded specimen) and the continuum check (theory.md §9: C9.1 CVODE
// against the closed forms, C9.2 network creep with one channel shape and the mixed case, and
// the coupled check of a graded Burger's specimen against the homogeneous Burger's continuum,
// fitted and affine-predicted). One case per file beside this one (CASE.cpp for
// continuum_CASE); a --full refinement runs its quick case's program at another size.
#pragma once
#include "suite/case.hpp"

#include <vector>

namespace adem::verify {

// The cases in reading order, with their names, titles, references and quick flags.
std::vector<Case> continuum_cases();

CaseResult continuum_cvode_closed_form(const CaseContext& ctx);
CaseResult continuum_voigt_algebra(const CaseContext& ctx);
CaseResult continuum_voigt_trends(const CaseContext& ctx);
CaseResult continuum_voigt_trends_full(const CaseContext& ctx);
CaseResult continuum_network_creep(const CaseContext& ctx);
CaseResult continuum_network_creep_full(const CaseContext& ctx);
CaseResult continuum_coupled(const CaseContext& ctx);
CaseResult continuum_coupled_refined(const CaseContext& ctx);

// The program of continuum_voigt_trends (voigt_trends.cpp) for a specimen of a given size.
struct VoigtTrendsSize {
    double mould = 0.0;            // mould diameter and height [m]
    double solid_fraction = 0.0;   // packing target [-]
    std::vector<double> ratios;    // n = k_n / k_s, increasing [-]
};
CaseResult voigt_trends_at(const CaseContext& ctx, const VoigtTrendsSize& size);

// The program of continuum_network_creep (network_creep.cpp) for a block and a time step.
struct NetworkCreepSize {
    int cells_z = 0;                  // FCC cells along the load axis (2 x 2 across) [-]
    double steps_per_tau_k = 0.0;     // time steps per tau_k at the coarse level [-]
    double hold_in_tau_m = 0.0;       // the run ends at this many tau_m [-]
};
CaseResult network_creep_at(const CaseContext& ctx, const NetworkCreepSize& size);

// The program of continuum_coupled (coupled.cpp) for a specimen of a given size and step.
struct CoupledSize {
    double mould = 0.0;                 // mould diameter and height [m]
    double solid_fraction = 0.0;        // packing target [-]
    double time_step_factor = 1.0;      // times the scene's run.dt_safety [-]
};
CaseResult coupled_at(const CaseContext& ctx, const CoupledSize& size);

}  // namespace adem::verify
