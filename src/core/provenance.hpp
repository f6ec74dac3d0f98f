// core/provenance.hpp -- what made a result: the program's version, the commit it was built
// from, the build, and the time. Written into every result and checkpoint file, and printed
// by `asphalt-dem --version`.
#pragma once
#include <string>

namespace adem {

// The project version (CMakeLists.txt project(VERSION)), e.g. "0.1.0".
const char* program_version();
// The commit the program was built from: `git describe --always --dirty` of the source tree
// at build time ("0123abcd4567", "0123abcd4567-dirty"), or "unknown" outside a git checkout.
const char* build_commit();
// The compiler, the build type and whether assertions are on, e.g.
// "GCC 12.2.0, Release, NDEBUG".
std::string build_description();
// "asphalt-dem 0.1.0 (commit 0123abcd4567; GCC 12.2.0, Release, NDEBUG)".
std::string version_line();
// The time now, UTC, as YYYY-MM-DDTHH:MM:SSZ.
std::string utc_now();

}  // namespace adem
