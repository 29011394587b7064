// The .pvd must be a collection ParaView reads, must carry exact times and must continue
// correctly after a restart.
#include "io/PvdSeries.hpp"

#include "TempDir.hpp"
#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <regex>

using namespace shizuku;

namespace {

std::string readText(const std::filesystem::path& file) {
    std::ifstream in(file);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A deliberately independent reading of the file (not PvdSeries' own parser): the DataSet
// elements inside one Collection inside a VTKFile of type Collection.
std::vector<std::pair<double, std::string>> parseDataSets(const std::string& xml) {
    EXPECT_TRUE(std::regex_search(xml, std::regex(R"(^<\?xml version="1.0"\?>)")));
    EXPECT_TRUE(std::regex_search(xml, std::regex(R"(<VTKFile type="Collection"[^>]*>\s*<Collection>)")));
    EXPECT_TRUE(std::regex_search(xml, std::regex(R"(</Collection>\s*</VTKFile>\s*$)")));
    std::vector<std::pair<double, std::string>> out;
    const std::regex dataSet(R"re(<DataSet timestep="([^"]*)" group="" part="0" file="([^"]*)"/>)re");
    for (auto it = std::sregex_iterator(xml.begin(), xml.end(), dataSet); it != std::sregex_iterator(); ++it) {
        out.emplace_back(std::strtod((*it)[1].str().c_str(), nullptr), (*it)[2].str());
    }
    return out;
}

TEST(PvdSeries, ThreeAddsGiveAValidCollectionWithExactTimes) {
    test::TempDir dir;
    PvdSeries series(dir.path(), "shock");
    const double t1 = 0.1 + 0.2, t2 = 1.0 / 3.0, t3 = 2.5e-7 + 1.0;
    series.add(t1, "shock_0.vtp");
    series.add(t2, "shock_1.vtp");
    series.add(t3, "shock_2.vtp");
    EXPECT_EQ(series.path(), dir / "shock.pvd");
    EXPECT_FALSE(std::filesystem::exists(dir / "shock.pvd.tmp"));

    auto sets = parseDataSets(readText(dir / "shock.pvd"));
    ASSERT_EQ(sets.size(), 3u);
    EXPECT_EQ(sets[0].first, t1); // exact: printed with %.17g
    EXPECT_EQ(sets[1].first, t2);
    EXPECT_EQ(sets[2].first, t3);
    EXPECT_EQ(sets[0].second, "shock_0.vtp");
    EXPECT_EQ(sets[1].second, "shock_1.vtp");
    EXPECT_EQ(sets[2].second, "shock_2.vtp");
}

TEST(PvdSeries, ReopenedSeriesContinuesAndTruncatesAfterRestartTime) {
    test::TempDir dir;
    {
        PvdSeries series(dir.path(), "run");
        for (int i = 0; i < 5; ++i) series.add(0.1 * i, "run_" + std::to_string(i) + ".vtp");
    }
    PvdSeries restarted(dir.path(), "run");
    ASSERT_EQ(restarted.entries().size(), 5u);
    EXPECT_EQ(restarted.entries()[3].time, 0.1 * 3);
    EXPECT_EQ(restarted.entries()[3].file, "run_3.vtp");

    restarted.truncateAfter(0.1 * 2); // restart from the output at t = 0.2
    ASSERT_EQ(restarted.entries().size(), 3u);
    auto sets = parseDataSets(readText(dir / "run.pvd"));
    ASSERT_EQ(sets.size(), 3u);
    EXPECT_EQ(sets.back().first, 0.1 * 2);

    restarted.add(0.25, "run_3.vtp");
    sets = parseDataSets(readText(dir / "run.pvd"));
    ASSERT_EQ(sets.size(), 4u);
    EXPECT_EQ(sets.back().first, 0.25);
    EXPECT_EQ(sets.back().second, "run_3.vtp");
}

TEST(PvdSeries, RewritingAStepReplacesItInsteadOfDuplicating) {
    test::TempDir dir;
    PvdSeries series(dir.path(), "c");
    series.add(0.0, "c_0.vtp");
    series.add(1.0, "c_1.vtp");
    series.add(1.0, "c_1.vtp");
    ASSERT_EQ(series.entries().size(), 2u);
    EXPECT_EQ(parseDataSets(readText(dir / "c.pvd")).size(), 2u);
}

TEST(PvdSeries, FileNamesAreEscaped) {
    test::TempDir dir;
    {
        PvdSeries series(dir.path(), "q");
        series.add(0.0, "a&b\"c.vtp");
    }
    EXPECT_NE(readText(dir / "q.pvd").find("a&amp;b&quot;c.vtp"), std::string::npos);
    PvdSeries again(dir.path(), "q");
    ASSERT_EQ(again.entries().size(), 1u);
    EXPECT_EQ(again.entries()[0].file, "a&b\"c.vtp");
}

TEST(PvdSeries, MalformedExistingSeriesThrowsInputError) {
    test::TempDir dir;
    {
        std::ofstream out(dir / "bad.pvd");
        out << "<VTKFile type=\"Collection\"><Collection>\n<DataSet timestep=\"zero\" file=\"a.vtp\"/>\n</Collection></VTKFile>\n";
    }
    try {
        PvdSeries series(dir.path(), "bad");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), (dir / "bad.pvd").string());
        EXPECT_EQ(e.line(), 2);
        EXPECT_EQ(e.key(), "timestep");
    }
    {
        std::ofstream out(dir / "cut.pvd");
        out << "<VTKFile type=\"Collection\"><Collection>\n<DataSet timestep=\"0\" file=\"a.vtp\"/>\n";
    }
    EXPECT_THROW(PvdSeries(dir.path(), "cut"), InputError);
}

// A restart from a checkpoint that counted 3 outputs up to t = 0.25: a killed run's outputs past
// it are dropped, and so is anything beyond the first 3 entries (the series as the checkpoint saw it).
TEST(PvdSeries, TruncateKeepsTheCheckpointsOutputsOnly) {
    test::TempDir dir;
    PvdSeries series(dir.path(), "run");
    for (int i = 0; i < 5; ++i) series.add(0.1 * i, "run_" + std::to_string(i) + ".vtp");
    series.truncate(3, 0.25);
    ASSERT_EQ(parseDataSets(readText(dir / "run.pvd")).size(), 3u);
    EXPECT_EQ(series.entries().back().file, "run_2.vtp");
    series.truncate(2, 0.25);
    EXPECT_EQ(series.entries().size(), 2u);
    series.truncate(5, 0.05);
    ASSERT_EQ(series.entries().size(), 1u);
    EXPECT_EQ(series.entries()[0].file, "run_0.vtp");
}

TEST(PvdSeries, ASymbolicLinkInItsPlaceIsRefusedNotRead) {
    test::TempDir dir;
    {
        PvdSeries elsewhere(dir.path(), "victim");
        elsewhere.add(0, "v.vtp");
    }
    std::filesystem::create_symlink(dir / "victim.pvd", dir / "run.pvd");
    try {
        PvdSeries series(dir.path(), "run");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("symbolic link"), std::string::npos) << e.what();
    }
}

TEST(PvdSeries, NothingIsWrittenUntilTheFirstAdd) {
    test::TempDir dir;
    PvdSeries series(dir.path(), "lazy");
    EXPECT_FALSE(std::filesystem::exists(dir / "lazy.pvd"));
}

} // namespace
