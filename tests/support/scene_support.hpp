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

}  // namespace adem::test
