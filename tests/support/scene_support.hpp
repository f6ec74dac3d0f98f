// support/scene_support.hpp -- what the scene reader says about a scene text.
#pragma once
#include "core/check.hpp"

#include <string>
#include <vector>

namespace adem::test {

// A valid scene touching every table of a scene of balls (two bonded balls above a plane);
// input tests break one line of it.
extern const std::string valid_scene;

// Every problem parse_scene() reports for `text` (read as "case.toml"); empty when valid.
std::vector<Problem> problems_of(const std::string& text);

// A [specimen] scene of a small specimen of the PTF dense design grading above 4.75 mm
// (about 65 balls in a 30 mm mould; loose at 0.50, compacted by the seating servo), with
// parallel bonds that do not break, a uniaxial and a creep [[test]], output to "out".
std::string small_specimen_scene();

}  // namespace adem::test
