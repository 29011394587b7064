// CsvSeries: a CSV time series that grows a row at a time and that a restart continues without
// duplicating rows (the contract of libraries/io/CsvSeries.hpp).
#include "TempDir.hpp"

#include "io/CsvSeries.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace shizuku::test {
namespace {

std::string slurp(const std::filesystem::path& f) {
    std::ifstream in(f);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(CsvSeries, AppendsRowsThatReadBackExactly) {
    TempDir dir;
    auto s = CsvSeries::create(dir / "sub/p.csv", {"time", "probe0"});
    s.append({0.0, 0.1 + 0.2});
    s.append({0.5, -1.0});
    EXPECT_EQ(slurp(dir / "sub/p.csv"), "time,probe0\n0,0.30000000000000004\n0.5,-1\n");
    EXPECT_EQ(*s.firstTime(), 0.0);
    EXPECT_EQ(*s.lastTime(), 0.5);
    EXPECT_THROW(s.append({1.0}), std::invalid_argument);
}

// A killed run left rows past its checkpoint and half a line: resuming at the checkpoint's time
// keeps the rows up to it, and the rows appended next follow them once.
TEST(CsvSeries, ResumeDropsRowsAfterTheRestartTimeAndAHalfWrittenLine) {
    TempDir dir;
    std::ofstream(dir / "p.csv") << "time,probe0\n0,1\n0.25,2\n0.5,3\n0.75,4\n1,5";
    auto s = CsvSeries::resume(dir / "p.csv", {"time", "probe0"}, 0.5);
    EXPECT_TRUE(s.restarted());
    EXPECT_EQ(*s.firstTime(), 0.0);
    EXPECT_EQ(*s.lastTime(), 0.5);
    s.append({0.75, 40});
    EXPECT_EQ(slurp(dir / "p.csv"), "time,probe0\n0,1\n0.25,2\n0.5,3\n0.75,40\n");

    std::ofstream(dir / "q.csv") << "time,probe0\n0,1\n0.25,2\n0.5,3";  // cut inside the last row
    std::ofstream(dir / "q.csv", std::ios::app) << "\n0.75,4";
    std::ofstream(dir / "q.csv", std::ios::app) << "\n1,5e";
    auto q = CsvSeries::resume(dir / "q.csv", {"time", "probe0"}, 2.0);
    EXPECT_EQ(*q.lastTime(), 0.75);
    EXPECT_EQ(slurp(dir / "q.csv"), "time,probe0\n0,1\n0.25,2\n0.5,3\n0.75,4\n");
}

TEST(CsvSeries, ResumeStartsAnewWhenTheFileIsMissingOrHasOtherColumns) {
    TempDir dir;
    auto missing = CsvSeries::resume(dir / "none.csv", {"time", "probe0"}, 1.0);
    EXPECT_FALSE(missing.restarted());
    EXPECT_FALSE(missing.lastTime());
    EXPECT_EQ(slurp(dir / "none.csv"), "time,probe0\n");
    std::ofstream(dir / "p.csv") << "time,probe0\n0,1\n";
    auto other = CsvSeries::resume(dir / "p.csv", {"time", "probe0", "probe1"}, 1.0);
    EXPECT_FALSE(other.restarted());
    EXPECT_EQ(slurp(dir / "p.csv"), "time,probe0,probe1\n");
}

} // namespace
} // namespace shizuku::test
