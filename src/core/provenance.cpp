// core/provenance.cpp -- see provenance.hpp. build_commit() is defined in the file the
// build writes (src/version.cmake), so that the commit is read at every build.
#include "core/provenance.hpp"

#include <chrono>
#include <ctime>

#ifndef ADEM_VERSION
#define ADEM_VERSION "unknown"
#endif
#ifndef ADEM_BUILD_TYPE
#define ADEM_BUILD_TYPE "unknown build type"
#endif

namespace adem {

const char* program_version() { return ADEM_VERSION; }

std::string build_description()
{
    std::string s;
#if defined(__clang__)
    s = "Clang " __clang_version__;
#elif defined(__GNUC__)
    s = "GCC " __VERSION__;
#else
    s = "unknown compiler";
#endif
    s += ", " ADEM_BUILD_TYPE;
#if defined(NDEBUG)
    s += ", NDEBUG";
#else
    s += ", assertions on";
#endif
    return s;
}

std::string version_line()
{
    return std::string("asphalt-dem ") + program_version() + " (commit " + build_commit() + "; " + build_description() + ")";
}

std::string utc_now()
{
    const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

}  // namespace adem
