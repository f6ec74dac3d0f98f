// verification/cases/all_cases.cpp -- the table of cases, in reading order: the laws
// (seed Eqs. 1-8), two balls, chains, impacts and time steps, the Burger's model,
// the elastic micromechanics and the continuum check, then laboratory data.
// Each group lives in verification/cases/GROUP/ (one file per case, the group's table in
// GROUP_cases.cpp) and returns its cases in order.
#include "suite/case.hpp"

#include "cases/burgers/burgers_cases.hpp"
#include "cases/continuum/continuum_cases.hpp"
#include "cases/elastic/elastic_cases.hpp"
#include "cases/laboratory/laboratory_cases.hpp"

namespace adem::verify {

std::vector<Case> all_cases()
{
    std::vector<Case> cases;
    auto add = [&cases](std::vector<Case> group) {
        for (auto& c : group) cases.push_back(std::move(c));
    };
    add(elastic_cases());
    add(burgers_cases());
    add(continuum_cases());
    add(laboratory_cases());
    return cases;
}

}  // namespace adem::verify
