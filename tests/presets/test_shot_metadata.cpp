// Self-describing screenshots read back (presets/shot_metadata.hpp) through load_scene_file(),
// the function `phonglab render SHOT.png` and `phonglab edit SHOT.png` use: special files are
// refused at once; a text chunk libpng dropped, or one too large, is reported as damaged
// metadata, never as "not a phonglab screenshot"; every field of phonglab.render is checked,
// and a bad or missing one is an error naming the field, never a silent default. Damaged files
// are real screenshots with bytes edited (tests/support/png_chunks.hpp).
#include "presets/shot_metadata.hpp"

#include "core/imaging/png_io.hpp"
#include "tests/support/images.hpp"
#include "tests/support/child_with_deadline.hpp"
#include "tests/support/png_chunks.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

namespace phonglab {
namespace {

namespace fs = std::filesystem;
using testing::must_read_png;
using testing::must_write_png;
namespace chunks = png_chunks;
using namespace std::chrono_literals;
using nlohmann::json;

class ShotMetadata : public ::testing::Test {
protected:
    void SetUp() override {
        static std::atomic<int> counter{0};
        dir_ = fs::temp_directory_path() /
               ("phonglab_shot_metadata_" + std::to_string(::getpid()) + "_" + std::to_string(counter.fetch_add(1)));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }

    // The text chunks a 40x30 screenshot of the default scene carries.
    static PngText shot() { return shot_text("shot", Scene{}, ShotSettings{40, 30, "", "llvmpipe", "4.5 (Core Profile)", "osmesa"}); }

    fs::path write_shot(const std::string& name, const PngText& text) const {
        const fs::path path = dir_ / name;
        must_write_png(path, Image(4, 3), text);
        return path;
    }

    // A screenshot whose phonglab.render chunk `edit` changed.
    fs::path shot_with_render(const std::function<void(json&)>& edit) const {
        PngText text = shot();
        json render = json::parse(text[kShotRenderKey]);
        edit(render);
        text[kShotRenderKey] = render.dump(2);
        return write_shot("edited.png", text);
    }

