// The editor's recovery file and file stamps (app/editor/recovery.hpp): the text round trip,
// each refusal with its message, the file on disk, and change detection.
#include "app/editor/recovery.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

namespace phonglab {
namespace {

namespace fs = std::filesystem;

class RecoveryTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(::testing::TempDir()) / ("phonglab-recovery-" + std::to_string(getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    void write(const fs::path& path, const std::string& text) {
        std::ofstream(path, std::ios::binary) << text;
    }
    fs::path dir_;
};

// A recovery whose every field differs from the defaults.
Recovery edited_recovery() {
    Recovery r;
    r.scene.material.shininess = 77.5f;
    r.scene.material.diffuse = glm::vec3(0.25f, 0.5f, 0.125f);
    r.scene.shape = Shape::Torus;
    r.scene.camera.distance = 4.5;
    r.file = fs::path("/home/me/presets/mine.json");
    r.origin = fs::path("/usr/share/phonglab/presets/gold.json");
    r.open_file.name = "mine, edited";
    r.open_file.sections.light = true;
    r.open_file.sections.view = false;
    r.dirty = false;
    r.time = 1714572192;
    return r;
}

void expect_same(const Recovery& a, const Recovery& b) {
    EXPECT_TRUE(a.scene == b.scene);
    EXPECT_EQ(a.file, b.file);
    EXPECT_EQ(a.origin, b.origin);
    EXPECT_EQ(a.open_file.name, b.open_file.name);
    EXPECT_EQ(a.open_file.sections.light, b.open_file.sections.light);
    EXPECT_EQ(a.open_file.sections.view, b.open_file.sections.view);
    EXPECT_EQ(a.dirty, b.dirty);
    EXPECT_EQ(a.time, b.time);
}

TEST_F(RecoveryTest, TheTextReadsBackAsTheSameRecovery) {
    const Recovery original = edited_recovery();
    const Result<std::string> text = recovery_text(original);
    ASSERT_TRUE(text.ok()) << text.error().message;
    const Result<Recovery> back = parse_recovery(*text, "recovery.json");
    ASSERT_TRUE(back.ok()) << back.error().message;
    expect_same(*back, original);
    // And the text of what was read is the text written.
    const Result<std::string> again = recovery_text(*back);
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(*again, *text);
}

TEST_F(RecoveryTest, NoFileAndNoOriginRoundTripAsNull) {
    Recovery untitled;
    untitled.time = 5;
    const Result<std::string> text = recovery_text(untitled);
    ASSERT_TRUE(text.ok());
    const auto json = nlohmann::json::parse(*text);
    EXPECT_EQ(json.at("format"), "phonglab.recovery");
    EXPECT_EQ(json.at("version"), 1);
    EXPECT_TRUE(json.at("file").is_null());
    EXPECT_TRUE(json.at("origin").is_null());
    const Result<Recovery> back = parse_recovery(*text, "r");
    ASSERT_TRUE(back.ok()) << back.error().message;
    expect_same(*back, untitled);
}

TEST_F(RecoveryTest, ASceneOutOfRangeHasNoText) {
    Recovery r;
    r.scene.material.shininess = -1.0f;
    const Result<std::string> text = recovery_text(r);
    ASSERT_FALSE(text.ok());
    const std::string& message = text.error().message;
    EXPECT_EQ(message.rfind("material.shininess: must be a number in [0, ", 0), 0u) << message;
    EXPECT_NE(message.find("got -1"), std::string::npos) << message;
}

TEST_F(RecoveryTest, RefusesWhatIsNotARecoveryFileNamingTheLabel) {
    const std::string not_recovery = "lab.json: not a phonglab recovery file (version 1)";
    EXPECT_EQ(parse_recovery("[1, 2]", "lab.json").error().message, not_recovery);
    EXPECT_EQ(parse_recovery("{}", "lab.json").error().message, not_recovery);
    EXPECT_EQ(parse_recovery(R"({"format": "phonglab.preset", "version": 1})", "lab.json")
                  .error()
                  .message,
              not_recovery);
    EXPECT_EQ(parse_recovery(R"({"format": "phonglab.recovery", "version": 2})", "lab.json")
                  .error()
                  .message,
              not_recovery);
}

TEST_F(RecoveryTest, ADamagedFileSaysSo) {
    const Result<Recovery> not_json = parse_recovery("{\"format\": ", "lab.json");
    ASSERT_FALSE(not_json.ok());
    EXPECT_EQ(not_json.error().message.rfind("lab.json: damaged recovery file: ", 0), 0u)
        << not_json.error().message;

    // A field missing: "time" first.
    auto json = nlohmann::json::parse(*recovery_text(edited_recovery()));
    json.erase("time");
    const Result<Recovery> missing = parse_recovery(json.dump(), "lab.json");
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().message.rfind("lab.json: damaged recovery file: ", 0), 0u)
        << missing.error().message;
    EXPECT_NE(missing.error().message.find("time"), std::string::npos) << missing.error().message;
}

TEST_F(RecoveryTest, ABadPresetInsideIsRefusedAsThePresetLoaderSays) {
    auto json = nlohmann::json::parse(*recovery_text(edited_recovery()));
    json["preset"] = "not a preset";
    const Result<Recovery> bad = parse_recovery(json.dump(), "lab.json");
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().message.rfind("lab.json (preset)", 0), 0u) << bad.error().message;
}

TEST_F(RecoveryTest, WrittenAndReadBackOnDisk) {
    const fs::path path = dir_ / "state" / "phonglab" / "recovery.json";  // folders made
    const Recovery original = edited_recovery();
    const Status written = write_recovery(path, original);
    ASSERT_TRUE(written.ok()) << written.error().message;
    const Result<std::optional<Recovery>> read = read_recovery(path);
    ASSERT_TRUE(read.ok()) << read.error().message;
    ASSERT_TRUE(read->has_value());
    expect_same(**read, original);
}

TEST_F(RecoveryTest, NoFileIsNoRecoveryAndNoError) {
    const Result<std::optional<Recovery>> read = read_recovery(dir_ / "recovery.json");
    ASSERT_TRUE(read.ok()) << read.error().message;
    EXPECT_FALSE(read->has_value());
}

TEST_F(RecoveryTest, AFileThatCannotBeReadIsAnErrorNamingIt) {
    const fs::path fifo = dir_ / "recovery.json";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    const Result<std::optional<Recovery>> read = read_recovery(fifo);
    ASSERT_FALSE(read.ok());
    EXPECT_EQ(read.error().message.rfind(fifo.string() + ": cannot read the recovery file: ", 0),
              0u)
        << read.error().message;
}

TEST_F(RecoveryTest, ADamagedFileOnDiskIsAnErrorNamingIt) {
    const fs::path path = dir_ / "recovery.json";
    write(path, "{}");
    const Result<std::optional<Recovery>> read = read_recovery(path);
    ASSERT_FALSE(read.ok());
    EXPECT_EQ(read.error().message, path.string() + ": not a phonglab recovery file (version 1)");
}

TEST_F(RecoveryTest, AFileThatCannotBeWrittenIsAnErrorNamingIt) {
    const fs::path blocker = dir_ / "a-file";
    write(blocker, "x");
    const fs::path path = blocker / "recovery.json";  // its folder is a file
    const Status written = write_recovery(path, edited_recovery());
    ASSERT_FALSE(written.ok());
    const std::string expected = path.string() + ": cannot keep the unsaved changes: ";
    EXPECT_EQ(written.error().message.rfind(expected, 0), 0u) << written.error().message;
}

TEST_F(RecoveryTest, ARecoveryOutOfRangeIsNotWritten) {
    Recovery r;
    r.scene.material.shininess = -1.0f;
    const fs::path path = dir_ / "recovery.json";
    const Status written = write_recovery(path, r);
    ASSERT_FALSE(written.ok());
    EXPECT_EQ(written.error(), recovery_text(r).error());
    EXPECT_FALSE(fs::exists(path));
}

TEST_F(RecoveryTest, LocalTimeIsDateAndTime) {
    const std::string text = format_local_time(1714572192);
    ASSERT_EQ(text.size(), 19u) << text;
    EXPECT_EQ(text[4], '-');
    EXPECT_EQ(text[7], '-');
    EXPECT_EQ(text[10], ' ');
    EXPECT_EQ(text[13], ':');
    EXPECT_EQ(text[16], ':');
}

TEST_F(RecoveryTest, AChangeIsTheContentNotTheTouch) {
    const fs::path path = dir_ / "mine.json";
    write(path, "one");
    FileStamp stamp = stamp_file(path);
    ASSERT_TRUE(stamp.exists);
    EXPECT_FALSE(changed_since(path, stamp));
    // The same bytes written again (a new mtime): not a change.
    fs::last_write_time(path, stamp.mtime + std::chrono::seconds(5));
    EXPECT_FALSE(changed_since(path, stamp));
    write(path, "two");
    fs::last_write_time(path, stamp.mtime + std::chrono::seconds(10));
    EXPECT_TRUE(changed_since(path, stamp));
    EXPECT_FALSE(changed_since(path, stamp));  // reported once
    fs::remove(path);
    EXPECT_FALSE(changed_since(path, stamp));  // gone: nothing to reload
    EXPECT_FALSE(stamp_file(path).exists);
}

}  // namespace
}  // namespace phonglab
