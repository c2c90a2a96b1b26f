// A command's preset argument (app/cli/preset_names.hpp): paths stay paths, names resolve in the
// built-in library and the user's folder, and a name that is missing or held twice is an error.
#include "app/cli/preset_files.hpp"
#include "app/cli/preset_names.hpp"

#include "tests/support/temp_dir.hpp"
#include "tests/support/text_files.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace phonglab {
namespace {

namespace fs = std::filesystem;
using testing::source_dir;

class PresetNames : public ::testing::Test {
protected:
    void SetUp() override {
        const Result<fs::path> made = testing::make_temp_dir(testing::test_output_root(), "phonglab-preset-names");
        ASSERT_TRUE(made.ok()) << made.error().message;
        root_ = *made;
        fs::create_directory(library_ = root_ / "library");
        fs::create_directory(user_ = root_ / "user");
        const fs::path built_in = source_dir() / "presets" / "library";
        fs::copy_file(built_in / "gold.json", library_ / "gold.json");
        fs::copy_file(built_in / "black-plastic.json", library_ / "black-plastic.json");
    }
    void TearDown() override {
        std::error_code ec;
        if (!root_.empty()) fs::remove_all(root_, ec);
    }
    Result<fs::path> resolve(const std::string& argument) const { return resolve_preset(argument, library_, user_); }

    fs::path root_, library_, user_;
};

// A preset saved under a new file is named after it, as the library names its files.
TEST(PresetNameOfFile, IsTheStemWithDashesAndUnderscoresAsSpaces) {
    EXPECT_EQ(phonglab::preset_name_of_file("/home/me/presets/warm-gold.json"), "warm gold");
    EXPECT_EQ(phonglab::preset_name_of_file("my_red_plastic.json"), "my red plastic");
    EXPECT_EQ(phonglab::preset_name_of_file("Messing.json"), "Messing");
}

TEST_F(PresetNames, ANameOrAFileStemIsThePresetItNames) {
    ASSERT_TRUE(resolve("gold").ok()) << resolve("gold").error().message;
    EXPECT_EQ(resolve("gold").value(), library_ / "gold.json");
    ASSERT_TRUE(resolve("black plastic").ok());  // the name `phonglab presets` shows
    EXPECT_EQ(resolve("black plastic").value(), library_ / "black-plastic.json");
    ASSERT_TRUE(resolve("black-plastic").ok());  // the file's stem
    EXPECT_EQ(resolve("black-plastic").value(), library_ / "black-plastic.json");
}

TEST_F(PresetNames, TheUsersPresetsResolveToo) {
    testing::write_text(user_ / "mine.json", testing::read_text(library_ / "gold.json"));
    // The file's stem; its name inside is still "gold", which the library holds too.
    ASSERT_TRUE(resolve("mine").ok()) << resolve("mine").error().message;
    EXPECT_EQ(resolve("mine").value(), user_ / "mine.json");
}

TEST_F(PresetNames, APathThatExistsOrCannotBeANameStaysAsGiven) {
    testing::write_text(root_ / "gold", "not a preset");  // a file called gold, here
    const fs::path here = root_ / "gold";
    EXPECT_EQ(resolve(here.string()).value(), here);
    for (const char* path : {"missing.json", "missing.png", "dir/gold", ""}) {
        ASSERT_TRUE(resolve(path).ok()) << path;
        EXPECT_EQ(resolve(path).value(), fs::path(path));
    }
}

TEST_F(PresetNames, ANameNothingHoldsSaysSo) {
    const Result<fs::path> r = resolve("goldd");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, "goldd: no such file, and no preset by that name (`phonglab presets` lists them)");
}

TEST_F(PresetNames, ANameTwoPresetsHoldIsRefusedNamingBoth) {
    testing::write_text(user_ / "gold.json", testing::read_text(library_ / "gold.json"));
    const Result<fs::path> r = resolve("gold");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, "gold: 2 presets by that name (" + (library_ / "gold.json").string() + ", " +
                                     (user_ / "gold.json").string() + "): give the file's path");
}

TEST_F(PresetNames, ANameIsShownPrintable) {
    const Result<fs::path> r = resolve("a\x1b[2Jb");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message.find('\x1b'), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace phonglab