    fs::path dir_;
};

std::string error_of(const PresetResult& result) {
    if (!result.ok()) return result.error().message;
    return "loaded";
}

// ---------------------------------------------------------------------------------------------
// What a screenshot says comes back
// ---------------------------------------------------------------------------------------------

TEST_F(ShotMetadata, AScreenshotGivesBackItsSceneAndSettings) {
    Scene scene;
    scene.transform.rotation_deg = {10, -20, 30};
    scene.transform.translation = {0.5, 0, -1};
    scene.camera.target = {0, 0.25, 0};
    scene.terms.specular = false;
    const fs::path path = write_shot("a.png", shot_text("a", scene, ShotSettings{64, 48, "/models/cube.obj", "r", "v", "b"}));
    ShotSettings settings;
    const PresetResult result = load_scene_file(path, Scene{}, &settings);
    ASSERT_TRUE(result.ok()) << error_of(result);
    const Scene& back = result.value().scene;
    EXPECT_EQ(back.transform.rotation_deg, scene.transform.rotation_deg);
    EXPECT_EQ(back.transform.translation, scene.transform.translation);
    EXPECT_EQ(back.camera.target, scene.camera.target);
    EXPECT_FALSE(back.terms.specular);
    EXPECT_EQ(settings.width, 64);
    EXPECT_EQ(settings.height, 48);
    EXPECT_EQ(settings.obj, "/models/cube.obj");
    EXPECT_EQ(settings.gl_renderer, "r");
    EXPECT_EQ(settings.gl_version, "v");
    EXPECT_EQ(settings.gl_backend, "b");
    EXPECT_TRUE(result.value().warnings.empty());
}

TEST_F(ShotMetadata, AnObjsOwnMaterialsComeBackExactlyAsTheyWereDrawn) {
    Scene scene;
    Material red;
    red.diffuse = {0.8f, 0.1f, 0.123456789f};
    red.specular = {0.3f, 0.3f, 0.3f};
    red.shininess = 37.25f;
    red.diffuse_texture = "/models/tex/wood.png";
    red.texture_ambient = true;
    scene.mesh_materials = {{"red", red}, {"Material #25", Material{}}};
    const fs::path path = write_shot("m.png", shot_text("m", scene, ShotSettings{64, 48, "/models/m.obj", "r", "v", "b"}));
    const PresetResult result = load_scene_file(path);
    ASSERT_TRUE(result.ok()) << error_of(result);
    EXPECT_EQ(result.value().scene.mesh_materials, scene.mesh_materials);
    // A shot of the shape holds none.
    EXPECT_EQ(json::parse(shot()[kShotRenderKey]).count("materials"), 0U);
}

TEST_F(ShotMetadata, ABadMaterialInAScreenshotIsNamedByItsPointer) {
    PngText text = shot_text("m", [] {
        Scene s;
        s.mesh_materials = {{"a", Material{}}, {"b", Material{}}};
        return s;
    }(), ShotSettings{40, 30, "/m.obj", "r", "v", "b"});
    const auto with = [&](const std::function<void(json&)>& edit) {
        PngText edited = text;
        json render = json::parse(edited[kShotRenderKey]);
        edit(render);
        edited[kShotRenderKey] = render.dump();
        return error_of(load_scene_file(write_shot("bad.png", edited)));
    };
    EXPECT_NE(with([](json& r) { r["materials"][1]["diffuse"] = {0.5, -1, 0}; }).find("[phonglab.render]: /materials/1/diffuse: "),
              std::string::npos);
    EXPECT_NE(with([](json& r) { r["materials"][0].erase("shininess"); }).find("/materials/0: missing required key \"shininess\""),
              std::string::npos);
    EXPECT_NE(with([](json& r) { r["materials"][0]["name"] = ""; }).find("/materials/0/name: must be a UTF-8 name"),
              std::string::npos);
    EXPECT_NE(with([](json& r) { r["materials"] = "red"; }).find("/materials: must be an array"), std::string::npos);
    EXPECT_EQ(with([](json&) {}), "loaded");
}

// The goldens were written by earlier versions (some before the quality fields existed): each
// still loads, at its own size.
TEST_F(ShotMetadata, EveryGoldenLoadsAtItsOwnSize) {
    int count = 0;
    for (const auto& entry : fs::directory_iterator(fs::path(PHONGLAB_SOURCE_DIR) / "tests" / "golden")) {
        if (entry.path().extension() != ".png") continue;
        SCOPED_TRACE(entry.path().filename().string());
        ShotSettings settings;
        const PresetResult result = load_scene_file(entry.path(), Scene{}, &settings);
        ASSERT_TRUE(result.ok()) << error_of(result);
        const Image image = must_read_png(entry.path());
        EXPECT_EQ(settings.width, image.width);
        EXPECT_EQ(settings.height, image.height);
        ++count;
    }
    EXPECT_GT(count, 20);
}

// ---------------------------------------------------------------------------------------------
// Files that are not regular files: refused at once (in a child with a deadline, so that a
// regression fails instead of hanging: opening a FIFO for reading waits for a writer).
// ---------------------------------------------------------------------------------------------

TEST_F(ShotMetadata, AFifoIsRefusedWithoutBlocking) {
    const fs::path path = dir_ / "pipe.png";
    ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
    const testing_child::Outcome outcome = testing_child::run([&] { return error_of(load_scene_file(path)); }, 5s);
    ASSERT_TRUE(outcome.finished) << "load_scene_file blocked on a FIFO: " << outcome.text;
    EXPECT_EQ(outcome.text, path.string() + ": is a FIFO (named pipe), not a regular file");
}

TEST_F(ShotMetadata, ACharacterDeviceAndAFolderAreRefused) {
    const testing_child::Outcome outcome = testing_child::run([&] { return error_of(load_scene_file("/dev/zero")); }, 5s);
    ASSERT_TRUE(outcome.finished) << outcome.text;
    EXPECT_EQ(outcome.text, "/dev/zero: is a character device, not a regular file");
    EXPECT_EQ(error_of(load_scene_file(dir_)), dir_.string() + ": is a directory, not a regular file");
}

// ---------------------------------------------------------------------------------------------
// Text chunks libpng dropped, or that are too large: damaged metadata
// ---------------------------------------------------------------------------------------------

TEST_F(ShotMetadata, ATextChunkWithABadCrcIsDamagedMetadata) {
    const fs::path good = write_shot("good.png", shot());
    std::vector<chunks::Chunk> parts = chunks::split(chunks::read_file(good));
    chunks::Chunk* preset = chunks::find_text(parts, kShotPresetKey);
    ASSERT_NE(preset, nullptr);
    preset->data[preset->data.size() / 2] ^= 0x01;  // inside the JSON, the CRC left as it was
    preset->keep_crc = true;
    const fs::path bad = dir_ / "bad-crc.png";
    chunks::write_file(bad, chunks::join(parts));
    EXPECT_EQ(error_of(load_scene_file(bad)),
              bad.string() + ": damaged screenshot metadata: a text chunk was dropped (tEXt \"phonglab.preset\": CRC error)");
}

// A keyword is quoted as printable_field() writes it: a control byte cannot reach the terminal.
TEST_F(ShotMetadata, TheKeywordOfADroppedChunkIsQuotedSafely) {
    const fs::path good = write_shot("good.png", shot());
    std::vector<chunks::Chunk> parts = chunks::split(chunks::read_file(good));
    chunks::Chunk* preset = chunks::find_text(parts, kShotPresetKey);
    ASSERT_NE(preset, nullptr);
    preset->data[8] = 0x1b;  // "phonglab\x1bpreset", the CRC left as it was
    preset->keep_crc = true;
    const fs::path bad = dir_ / "escape.png";
    chunks::write_file(bad, chunks::join(parts));
    EXPECT_EQ(error_of(load_scene_file(bad)),
              bad.string() +
                  ": damaged screenshot metadata: a text chunk was dropped (tEXt \"phonglab\\x1bpreset\": CRC error)");
}

// A preset named with non-ASCII text is written as iTXt (UTF-8): it reads back, and damaged, it
// is reported as the iTXt chunk it is.
TEST_F(ShotMetadata, AnITxtChunkReadsBackAndIsReportedWhenDamaged) {
    const fs::path path = write_shot("utf8.png", shot_text("Messing-Ätzung 材质", Scene{}, ShotSettings{8, 8, "", "r", "v", "b"}));
    const PresetResult result = load_scene_file(path);
    ASSERT_TRUE(result.ok()) << error_of(result);
    EXPECT_EQ(result.value().name, "Messing-Ätzung 材质");

    std::vector<chunks::Chunk> parts = chunks::split(chunks::read_file(path));
    chunks::Chunk* preset = chunks::find_text(parts, kShotPresetKey);
    ASSERT_NE(preset, nullptr);
    ASSERT_EQ(preset->type, "iTXt");
    preset->data[preset->data.size() / 2] ^= 0x01;
    preset->keep_crc = true;
    const fs::path bad = dir_ / "bad-itxt.png";
    chunks::write_file(bad, chunks::join(parts));
    EXPECT_EQ(error_of(load_scene_file(bad)),
              bad.string() + ": damaged screenshot metadata: a text chunk was dropped (iTXt \"phonglab.preset\": CRC error)");
}

// A zTXt chunk that inflates to 2 MiB from 13 KB: libpng stops at the limit and drops it.
TEST_F(ShotMetadata, ACompressedTextChunkOverTheLimitIsDamagedMetadata) {
    const fs::path good = write_shot("good.png", shot());
    std::vector<chunks::Chunk> parts = chunks::split(chunks::read_file(good));
    chunks::Chunk* preset = chunks::find_text(parts, kShotPresetKey);
    ASSERT_NE(preset, nullptr);
    *preset = chunks::ztxt_chunk(kShotPresetKey, chunks::zlib_run('x', 8130));  // 2,097,541 bytes
    ASSERT_LT(preset->data.size(), 14000u);
    const fs::path bomb = dir_ / "bomb.png";
    chunks::write_file(bomb, chunks::join(parts));
    const testing_child::Outcome outcome = testing_child::run([&] { return error_of(load_scene_file(bomb)); }, 5s);
    ASSERT_TRUE(outcome.finished) << outcome.text;
    EXPECT_EQ(outcome.text, bomb.string() +
                                ": damaged screenshot metadata: a text chunk was dropped (zTXt \"phonglab.preset\": "
                                "truncated (its text is cut short, or inflates to more than 1048576 bytes))");
    EXPECT_LT(outcome.peak_growth_kib, 8 * 1024);
}

// A phonglab.preset chunk of 2 MiB (a valid preset padded with spaces) is refused before it is
// read into memory: the limit is the preset file's (kMaxPresetBytes).
TEST_F(ShotMetadata, ATextChunkOverTheLimitIsRefusedUnread) {
    PngText text = shot();
    text[kShotPresetKey] += std::string(std::size_t{2} << 20, ' ');
    const fs::path big = write_shot("big.png", text);
    const std::size_t chunk_bytes = std::string(kShotPresetKey).size() + 1 + text[kShotPresetKey].size();
    const testing_child::Outcome outcome = testing_child::run([&] { return error_of(load_scene_file(big)); }, 5s);
    ASSERT_TRUE(outcome.finished) << outcome.text;
    EXPECT_EQ(outcome.text, big.string() + ": a tEXt chunk of " + std::to_string(chunk_bytes) +
                                " bytes, over the 1052672-byte limit for PNG text chunks (1048576 bytes of text and "
                                "room for its keyword); not read");
}

// libpng keeps a limited number of text chunks; phonglab's, after 40 others, are dropped.
TEST_F(ShotMetadata, TextChunksPastTheCountLimitAreDamagedMetadata) {
    PngText text = shot();
    for (int i = 0; i < 40; ++i) text["a" + std::to_string(100 + i)] = "x";  // before "phonglab.*"
    const fs::path many = write_shot("many.png", text);
    const std::string error = error_of(load_scene_file(many));
    EXPECT_EQ(error.rfind(many.string() + ": damaged screenshot metadata: 10 text chunks were dropped (tEXt \"a132\": "
                                          "no space in chunk cache (phonglab reads at most 32 text chunks)",
                          0),
              0u)
        << error;
}

TEST_F(ShotMetadata, OnlyOneOfTheTwoChunksIsDamagedMetadata) {
    PngText text = shot();
    text.erase(kShotRenderKey);
    const fs::path half = write_shot("half.png", text);
    EXPECT_EQ(error_of(load_scene_file(half)),
              half.string() + ": damaged screenshot metadata: no \"phonglab.render\" text chunk (a phonglab "
                              "screenshot has both phonglab.preset and phonglab.render)");
    text = shot();
    text.erase(kShotPresetKey);
    const fs::path other = write_shot("other.png", text);
    EXPECT_EQ(error_of(load_scene_file(other)),
              other.string() + ": damaged screenshot metadata: no \"phonglab.preset\" text chunk (a phonglab "
                               "screenshot has both phonglab.preset and phonglab.render)");
}

TEST_F(ShotMetadata, APngWithoutEitherChunkIsNotAScreenshot) {
    const fs::path plain = write_shot("plain.png", {{"Comment", "hello"}});
    EXPECT_EQ(error_of(load_scene_file(plain)),
              plain.string() + ": not a phonglab screenshot (no \"phonglab.preset\" text chunk)");
}

// ---------------------------------------------------------------------------------------------
// Every field of phonglab.render checked
// ---------------------------------------------------------------------------------------------

struct RenderCase {
    const char* name;
    std::function<void(json&)> edit;
    std::string error;  // after "<file> [phonglab.render]: "
};

void PrintTo(const RenderCase& c, std::ostream* os) { *os << c.name; }

const std::string kSizeRule = "/size: must be [width, height], whole numbers from 1 to 8192, got ";

const RenderCase kRenderCases[] = {
    {"SizeZero", [](json& r) { r["size"] = {0, 7}; }, kSizeRule + "[0,7]"},
    {"SizeTooLarge", [](json& r) { r["size"] = {99999, 1}; }, kSizeRule + "[99999,1]"},
    {"SizeJustTooLarge", [](json& r) { r["size"] = {8193, 8192}; }, kSizeRule + "[8193,8192]"},
    {"SizeNegative", [](json& r) { r["size"] = {-4, 4}; }, kSizeRule + "[-4,4]"},
    {"SizeHuge", [](json& r) { r["size"] = {4294967297LL, 4}; }, kSizeRule + "[4294967297,4]"},
    {"SizeNotWhole", [](json& r) { r["size"] = {1e9, 4}; }, kSizeRule + "[1000000000.0,4]"},
    {"SizeString", [](json& r) { r["size"] = "512x512"; }, kSizeRule + "\"512x512\""},
    {"SizeOneNumber", [](json& r) { r["size"] = {64}; }, kSizeRule + "[64]"},
    {"SizeMissing", [](json& r) { r.erase("size"); }, "missing required key \"size\""},
    {"ModelNotAnObject", [](json& r) { r["model"] = 3; }, "/model: must be an object, got 3"},
    {"ModelMissing", [](json& r) { r.erase("model"); }, "missing required key \"model\""},
    {"RotationOutOfRange", [](json& r) { r["model"]["rotation_deg"] = {400, 0, 0}; },
     "/model/rotation_deg: must be an array of 3 finite numbers within +-360, got [400,0,0]"},
    {"RotationNotAnArray", [](json& r) { r["model"]["rotation_deg"] = "x"; },
     "/model/rotation_deg: must be an array of 3 finite numbers within +-360, got \"x\""},
    {"RotationMissing", [](json& r) { r["model"].erase("rotation_deg"); },
     "/model: missing required key \"rotation_deg\""},
    {"TranslationTooFar", [](json& r) { r["model"]["translation"] = {0, 1e6, 0}; },
     "/model/translation: must be an array of 3 finite numbers within +-1000, got [0,1000000.0,0]"},
    {"TranslationMissing", [](json& r) { r["model"].erase("translation"); },
     "/model: missing required key \"translation\""},
    {"CameraMissing", [](json& r) { r.erase("camera"); }, "missing required key \"camera\""},
    {"TargetTwoNumbers", [](json& r) { r["camera"]["target"] = {0, 0}; },
     "/camera/target: must be an array of 3 finite numbers within +-1000, got [0,0]"},
    {"TargetMissing", [](json& r) { r["camera"].erase("target"); }, "/camera: missing required key \"target\""},
    {"TermsNotAnObject", [](json& r) { r["terms"] = true; }, "/terms: must be an object, got true"},
    {"TermNotABoolean", [](json& r) { r["terms"]["diffuse"] = 1; }, "/terms/diffuse: must be true or false, got 1"},
    {"TermMissing", [](json& r) { r["terms"].erase("ambient"); }, "/terms: missing required key \"ambient\""},
    {"MsaaThree", [](json& r) { r["msaa"] = 3; }, "/msaa: must be 1, 4 or 8, got 3"},
    {"MsaaString", [](json& r) { r["msaa"] = "4"; }, "/msaa: must be 1, 4 or 8, got \"4\""},
    {"FloatTargetString", [](json& r) { r["float_target"] = "yes"; },
     "/float_target: must be true or false, got \"yes\""},
    {"ExactSphereNull", [](json& r) { r["exact_sphere"] = nullptr; }, "/exact_sphere: must be true or false, got null"},
    {"ExactTeapotNumber", [](json& r) { r["exact_teapot"] = 2; }, "/exact_teapot: must be true or false, got 2"},
    {"ExactTorusString", [](json& r) { r["exact_torus"] = "on"; }, "/exact_torus: must be true or false, got \"on\""},
    {"ObjNumber", [](json& r) { r["obj"] = 5; },
     "/obj: must be a string (an OBJ file path, or \"\" for the scene's shape), got 5"},
    {"ObjMissing", [](json& r) { r.erase("obj"); }, "missing required key \"obj\""},
    {"ObjControlBytes", [](json& r) { r["obj"] = "a\x1b]0;t\x07.obj"; },
     "/obj: a file path cannot hold control characters, got \"a\\x1b]0;t\\x07.obj\""},
    {"ObjNul", [](json& r) { r["obj"] = std::string("a\0b.obj", 7); },
     "/obj: a file path cannot hold control characters, got \"a\\x00b.obj\""},
    {"ObjTooLong", [](json& r) { r["obj"] = std::string(5000, 'o'); },
     "/obj: must be a file path of at most 4096 bytes, got 5000 bytes"},
    {"GlVersionNumber", [](json& r) { r["gl_version"] = 7; }, "/gl_version: must be a string, got 7"},
    {"GlRendererArray", [](json& r) { r["gl_renderer"] = json::array(); }, "/gl_renderer: must be a string, got []"},
    {"GlBackendNumber", [](json& r) { r["gl_backend"] = 2; }, "/gl_backend: must be a string, got 2"},
    {"VersionNumber", [](json& r) { r["phonglab_version"] = 1; }, "/phonglab_version: must be a string, got 1"},
    {"NotAnObject", [](json& r) { r = json::array({1, 2}); }, "must be a JSON object, got [1,2]"},
};

class ShotRenderField : public ShotMetadata, public ::testing::WithParamInterface<RenderCase> {};

TEST_P(ShotRenderField, IsAnErrorNamingTheField) {
    const fs::path path = shot_with_render(GetParam().edit);
    ShotSettings settings{1, 2, "unchanged", "", "", ""};
    EXPECT_EQ(error_of(load_scene_file(path, Scene{}, &settings)), path.string() + " [phonglab.render]: " + GetParam().error);
    EXPECT_EQ(settings.width, 1) << "settings changed by a failed load";
    EXPECT_EQ(settings.obj, "unchanged");
}

INSTANTIATE_TEST_SUITE_P(All, ShotRenderField, ::testing::ValuesIn(kRenderCases),
                         [](const ::testing::TestParamInfo<RenderCase>& param_info) { return std::string(param_info.param.name); });

// Fields added after the first screenshots (the quality switches) may be missing; a key this
// version does not know is a warning, for screenshots from a newer phonglab.
TEST_F(ShotMetadata, LaterFieldsMayBeMissingAndUnknownOnesAreWarnings) {
    const fs::path path = shot_with_render([](json& r) {
        for (const char* key : {"auto_tessellation", "exact_sphere", "exact_teapot", "exact_torus", "msaa", "float_target", "gl_renderer", "gl_version",
                                "gl_backend", "phonglab_version"}) {
            r.erase(key);
        }
        r["future"] = 1;
    });
    ShotSettings settings;
    const PresetResult result = load_scene_file(path, Scene{}, &settings);
    ASSERT_TRUE(result.ok()) << error_of(result);
    EXPECT_EQ(result.value().warnings,
              std::vector<std::string>{path.string() + " [phonglab.render]: /future: unknown key, ignored"});
    EXPECT_EQ(settings.width, 40);
    EXPECT_EQ(settings.height, 30);
}

// A parse error quotes the chunk's bytes as printable_field() writes them.
TEST_F(ShotMetadata, AParseErrorQuotesTheChunkSafely) {
    PngText text = shot();
    text[kShotRenderKey] = "{\x7f\x1b]0;title\x07}";
    const fs::path path = write_shot("bad-json.png", text);
    const std::string error = error_of(load_scene_file(path));
    EXPECT_EQ(error.rfind(path.string() + " [phonglab.render]: not valid JSON: ", 0), 0u) << error;
    EXPECT_EQ(error.find('\x7f'), std::string::npos) << error;
    EXPECT_EQ(error.find('\x1b'), std::string::npos) << error;
    EXPECT_NE(error.find("\\x7f"), std::string::npos) << error;
}

// parse_preset's messages quote the chunk's bytes as it found them (an unknown key, the token of
// a parse error); read from a PNG, they are made printable too.
TEST_F(ShotMetadata, ThePresetChunksMessagesQuoteItSafely) {
    PngText text = shot();
    std::string& preset = text[kShotPresetKey];
    preset.insert(preset.find('{') + 1, "\"\\u001b]0;title\\u0007\": 1, ");
    const fs::path warned = write_shot("warned.png", text);
    const PresetResult result = load_scene_file(warned);
    ASSERT_TRUE(result.ok()) << error_of(result);
    ASSERT_EQ(result.value().warnings.size(), 1u);
    EXPECT_EQ(result.value().warnings[0], warned.string() + " [phonglab.preset]:1:2: /\\x1b]0;title\\x07: unknown key, ignored");

    text = shot();
    text[kShotPresetKey] = "{\x7f}";
    const fs::path broken = write_shot("broken.png", text);
    const std::string error = error_of(load_scene_file(broken));
    EXPECT_EQ(error.rfind(broken.string() + " [phonglab.preset]:1:2: not valid JSON: ", 0), 0u) << error;
    EXPECT_EQ(error.find('\x7f'), std::string::npos) << error;
    EXPECT_NE(error.find("'{\\x7f'"), std::string::npos) << error;
}

}  // namespace
}  // namespace phonglab
