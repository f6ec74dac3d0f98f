// support/scene_support.cpp
#include "support/scene_support.hpp"

#include "io/scene.hpp"

namespace adem::test {

std::vector<Problem> problems_of(const std::string& text)
{
    try {
        parse_scene(text, "case.toml");
    } catch (const InputError& e) {
        return e.problems();
    }
    return {};
}

}  // namespace adem::test
