// The one CSV reader (io/csv.hpp) and the history on top of it (io/history.hpp): quoted
// fields, a byte-order mark, CRLF, comments, ';' with decimal commas, a quote left open;
// a history written and read back gives the same bits.
#include "io/csv.hpp"
#include "io/history.hpp"
#include "io/lab_tables.hpp"
#include "support/cli.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <fstream>
#include <limits>

namespace adem {
namespace {

namespace fs = std::filesystem;

using Rows = std::vector<std::vector<std::string>>;

TEST(CsvRead, QuotedFieldsKeepSeparatorsQuotesAndLineBreaks)
{
    const CsvTable t = parse_csv("name,value\n\"a, b\",1\n\"say \"\"hi\"\"\",2\n\"two\nlines\",3\n  spaced  ,\"  kept  \"\n", "t.csv");
    EXPECT_EQ(t.header, (std::vector<std::string>{"name", "value"}));
    EXPECT_EQ(t.rows, (Rows{{"a, b", "1"}, {"say \"hi\"", "2"}, {"two\nlines", "3"}, {"spaced", "  kept  "}}));
    EXPECT_EQ(t.lines, (std::vector<int>{2, 3, 4, 6}));   // a row starts on its own line; the quoted break counts
    EXPECT_EQ(t.separator, ',');
}

TEST(CsvRead, ByteOrderMarkCrlfBlankLinesAndComments)
{
    const CsvTable t = parse_csv("\xEF\xBB\xBF# source: a test\r\n\r\ntime [s],x [m]\r\n# a note\r\n0,1\r\n1,2\r\n", "t.csv");
    EXPECT_EQ(t.header, (std::vector<std::string>{"time [s]", "x [m]"}));   // no BOM left on the first cell
    EXPECT_EQ(t.rows, (Rows{{"0", "1"}, {"1", "2"}}));
    EXPECT_EQ(t.comments, (std::vector<std::string>{"source: a test", "a note"}));
    EXPECT_EQ(t.comment_lines, (std::vector<int>{1, 4}));
    EXPECT_EQ(t.header_line, 3);
}

TEST(CsvRead, SemicolonsWithDecimalCommas)
{
    const CsvTable t = parse_csv("f [Hz];G [kPa]\n0,1;1,5e3\n10;-2,25\n", "t.csv");
    EXPECT_EQ(t.separator, ';');
    EXPECT_TRUE(t.decimal_comma);
    ASSERT_EQ(t.rows.size(), 2u);
    double x = 0.0;
    ASSERT_TRUE(parse_csv_number(t.rows[0][0], t.decimal_comma, x));
    EXPECT_EQ(x, 0.1);
    ASSERT_TRUE(parse_csv_number(t.rows[0][1], t.decimal_comma, x));
    EXPECT_EQ(x, 1.5e3);
    ASSERT_TRUE(parse_csv_number(t.rows[1][1], t.decimal_comma, x));
    EXPECT_EQ(x, -2.25);
    // A comma-separated file keeps the decimal point: "1,5" is not a number there.
    EXPECT_FALSE(parse_csv_number("1,5", false, x));
    EXPECT_FALSE(parse_csv_number("inf", false, x));   // numbers in a table are finite
    EXPECT_FALSE(parse_csv_number("", false, x));
    EXPECT_TRUE(parse_csv_number("+2e-3", false, x));
    EXPECT_EQ(x, 2e-3);
}

TEST(CsvRead, AQuoteLeftOpenNamesItsLine)
{
    try {
        parse_csv("a,b\n1,2\n\"open,3\n4,5\n", "t.csv");
        FAIL() << "an open quote was accepted";
    } catch (const InputError& e) {
        ASSERT_EQ(e.problems().size(), 1u);
        EXPECT_EQ(e.problems()[0].field, "line 3");
        EXPECT_NE(std::string(e.what()).find("t.csv"), std::string::npos);
    }
}

TEST(CsvWrite, FieldsAreQuotedOnlyWhenTheyMustBeAndReadBack)
{
    const fs::path dir = test::scratch_dir("csv_write");
    const Rows rows{{"plain", "a, b", "say \"hi\""}, {" outer ", "semi;colon", "two\nlines"}};
    write_csv(dir / "t.csv", {"x", "y", "z"}, rows, {"source: a test"});
    EXPECT_FALSE(fs::exists(dir / "t.csv.partial"));
    const CsvTable t = read_csv(dir / "t.csv");
    EXPECT_EQ(t.comments, (std::vector<std::string>{"source: a test"}));
    EXPECT_EQ(t.header, (std::vector<std::string>{"x", "y", "z"}));
    EXPECT_EQ(t.rows, rows);
    std::ifstream in(dir / "t.csv");
    std::string line;
    std::getline(in, line);
    std::getline(in, line);
    std::getline(in, line);
    EXPECT_EQ(line, "plain,\"a, b\",\"say \"\"hi\"\"\"");   // quoted where needed, nowhere else
    fs::remove_all(dir);
}

// A history written with %.17g reads back to the same doubles, bit for bit, non-finite too.
TEST(HistoryCsv, ReadsBackTheSameBits)
{
    const fs::path dir = test::scratch_dir("history_csv");
    History h;
    h.columns = {{"time", "s"}, {"wall.top.force_z", "N"}};
    const double inf = std::numeric_limits<double>::infinity();
    h.rows = {{0.0, -0.0}, {0.1, 1.0 / 3.0}, {5e-324, 1.7976931348623157e308}, {1.0, inf}, {2.0, -inf}};
    write_history_csv(dir / "h.csv", h);
    const History r = read_history_csv(dir / "h.csv");
    ASSERT_EQ(r.columns.size(), 2u);
    EXPECT_EQ(r.columns[1].name, "wall.top.force_z");
    EXPECT_EQ(r.columns[1].unit, "N");
    ASSERT_EQ(r.rows.size(), h.rows.size());
    for (std::size_t i = 0; i < h.rows.size(); ++i)
        for (std::size_t j = 0; j < 2; ++j)
            EXPECT_EQ(std::bit_cast<std::uint64_t>(r.rows[i][j]), std::bit_cast<std::uint64_t>(h.rows[i][j])) << i << j;
    EXPECT_EQ(r.values("time"), (std::vector<double>{0.0, 0.1, 5e-324, 1.0, 2.0}));
    EXPECT_THROW(r.column("nope"), std::runtime_error);
    fs::remove_all(dir);
}

TEST(HistoryCsv, ABadCellNamesLineAndColumn)
{
    const fs::path dir = test::scratch_dir("history_csv_bad");
    std::ofstream(dir / "h.csv") << "time [s],x [m]\n0,1\n1,one\n";
    try {
        read_history_csv(dir / "h.csv");
        FAIL() << "a cell that is not a number was accepted";
    } catch (const InputError& e) {
        ASSERT_EQ(e.problems().size(), 1u);
        EXPECT_EQ(e.problems()[0].field, "line 3, column 2 (x)");
        EXPECT_EQ(e.problems()[0].value, "\"one\"");
    }
    fs::remove_all(dir);
}

// A laboratory table saved by a spreadsheet in a decimal-comma locale (';', "1,5") reads to
// the same numbers as the same table with ',' and decimal points.
TEST(LabTableCsv, SemicolonsAndDecimalCommasGiveTheSameCurve)
{
    const fs::path dir = test::scratch_dir("lab_table_locale");
    std::ofstream(dir / "point.csv") << "# source: a test\nstrain [%],stress [kPa]\n0.0,0.0\n0.5,125.5\n1.0,\"250.25\"\n";
    std::ofstream(dir / "comma.csv") << "\xEF\xBB\xBF# source: a test\r\nstrain [%];stress [kPa]\r\n0,0;0,0\r\n0,5;125,5\r\n1,0;250,25\r\n";
    const LabCurve a = read_lab_curve(dir / "point.csv", CurveKind::stress_strain);
    const LabCurve b = read_lab_curve(dir / "comma.csv", CurveKind::stress_strain);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
    EXPECT_EQ(b.y.back(), 250.25e3);   // kPa -> Pa
    fs::remove_all(dir);
}

}  // namespace
}  // namespace adem
