// File -> Open Recent's list (app/editor/recent_files.hpp): newest first, each file once, at most
// kMaxRecentFiles, kept across runs; files that are gone and a damaged list are left out quietly.
#include "app/editor/recent_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>

#include <unistd.h>

namespace phonglab {
namespace {

namespace fs = std::filesystem;

class RecentFiles : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(::testing::TempDir()) / ("phonglab-recent-" + std::to_string(getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    fs::path touch(const std::string& name) {
        std::ofstream(dir_ / name) << "{}";
        return dir_ / name;
    }
    fs::path dir_;
};

TEST_F(RecentFiles, NewestFirstEachOnceAndAtMostTen) {
    std::vector<fs::path> recent;
    for (int i = 0; i < 12; ++i) remember_recent_file(recent, touch("p" + std::to_string(i) + ".json"));
    ASSERT_EQ(recent.size(), kMaxRecentFiles);
    EXPECT_EQ(recent.front(), dir_ / "p11.json");
    EXPECT_EQ(recent.back(), dir_ / "p2.json");
    remember_recent_file(recent, dir_ / "sub" / ".." / "p5.json");  // the same file, spelt otherwise
    EXPECT_EQ(recent.front(), dir_ / "p5.json");
    EXPECT_EQ(std::count(recent.begin(), recent.end(), dir_ / "p5.json"), 1);
    EXPECT_EQ(recent.size(), kMaxRecentFiles);
}

TEST_F(RecentFiles, KeptAcrossRunsWithoutTheFilesThatAreGone) {
    std::vector<fs::path> recent;
    remember_recent_file(recent, touch("a.json"));
    remember_recent_file(recent, touch("b.png"));
    remember_recent_file(recent, touch("c.json"));
    save_recent_files(dir_ / "cfg" / "recent.json", recent);
    fs::remove(dir_ / "b.png");
    const std::vector<fs::path> loaded = load_recent_files(dir_ / "cfg" / "recent.json");
    EXPECT_EQ(loaded, (std::vector<fs::path>{dir_ / "c.json", dir_ / "a.json"}));
}

TEST_F(RecentFiles, AMissingOrDamagedListIsEmpty) {
    EXPECT_TRUE(load_recent_files(dir_ / "none.json").empty());
    for (const char* text : {"", "not json", "[1, 2]", "{\"files\": 3}", "{\"files\": [3, \"relative.json\"]}"}) {
        std::ofstream(dir_ / "recent.json") << text;
        EXPECT_TRUE(load_recent_files(dir_ / "recent.json").empty()) << text;
    }
}

}  // namespace
}  // namespace phonglab
