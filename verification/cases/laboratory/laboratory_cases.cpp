// verification/cases/laboratory/laboratory_cases.cpp -- the table of the laboratory group, in
// reading order (see laboratory_cases.hpp).
#include "cases/laboratory/laboratory_cases.hpp"

namespace adem::verify {

std::vector<Case> laboratory_cases()
{
    return {
        {"laboratory_curve_import_fit", "A closed-form Burger's dynamic-modulus sweep through CSV and back, fitted",
         "theory.md §5 (complex modulus G* = 1/J*), verification/oracles/burgers_closed_form.hpp", true,
         laboratory_curve_import_fit},
        {"laboratory_curve_alignment", "A closed-form stress history against itself scaled and delayed",
         "theory.md §9.2 (uniaxial ramp and unload), linear interpolation error bound h^2/8 |y''|", true,
         laboratory_curve_alignment},
        {"laboratory_binder_dsr_burgers", "Burger's fit of a real binder DSR frequency sweep, per temperature",
         "theory.md §5 (complex modulus), ../shared/data/README.md (FHWA TFHRC PTF lane 1 binder)", true,
         laboratory_binder_dsr_burgers},
    };
}

}  // namespace adem::verify
