// verification/cases/laboratory/laboratory_support.hpp -- what the laboratory cases share: the
// figures of a set of dynamic-modulus sweeps with their Burger's fits.
#pragma once
#include "suite/case.hpp"

#include "lab/lab_curves.hpp"

#include <numbers>
#include <string>
#include <vector>

namespace adem::verify {

constexpr double deg = std::numbers::pi / 180.0;   // one degree [rad]

// Two figures, ctx.output_dir/STEM_modulus.png (log10 |G*| against log10 omega) and
// STEM_phase.png (the phase angle in degrees): each sweep's points and its fit's curve in
// one colour, a pair per sweep (fits[k] belongs to sweeps[k]). `what` opens both titles.
void plot_sweeps(const CaseContext& ctx, CaseResult& r, const std::string& stem, const std::string& what,
                 const std::vector<DynamicModulusSweep>& sweeps, const std::vector<BurgersSweepFit>& fits);

}  // namespace adem::verify
