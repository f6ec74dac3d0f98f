// cases/burgers/burgers_cases.cpp -- the table of the Burger's cases, in reading order: one
// channel (creep, relaxation, ramps, rates, limits, the update's order and stability, extreme
// times), then the bond, a mass on a channel, the point contact and the shipped scenes.
#include "cases/burgers/burgers_cases.hpp"

namespace adem::verify {

std::vector<Case> burgers_cases()
{
    return {
        {"burgers_creep_relaxation", "Creep and relaxation of one Burger's channel: DEM, closed form, CVODE",
         "theory.md §5.2 (C5.1, C5.2)", true, burgers_creep_relaxation},
        {"burgers_ramp_unload", "Ramp and unloading at the same rate; the zero-force time t0",
         "theory.md §5.2 (C5.3, C5.2b t0)", true, burgers_ramp_unload},
        {"burgers_rates_signs", "Relaxation rates and signs of 200 random channels", "theory.md §5.1-5.2 (C5.2b)", true,
         burgers_rates_signs},
        {"burgers_limits", "Limits: standard linear solid, Maxwell, Kelvin as a spring, spring", "theory.md §5.3 (C5.4)",
         true, burgers_limits},
        {"burgers_convergence", "The trapezoidal update: one step is the trapezoidal rule, order 2; a step as one increment, order 1",
         "theory.md §5.4 (C5.5, C5.6)", true, burgers_convergence},
        {"burgers_a_stability", "A-stability: eigenvalues of the update", "theory.md §5.4 (C5.7)", true, burgers_a_stability},
        {"burgers_extremes", "Extremes of tau/dt from 1e-4 to 1e8", "theory.md §5.5 (C5.8)", true, burgers_extremes},
        {"burgers_bond_channels", "Modified Burger's bond: fibre disk = four channels; elastic limit = parallel bond",
         "theory.md §6.1-6.2 (C6.1, C6.2)", true, burgers_bond_channels},
        {"burgers_bond_bending_creep", "Bending creep of a free ball on a Burger's bond, within the damping lag",
         "theory.md §6.4, §7.4 (C6.3)", true, burgers_bond_bending_creep},
        {"burgers_bond_rate_breakage", "Rate-dependent breakage of a Burger's bond", "theory.md §6.4 (C6.4)", true,
         burgers_bond_rate_breakage},
        {"burgers_mass_stability", "A mass on a Burger's channel: spectral radius at most 1", "theory.md §7.3 (C7.4)", true,
         burgers_mass_stability},
        {"burgers_point_contact", "Burger's point contact: elastic limit = linear contact; constant approach F = v Phi",
         "theory.md §5.2, §6.2; laws/burgers_contact.hpp", true, burgers_point_contact},
        {"burgers_scene_creep", "Shipped scene two_ball_burgers_creep.toml against F0 J(t)", "theory.md §5.2, §6 (C5.1)",
         true, burgers_scene_creep},
        {"burgers_scene_rate", "Shipped scene two_ball_burgers_rate.toml against v Phi and t0", "theory.md §5.2, §6 (C5.3)",
         true, burgers_scene_rate},
    };
}

}  // namespace adem::verify
