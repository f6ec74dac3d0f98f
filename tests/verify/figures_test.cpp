// verify/figures_test.cpp -- the verification figures plot quantities, not their logarithms:
// a quantity spanning decades goes on a log axis (PlotSpec log_x / log_y), so no axis label
// of a case reads "log10 ...".
#include "support/cli.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace adem {
namespace {

TEST(VerificationFigures, NoAxisOfLog10Values)
{
    std::ostringstream offenders;
    const std::regex label(R"re("log10[ (])re");   // a string literal that starts with log10: an axis label
    for (const auto& e : std::filesystem::recursive_directory_iterator(test::source_path("verification/cases"))) {
        if (e.path().extension() != ".cpp") continue;
        std::ifstream in(e.path());
        std::string line;
        for (int n = 1; std::getline(in, line); ++n)
            if (std::regex_search(line, label)) offenders << e.path().filename().string() << ":" << n << ": " << line << "\n";
    }
    EXPECT_EQ(offenders.str(), "") << "plot the values on a log axis instead";
}

}  // namespace
}  // namespace adem
