// Confinement to a case directory (io/CasePaths.hpp) and the atomic write over planted links
// (io/AtomicFile.hpp): what the case-level tests (tests/cases/check_confinement.sh) rely on.
#include "TempDir.hpp"
#include "io/AtomicFile.hpp"
#include "io/CasePaths.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace shizuku::io {
namespace {

namespace fs = std::filesystem;

std::string text(const fs::path& f) {
    std::ifstream in(f);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string refusal(const fs::path& root, const std::string& rel) {
    try {
        confined(root, rel);
    } catch (const OutsideRoot& e) {
        return e.what();
    }
    return "";
}

TEST(CasePaths, PathsInsideTheCaseAreAcceptedAsTheyAre) {
    test::TempDir t;
    const fs::path root = t / "case";
    fs::create_directories(root / "0");
    fs::create_directories(root / "real");
    fs::create_symlink("real", root / "inner"); // a link that stays inside
    EXPECT_EQ(confined(root, "0/particles.vtp"), root / "0/particles.vtp");
    EXPECT_EQ(confined(root, "0/../0/particles.vtp"), root / "0/../0/particles.vtp");
    EXPECT_EQ(refusal(root, "inner/x.vtp"), "");
    EXPECT_EQ(refusal(root, "not/yet/there.vtp"), "");
}

TEST(CasePaths, AbsoluteDotDotAndLinksOutAreRefusedWithTheReason) {
    test::TempDir t;
    const fs::path root = t / "case";
    fs::create_directories(root / "0");
    fs::create_directories(t / "outside");
    fs::create_directories(t / "case2");
    fs::create_symlink(t / "outside", root / "VTK");
    fs::create_symlink("../case2", root / "sibling"); // /case2 shares a string prefix with /case
    fs::create_symlink(t / "missing", root / "0/dangling.vtp");
    EXPECT_NE(refusal(root, "").find("empty path"), std::string::npos);
    EXPECT_NE(refusal(root, (t / "x.vtp").string()).find("absolute path"), std::string::npos);
    EXPECT_NE(refusal(root, "../x.vtp").find("leaves the case directory ('..'"), std::string::npos);
    EXPECT_NE(refusal(root, "0/../../x.vtp").find("leaves the case directory"), std::string::npos);
    EXPECT_NE(refusal(root, "VTK/sod_0.vtp").find("'VTK' is a symbolic link to"), std::string::npos);
    EXPECT_NE(refusal(root, "sibling/x").find("leaves the case directory"), std::string::npos);
    EXPECT_NE(refusal(root, "0/dangling.vtp").find("dangling symbolic link"), std::string::npos);
}

TEST(CasePaths, OutputDirectoriesAreMadeWithoutFollowingLinks) {
    test::TempDir t;
    const fs::path root = t / "case";
    fs::create_directories(root);
    fs::create_directories(t / "outside");
    EXPECT_EQ(outputDirectory(root, "postProcessing/sample"), root / "postProcessing/sample");
    EXPECT_TRUE(fs::is_directory(root / "postProcessing/sample"));
    EXPECT_NO_THROW(outputDirectory(root, "postProcessing/sample")); // already there
    fs::create_symlink(t / "outside", root / "VTK");
    fs::create_symlink(t / "outside", root / "postProcessing/linked");
    EXPECT_THROW(outputDirectory(root, "VTK"), OutsideRoot);
    EXPECT_THROW(outputDirectory(root, "postProcessing/linked/sample"), OutsideRoot);
    EXPECT_TRUE(fs::is_empty(t / "outside")) << "a directory was made through the link";
    std::ofstream(root / "file") << "x";
    EXPECT_THROW(outputDirectory(root, "file"), OutsideRoot);
}

TEST(AtomicFile, APlantedLinkIsReplacedAndItsTargetLeftAlone) {
    test::TempDir t;
    std::ofstream(t / "victim") << "precious";
    fs::create_symlink(t / "victim", t / "out.txt");
    fs::create_symlink(t / "victim", t / "out.txt.tmp");
    writeFileAtomically(t / "out.txt", "new");
    EXPECT_EQ(text(t / "victim"), "precious");
    EXPECT_FALSE(fs::is_symlink(t / "out.txt"));
    EXPECT_EQ(text(t / "out.txt"), "new");
    EXPECT_FALSE(fs::exists(fs::symlink_status(t / "out.txt.tmp")));
}

TEST(AtomicFile, AFileNotCommittedLeavesTheOldOneAndNoTemporary) {
    test::TempDir t;
    writeFileAtomically(t / "a.txt", "old");
    {
        AtomicFile f(t / "a.txt");
        std::fputs("half", f.stream());
    } // destroyed without commit(): as if an exception had been thrown mid-write
    EXPECT_EQ(text(t / "a.txt"), "old");
    EXPECT_FALSE(fs::exists(t / "a.txt.tmp"));
}

} // namespace
} // namespace shizuku::io
