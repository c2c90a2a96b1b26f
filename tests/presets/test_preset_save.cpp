// Saving: the canonical text (shortest floats, fixed key order), save -> load -> save identity,
// the atomic write and every way it can fail (injected through set_save_fault_hook), and
// sanitize_file_name.
#include "tests/support/preset_test_support.hpp"

#include "presets/preset_detail.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <fcntl.h>
#include <sys/stat.h>

namespace {

using namespace preset_test;
using phonglab::SaveError;
using phonglab::SaveStep;
using phonglab::sanitize_file_name;
using phonglab::save_preset;
using phonglab::serialize_preset;

std::string text_of(const Preset& preset) {
    auto result = serialize_preset(preset);
    if (!result.ok()) {
        ADD_FAILURE() << "cannot serialise: " << result.error().message;
        return "";
    }
    return result.value();
}

std::string save_error_of(const phonglab::Result<void, SaveError>& result) {
    if (result.ok()) {
        ADD_FAILURE() << "expected the save to fail";
        return "";
    }
    EXPECT_EQ(result.error().message.find('\n'), std::string::npos) << result.error().message;
    return result.error().message;
}

// Installs a fault hook for the scope of a test.
struct ScopedFault {
    explicit ScopedFault(phonglab::SaveFaultHook hook) { phonglab::set_save_fault_hook(std::move(hook)); }
    ~ScopedFault() { phonglab::set_save_fault_hook({}); }
    ScopedFault(const ScopedFault&) = delete;
    ScopedFault& operator=(const ScopedFault&) = delete;
};

// The values a preset file holds; the rest of a Scene (camera target, term switches, ...) is
// not part of the format.
void expect_same_saved_values(const Scene& a, const Scene& b) {
    EXPECT_EQ(a.material, b.material);
    EXPECT_EQ(a.lights, b.lights);
    EXPECT_EQ(a.shape, b.shape);
    EXPECT_EQ(a.tessellation, b.tessellation);
    EXPECT_EQ(a.background, b.background);
    EXPECT_EQ(a.camera.distance, b.camera.distance);
    EXPECT_EQ(a.camera.azimuth_deg, b.camera.azimuth_deg);
    EXPECT_EQ(a.camera.elevation_deg, b.camera.elevation_deg);
    EXPECT_EQ(a.camera.fov_y_deg, b.camera.fov_y_deg);
    EXPECT_EQ(a.transform.scale, b.transform.scale);
    EXPECT_EQ(a.output, b.output);
    EXPECT_EQ(a.quality, b.quality);
}

const char* const kCanonicalDefaults = R"({
  "format": "phonglab.preset",
  "version": 1,
  "name": "default",
  "material": {
    "ambient": [0.8, 0.3, 0.2],
    "diffuse": [0.8, 0.3, 0.2],
    "specular": [0.5, 0.5, 0.5],
    "emissive": [0, 0, 0],
    "shininess": 32
  },
  "lights": [
    {
      "type": "directional",
      "direction": [-1, 1, 1],
      "position": [2, 2, 2],
      "ambient": [0.15, 0.15, 0.15],
      "diffuse": [1, 1, 1],
      "specular": [1, 1, 1],
      "attenuation": [1, 0, 0],
      "inner_deg": 15,
      "outer_deg": 25
    }
  ],
  "view": {
    "shape": "sphere",
    "tessellation": 4,
    "background": [0.05, 0.05, 0.06],
    "camera": {
      "distance": 3,
      "azimuth_deg": 0,
      "elevation_deg": 0,
      "fov_y_deg": 45
    },
    "model": {
      "scale": [1, 1, 1]
    },
    "output": {
      "tone_map": "clamp",
      "encoding": "linear"
    },
    "quality": {
      "shading": "fragment",
      "specular": "phong",
      "auto_tessellation": false,
      "exact_sphere": false,
      "msaa": 1,
      "float_target": false,
      "max_error": 0
    }
  }
}
)";

// ---------------------------------------------------------------------------------------------
// The canonical text
// ---------------------------------------------------------------------------------------------

TEST(PresetSave, CanonicalTextOfTheDefaults) {
    Preset p;
    p.name = "default";
    EXPECT_EQ(text_of(p), kCanonicalDefaults);
}

TEST(PresetSave, DefaultJsonIsTheCanonicalTextOfTheBuiltInDefaults) {
    Preset p;
    p.name = "default";
    p.sections.view = false;
    EXPECT_EQ(text_of(p), read_text(default_path()));
}

TEST(PresetSave, SectionsLeftOutAreNotWritten) {
    Preset p;
    p.sections = {.light = false, .view = false};
    const std::string text = text_of(p);
    EXPECT_FALSE(contains(text, "\"light")) << text;
    EXPECT_FALSE(contains(text, "\"view\"")) << text;
    EXPECT_TRUE(contains(text, "    \"shininess\": 32\n  }\n}\n")) << text;
    p.sections = {.light = false, .view = true};
    EXPECT_TRUE(contains(text_of(p), "\"shininess\": 32\n  },\n  \"view\": {\n")) << text_of(p);
}

TEST(PresetSave, FloatsAreTheShortestDecimalThatReadsBack) {
    Preset p;
    p.scene.material.diffuse = {0.8f, 0.1f, 1.0f / 3.0f};
    p.scene.material.ambient = {1e-5f, 64.0f, 0.07568f};
    p.scene.material.shininess = static_cast<float>(0.21794872 * 128.0);
    p.scene.camera.distance = 10.0 / 3.0;  // a double: 16-17 digits
    p.scene.transform.scale = {0.001, 2.5, 1e3};
    const std::string text = text_of(p);
    EXPECT_TRUE(contains(text, "\"diffuse\": [0.8, 0.1, 0.33333334]")) << text;
    EXPECT_TRUE(contains(text, "\"ambient\": [1e-05, 64, 0.07568]")) << text;
    EXPECT_TRUE(contains(text, "\"shininess\": 27.897436\n")) << text;
    EXPECT_TRUE(contains(text, "\"distance\": 3.3333333333333335,")) << text;
    EXPECT_TRUE(contains(text, "\"scale\": [0.001, 2.5, 1000]")) << text;
    EXPECT_FALSE(contains(text, "0.800000011920929")) << text;
}

TEST(PresetSave, TheNameIsEscaped) {
    Preset p;
    p.name = "a \"quoted\" \\ name\n\t\x01\x1f/é 金 \xF0\x9F\x98\x80";
    const std::string text = text_of(p);
    EXPECT_TRUE(contains(text, R"("name": "a \"quoted\" \\ name\n\t\u0001\u001f/é 金 )")) << text;
    const Preset back = expect_preset(parse_preset(text, "n.json"));
    EXPECT_EQ(back.name, p.name);
    EXPECT_EQ(text_of(back), text);
}

TEST(PresetSave, RefusesWhatWouldNotLoad) {
    Preset p;
    p.name = "bad\xFF";
    auto r = serialize_preset(p);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, "the name is not valid UTF-8");

    Preset q;
    q.scene.material.shininess = -1.0f;
    r = serialize_preset(q);
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(starts_with(r.error().message, "material.shininess: ")) << r.error().message;

    Preset n;
    n.scene.material.diffuse.y = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(serialize_preset(n).ok());
    n.scene.material.diffuse.y = 0.5f;
    n.scene.lights[0].direction = glm::vec3(0.0f);
    EXPECT_FALSE(serialize_preset(n).ok());
    // 1e-30f is above 1e-30 in double, but no direction to the shading; saved as "1e-30" it would
    // not load again.
    n.scene.lights[0].direction = glm::vec3(1e-30f, 0.0f, 0.0f);
    EXPECT_FALSE(serialize_preset(n).ok());
}

// A preset over the loader's size limit would save and never load again: refused (an MTL's
// newmtl line can be 64 MiB long).
TEST(PresetSave, RefusesWhatWouldBeOverTheLoadersSizeLimit) {
    Preset p;
    p.name = std::string(phonglab::kMaxPresetBytes, 'n');
    const auto r = serialize_preset(p);
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(starts_with(r.error().message, "the preset would be ")) << r.error().message;
    EXPECT_TRUE(contains(r.error().message, " bytes, over the 1048576-byte limit for presets"))
        << r.error().message;
    p.name = std::string(phonglab::kMaxPresetBytes / 2, 'n');
    const auto fits = serialize_preset(p);
    ASSERT_TRUE(fits.ok());
    EXPECT_EQ(expect_preset(parse_preset(fits.value(), "big.json")).name, p.name);
}

// save -> load -> save is byte-identical, and the load gives back every value exactly.
void expect_round_trip(const Preset& p) {
    const std::string text = text_of(p);
    const Preset back = expect_preset(parse_preset(text, "rt.json"));
    EXPECT_EQ(back.name, p.name);
    EXPECT_EQ(back.sections, p.sections);
    expect_same_saved_values(back.scene, p.scene);
    EXPECT_EQ(text_of(back), text);
}

TEST(PresetSave, EdgeValuesRoundTrip) {
    const float denormal = std::numeric_limits<float>::denorm_min();
    const float tiny = std::numeric_limits<float>::min();
    const float below_max = std::nextafter(64.0f, 0.0f);
    Preset p;
    p.scene.material.ambient = {denormal, tiny, below_max};
    p.scene.material.diffuse = {0.1f, 0.2f, 0.3f};
    p.scene.material.specular = {std::nextafter(1.0f, 2.0f), std::nextafter(1.0f, 0.0f), 1e-38f};
    p.scene.material.emissive = {64.0f, 0.0f, 3.4028e-30f};
    p.scene.material.shininess = std::nextafter(10000.0f, 0.0f);
    p.scene.lights[0].direction = {-1e6f, 1e-30f, -0.0f};
    p.scene.camera.distance = std::nextafter(50.0, 0.0);
    p.scene.camera.azimuth_deg = -360.0;
    p.scene.camera.elevation_deg = 0.1 + 0.2;
    p.scene.camera.fov_y_deg = 5.0;
    p.scene.transform.scale = {1e-3, std::nextafter(1e3, 0.0), 1.0 / 7.0};
    p.scene.tessellation = 7;
    p.scene.shape = phonglab::Shape::Torus;
    p.scene.output = {phonglab::ToneMap::Reinhard, phonglab::Encoding::Srgb};
    p.scene.quality = {phonglab::ShadingFrequency::Flat, phonglab::SpecularModel::Blinn};
    expect_round_trip(p);
}

TEST(PresetSave, QualityIsWrittenWithTheViewInCanonicalForm) {
    Preset p;
    p.scene.quality = {phonglab::ShadingFrequency::Vertex, phonglab::SpecularModel::Blinn};
    const std::string text = text_of(p);
    EXPECT_TRUE(contains(text, "      \"encoding\": \"linear\"\n    },\n    \"quality\": {\n"
                               "      \"shading\": \"vertex\",\n      \"specular\": \"blinn\",\n"
                               "      \"auto_tessellation\": false,\n      \"exact_sphere\": false,\n"
                               "      \"msaa\": 1,\n      \"float_target\": false,\n      \"max_error\": 0\n    }\n  }\n}\n"))
        << text;
    // The quality is part of the view: no view block, no quality.
    p.sections.view = false;
    EXPECT_FALSE(contains(text_of(p), "quality")) << text_of(p);
}

TEST(PresetSave, TheQualitySwitchesRoundTripAndAreChecked) {
    Preset p;
    p.name = "switches";
    p.scene.quality = {phonglab::ShadingFrequency::Fragment, phonglab::SpecularModel::Phong, true, true, 4, true};
    const std::string text = text_of(p);
    EXPECT_TRUE(contains(text, "\"msaa\": 4,\n")) << text;
    expect_round_trip(p);
    const Preset back = expect_preset(parse_preset(text, "s.json"));
    EXPECT_EQ(back.scene.quality, p.scene.quality);
    std::string bad = text;
    bad.replace(bad.find("\"msaa\": 4"), 9, "\"msaa\": 3");
    const auto result = parse_preset(bad, "s.json");
    ASSERT_FALSE(result.ok());
    EXPECT_TRUE(contains(result.error().message, "/view/quality/msaa: must be 1, 4 or 8, got 3"))
        << result.error().message;
}

// The silhouette budget is written only where there is one (files without it stay as they
// were), round-trips, and is checked against the parameter table's range.
TEST(PresetSave, TheSilhouetteBudgetRoundTripsAndIsChecked) {
    Preset p;
    p.name = "edges";
    EXPECT_FALSE(contains(text_of(p), "max_edge_error")) << text_of(p);
    p.scene.quality.max_edge_error = 2.5;
    const std::string text = text_of(p);
    EXPECT_TRUE(contains(text, "\"max_error\": 0,\n      \"max_edge_error\": 2.5\n")) << text;
    expect_round_trip(p);
    EXPECT_EQ(expect_preset(parse_preset(text, "e.json")).scene.quality.max_edge_error, 2.5);
    std::string bad = text;
    bad.replace(bad.find("2.5"), 3, "-1");
    const auto result = parse_preset(bad, "e.json");
    ASSERT_FALSE(result.ok());
    EXPECT_TRUE(contains(result.error().message, "/view/quality/max_edge_error")) << result.error().message;
    EXPECT_TRUE(contains(result.error().message, "e.json")) << result.error().message;
}

// The exact teapot and the exact torus are written only where they are on (files without them
// stay as they were), and round-trip; a value not true or false is named by its pointer.
TEST(PresetSave, TheExactTeapotAndTorusRoundTripAndAreChecked) {
    for (const bool teapot : {true, false}) {
        const std::string key = teapot ? "exact_teapot" : "exact_torus";
        SCOPED_TRACE(key);
        Preset p;
        p.name = teapot ? "teapot" : "torus";
        p.scene.shape = teapot ? phonglab::Shape::Teapot : phonglab::Shape::Torus;
        EXPECT_FALSE(contains(text_of(p), key)) << text_of(p);
        (teapot ? p.scene.quality.exact_teapot : p.scene.quality.exact_torus) = true;
        const std::string text = text_of(p);
        EXPECT_TRUE(contains(text, "\"exact_sphere\": false,\n      \"" + key + "\": true,\n")) << text;
        expect_round_trip(p);
        const phonglab::Quality read = expect_preset(parse_preset(text, "t.json")).scene.quality;
        EXPECT_EQ(read.exact_teapot, teapot);
        EXPECT_EQ(read.exact_torus, !teapot);
        std::string bad = text;
        bad.replace(bad.find("\"" + key + "\": true"), key.size() + 8, "\"" + key + "\": 1   ");
        const auto result = parse_preset(bad, "t.json");
        ASSERT_FALSE(result.ok());
        EXPECT_TRUE(contains(result.error().message, "/view/quality/" + key)) << result.error().message;
        EXPECT_TRUE(contains(result.error().message, "t.json")) << result.error().message;
    }
}

TEST(PresetSave, EveryQualityRoundTrips) {
    for (const auto frequency :
         {phonglab::ShadingFrequency::Flat, phonglab::ShadingFrequency::Vertex, phonglab::ShadingFrequency::Fragment}) {
        for (const auto specular : {phonglab::SpecularModel::Phong, phonglab::SpecularModel::Blinn}) {
            SCOPED_TRACE(std::string(phonglab::to_string(frequency)) + "/" + std::string(phonglab::to_string(specular)));
            Preset p;
            p.name = "q";
            p.scene.quality = {frequency, specular};
            const std::string text = text_of(p);
            EXPECT_TRUE(contains(text, "\"shading\": \"" + std::string(phonglab::to_string(frequency)) + "\",\n")) << text;
            EXPECT_TRUE(contains(text, "\"specular\": \"" + std::string(phonglab::to_string(specular)) + "\",\n")) << text;
            expect_round_trip(p);
            // And loading onto a base with another quality gives the file's.
            const Preset back = expect_preset(parse_preset(text, "q.json", distinctive_scene()));
            EXPECT_EQ(back.scene.quality, p.scene.quality);
        }
    }
}

// A texture path from random pieces: folders, spaces, quotes and backslashes (escaped when
// written), control characters, and UTF-8 of 2, 3 and 4 bytes; absolute or relative.
std::string random_texture_name(std::mt19937& rng) {
    static const char* const kPieces[] = {
        "wood", "/", "../", "./", " ", "-", "_", ".png", ".jpg", "\"", "\\", "\t", "\x01", "\x1f", "\x7f",
        "é", "ß", "木目", "テクスチャ", "\xF0\x9F\x98\x80", "\xF0\x9F\xA7\xB1", "Ω", "\xE2\x80\x8B",
    };
    std::string name = rng() % 4 == 0 ? "/" : "";
    const std::size_t count = 1 + rng() % 8;
    for (std::size_t k = 0; k < count; ++k) name += kPieces[rng() % std::size(kPieces)];
    return name;
}

TEST(PresetSave, RandomScenesRoundTrip) {
    std::mt19937 rng(20240611);
    const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    // Uniform in the bits, to reach every exponent: a random float in [0, max].
    const auto any_float = [&](float max) {
        for (;;) {
            const auto bits = static_cast<std::uint32_t>(rng()) & 0x7fffffffu;
            float f = 0.0f;
            std::memcpy(&f, &bits, sizeof f);
            if (std::isfinite(f) && f <= max) return f;
        }
    };
    const auto colour = [&] { return glm::vec3(any_float(64.0f), static_cast<float>(uniform(0, 64)), any_float(1.0f)); };
    for (int i = 0; i < 300; ++i) {
        Preset p;
        p.name = "scene " + std::to_string(i);
        Scene& s = p.scene;
        s.material = {colour(), colour(), colour(), colour(),
                      i % 2 ? any_float(10000.0f) : static_cast<float>(uniform(0, 10000)), "", false};
        // A texture in two of three: random pieces, ASCII, escapes and UTF-8 of every length.
        if (rng() % 3 != 0) {
            s.material.diffuse_texture = random_texture_name(rng);
            s.material.texture_ambient = (rng() % 2) == 0;
        }
        // 0 to kMaxLights lights of every type, every member random (a directional light's
        // position and cone too: they are saved whatever the type).
        s.lights.resize(rng() % (phonglab::kMaxLights + 1));
        for (phonglab::Light& l : s.lights) {
            l.type = static_cast<phonglab::LightType>(rng() % 3);
            l.direction = {static_cast<float>(uniform(-1e6, 1e6)), any_float(1e6f), -any_float(1.0f)};
            l.position = {static_cast<float>(uniform(-1e4, 1e4)), -any_float(1e4f), any_float(1.0f)};
            l.ambient = colour();
            l.diffuse = colour();
            l.specular = colour();
            l.attenuation = {std::max(0.001f, any_float(1000.0f)), any_float(1000.0f), static_cast<float>(uniform(0, 1))};
            const float a = any_float(90.0f), b = static_cast<float>(uniform(0, 90));
            l.inner_deg = std::min(a, b);
            l.outer_deg = std::max(a, b);
        }
        s.shape = static_cast<phonglab::Shape>(rng() % 4);
        s.tessellation = static_cast<int>(rng() % 8);
        s.background = colour();
        s.camera.distance = uniform(0.5, 50);
        s.camera.azimuth_deg = uniform(-360, 360);
        s.camera.elevation_deg = uniform(-89, 89);
        s.camera.fov_y_deg = uniform(5, 120);
        s.transform.scale = {uniform(1e-3, 1e3), uniform(1e-3, 1), uniform(1, 1e3)};
        s.output = {static_cast<phonglab::ToneMap>(rng() % 2), static_cast<phonglab::Encoding>(rng() % 2)};
        s.quality = {static_cast<phonglab::ShadingFrequency>(rng() % 3), static_cast<phonglab::SpecularModel>(rng() % 2)};
        p.sections = {.light = (rng() % 2) == 0, .view = (rng() % 2) == 0};
        if (!phonglab::validate(s).ok()) continue;  // a zero-ish direction, rarely
        SCOPED_TRACE(i);
        const std::string text = text_of(p);
        const Preset back = expect_preset(parse_preset(text, "rt.json"));
        EXPECT_EQ(back.scene.material, s.material);
        if (p.sections.light) {
            EXPECT_EQ(back.scene.lights, s.lights);
        }
        if (p.sections.view) {
            EXPECT_EQ(back.scene.camera, s.camera);
            EXPECT_EQ(back.scene.transform.scale, s.transform.scale);
            EXPECT_EQ(back.scene.background, s.background);
            EXPECT_EQ(back.scene.quality, s.quality);
        }
        EXPECT_EQ(text_of(back), text);
        if (HasFailure()) break;
    }
}

// ---------------------------------------------------------------------------------------------
// The diffuse texture
// ---------------------------------------------------------------------------------------------

TEST(PresetSave, TheTextureIsWrittenAfterTheShininessOnlyWhenThereIsOne) {
    Preset p;
    p.sections = {.light = false, .view = false};
    p.scene.material.texture_ambient = true;  // means nothing without a texture: not written
    EXPECT_FALSE(contains(text_of(p), "texture")) << text_of(p);
    p.scene.material.diffuse_texture = "textures/wood.png";
    EXPECT_TRUE(contains(text_of(p), "    \"shininess\": 32,\n    \"diffuse_texture\": \"textures/wood.png\",\n"
                                     "    \"texture_ambient\": true\n  }\n}\n"))
        << text_of(p);
    p.scene.material.texture_ambient = false;
    EXPECT_TRUE(contains(text_of(p), "\"diffuse_texture\": \"textures/wood.png\",\n    \"texture_ambient\": false\n  }\n"))
        << text_of(p);
    expect_round_trip(p);
    // Before the lights and the view when they are written.
    p.sections = {};
    const std::string text = text_of(p);
    EXPECT_TRUE(contains(text, "    \"texture_ambient\": false\n  },\n  \"lights\": [\n")) << text;
    expect_round_trip(p);
}

TEST(PresetSave, TexturePathsAreKeptAsGivenAndEscaped) {
    for (const std::string texture : {"wood.png", "../shared/wood.png", "/abs/path/to/wood.png", "C:\\maps\\wood.png",
                                      "a \"quoted\" name\t.png", "木目/テクスチャ é \xF0\x9F\x98\x80.png", "\x01"}) {
        SCOPED_TRACE(texture);
        Preset p;
        p.name = "t";
        p.scene.material.diffuse_texture = texture;
        p.scene.material.texture_ambient = texture.size() % 2 == 0;
        expect_round_trip(p);
        const Preset back = expect_preset(parse_preset(text_of(p), "t.json"));
        EXPECT_EQ(back.scene.material.diffuse_texture, texture);
        EXPECT_EQ(back.scene.material.texture_ambient, p.scene.material.texture_ambient);
        EXPECT_TRUE(back.warnings.empty());
    }
    Preset p;
    p.scene.material.diffuse_texture = "a \"b\" \\ \n";
    EXPECT_TRUE(contains(text_of(p), R"("diffuse_texture": "a \"b\" \\ \n",)")) << text_of(p);
}

TEST(PresetSave, RefusesTexturePathsThatWouldNotLoad) {
    Preset p;
    p.scene.material.diffuse_texture = "wood\xFF.png";
    auto r = serialize_preset(p);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, "material.diffuse_texture: the path is not valid UTF-8");
    p.scene.material.diffuse_texture = std::string("wo\0od.png", 7);
    r = serialize_preset(p);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, "material.diffuse_texture: the path holds a NUL character");
}

TEST(PresetSave, ResolveTexturePath) {
    using phonglab::resolve_texture_path;
    EXPECT_EQ(resolve_texture_path("presets/gold.json", "wood.png"), fs::path("presets/wood.png"));
    EXPECT_EQ(resolve_texture_path("/home/a/presets/gold.json", "maps/wood.png"), fs::path("/home/a/presets/maps/wood.png"));
    EXPECT_EQ(resolve_texture_path("/home/a/presets/gold.json", "../wood.png"), fs::path("/home/a/presets/../wood.png"));
    EXPECT_EQ(resolve_texture_path("/home/a/presets/gold.json", "/srv/wood.png"), fs::path("/srv/wood.png"));
    EXPECT_EQ(resolve_texture_path("gold.json", "wood.png"), fs::path("wood.png"));  // the working folder
    EXPECT_EQ(resolve_texture_path("shots/gold.png", "木目.png"), fs::path("shots/木目.png"));
}

// ---------------------------------------------------------------------------------------------
// The lights
// ---------------------------------------------------------------------------------------------

std::vector<phonglab::Light> one_of_each_type() {
    phonglab::Light sun;
    sun.direction = {0.0f, 3.0f, 3.0f};
    sun.ambient = glm::vec3(0.2f);
    phonglab::Light bulb;
    bulb.type = phonglab::LightType::Point;
    bulb.position = {1.0f, -2.0f, 3.5f};
    bulb.attenuation = {1.0f, 0.09f, 0.032f};
    bulb.ambient = glm::vec3(0.0f);
    phonglab::Light spot;
    spot.type = phonglab::LightType::Spot;
    spot.position = {0.0f, 4.0f, 0.0f};
    spot.direction = {0.0f, 1.0f, 0.0f};
    spot.inner_deg = 12.5f;
    spot.outer_deg = 17.5f;
    spot.attenuation = {0.001f, 0.0f, 0.1f};
    return {sun, bulb, spot};
}

TEST(PresetSave, EveryLightTypeIsWrittenWithEveryMember) {
    Preset p;
    p.name = "three";
    p.scene.lights = one_of_each_type();
    p.sections.view = false;
    const std::string text = text_of(p);
    EXPECT_TRUE(contains(text, R"(
  "lights": [
    {
      "type": "directional",
      "direction": [0, 3, 3],
      "position": [2, 2, 2],
      "ambient": [0.2, 0.2, 0.2],
      "diffuse": [1, 1, 1],
      "specular": [1, 1, 1],
      "attenuation": [1, 0, 0],
      "inner_deg": 15,
      "outer_deg": 25
    },
    {
      "type": "point",
      "direction": [-1, 1, 1],
      "position": [1, -2, 3.5],
      "ambient": [0, 0, 0],
      "diffuse": [1, 1, 1],
      "specular": [1, 1, 1],
      "attenuation": [1, 0.09, 0.032],
      "inner_deg": 15,
      "outer_deg": 25
    },
    {
      "type": "spot",
      "direction": [0, 1, 0],
      "position": [0, 4, 0],
      "ambient": [0.15, 0.15, 0.15],
      "diffuse": [1, 1, 1],
      "specular": [1, 1, 1],
      "attenuation": [0.001, 0, 0.1],
      "inner_deg": 12.5,
      "outer_deg": 17.5
    }
  ]
}
)")) << text;
    EXPECT_FALSE(contains(text, "\"light\"")) << "the old block is never written: " << text;
    expect_round_trip(p);
    // Each on its own.
    for (const phonglab::Light& light : one_of_each_type()) {
        SCOPED_TRACE(std::string(phonglab::to_string(light.type)));
        Preset one;
        one.scene.lights = {light};
        expect_round_trip(one);
    }
}

// A rect light is written with its edges; other lights without them (their files unchanged).
TEST(PresetSave, RectLightsRoundTripWithTheirEdges) {
    Preset p;
    p.name = "rect";
    phonglab::Light panel;
    panel.type = phonglab::LightType::Rect;
    panel.position = {0.0f, 1.6f, 1.2f};
    panel.edge_u = {1.2f, 0.0f, 0.0f};
    panel.edge_v = {0.0f, -0.6f, 0.8f};
    p.scene.lights = one_of_each_type();
    p.scene.lights.push_back(panel);
    p.sections.view = false;
    const std::string text = text_of(p);
    EXPECT_TRUE(contains(text, "      \"outer_deg\": 25,\n      \"edges\": [[1.2, 0, 0], [0, -0.6, 0.8]]\n    }")) << text;
    EXPECT_EQ(text.find("\"edges\""), text.rfind("\"edges\"")) << "only the rect light has edges: " << text;
    expect_round_trip(p);
    p.scene.lights.back().edge_v = {2.4f, 0.0f, 0.0f};  // parallel to u: no area
    const auto r = serialize_preset(p);
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(starts_with(r.error().message, "lights[3].edges: a rect light needs two edges")) << r.error().message;
}

TEST(PresetSave, NoLightsRoundTripAsAnEmptyList) {
    Preset p;
    p.name = "dark";
    p.scene.lights.clear();
    const std::string text = text_of(p);
    EXPECT_TRUE(contains(text, "  },\n  \"lights\": [],\n  \"view\": {\n")) << text;
    expect_round_trip(p);
    // Onto a base with lights: the empty list takes them away.
    const Preset back = expect_preset(parse_preset(text, "dark.json", distinctive_scene()));
    EXPECT_TRUE(back.scene.lights.empty());
    p.sections.view = false;
    EXPECT_TRUE(contains(text_of(p), "  },\n  \"lights\": []\n}\n")) << text_of(p);
}

TEST(PresetSave, EightLightsRoundTripAndNineAreRefused) {
    Preset p;
    p.scene.lights.clear();
    for (int i = 0; i < phonglab::kMaxLights; ++i) p.scene.lights.push_back(one_of_each_type()[static_cast<std::size_t>(i % 3)]);
    expect_round_trip(p);
    p.scene.lights.push_back(phonglab::Light{});
    const auto r = serialize_preset(p);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, "lights: at most 8 lights, got 9");
}

TEST(PresetSave, LightsOutOfRangeAreRefusedWithTheTablesWords) {
    Preset p;
    p.scene.lights = one_of_each_type();
    p.scene.lights[2].inner_deg = 30.0f;
    auto r = serialize_preset(p);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, "lights[2].inner_deg: must be at most outer_deg (17.5), got 30");
    p.scene.lights = one_of_each_type();
    p.scene.lights[1].attenuation.x = 0.0f;
    r = serialize_preset(p);
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(starts_with(r.error().message, "lights[1].attenuation: k_c")) << r.error().message;
}

TEST(PresetSave, AnOldLightFileSavesAsLights) {
    const std::string old = minimal("", R"(, "light": {"direction": [0, 3, 3], "ambient": [0.2, 0.2, 0.2]})");
    const Preset loaded = expect_preset(parse_preset(old, "old.json"));
    const std::string text = text_of(loaded);
    EXPECT_TRUE(contains(text, "\"lights\": [\n    {\n      \"type\": \"directional\",\n      \"direction\": [0, 3, 3],\n"))
        << text;
    EXPECT_FALSE(contains(text, "\"light\"")) << text;
    EXPECT_FALSE(contains(text, "\"view\"")) << "the file had no view: " << text;
    const Preset back = expect_preset(parse_preset(text, "new.json"));
    EXPECT_EQ(back.scene.lights, loaded.scene.lights);
    EXPECT_EQ(text_of(back), text);
    // The library's gold, which the old form used to carry, is the same light.
    const Preset gold = expect_preset(load_preset(library_file("gold.json")));
    EXPECT_EQ(gold.scene.lights, back.scene.lights);
}

// ---------------------------------------------------------------------------------------------
// The atomic write
// ---------------------------------------------------------------------------------------------

class PresetSaveFiles : public TempDir {
protected:
    void SetUp() override {
        TempDir::SetUp();
        target_ = dir_ / "gold.json";
        preset_.name = "gold";
        preset_.scene.material.shininess = 51.2f;
    }
    // An existing file the failed saves must leave alone.
    void write_old() { write_text(target_, old_); }
    void expect_old_untouched() {
        EXPECT_EQ(read_text(target_), old_);
        EXPECT_EQ(names_in(dir_), std::vector<std::string>{"gold.json"}) << "a temporary file was left";
    }
    fs::path target_;
    Preset preset_;
    const std::string old_ = "the previous bytes, not even JSON\n";
};

TEST_F(PresetSaveFiles, WritesTheCanonicalTextAndNothingElse) {
    ASSERT_TRUE(save_preset(target_, preset_).ok());
    EXPECT_EQ(read_text(target_), text_of(preset_));
    EXPECT_EQ(names_in(dir_), std::vector<std::string>{"gold.json"});
}

TEST_F(PresetSaveFiles, SaveLoadSaveIsByteIdentical) {
    Preset p;
    p.name = "distinctive";
    p.scene = distinctive_scene();
    ASSERT_TRUE(save_preset(target_, p).ok());
    const std::string first = read_text(target_);
    const Preset loaded = expect_preset(load_preset(target_));
    expect_same_saved_values(loaded.scene, p.scene);
    const fs::path again = dir_ / "again.json";
    ASSERT_TRUE(save_preset(again, loaded).ok());
    EXPECT_EQ(read_text(again), first);
}

TEST_F(PresetSaveFiles, NameAndSceneOverloadWritesEveryBlock) {
    ASSERT_TRUE(save_preset(target_, "gold", Scene{}).ok());
    const Preset back = expect_preset(load_preset(target_));
    EXPECT_EQ(back.name, "gold");
    EXPECT_EQ(back.sections, (phonglab::PresetSections{.light = true, .view = true}));
}

TEST_F(PresetSaveFiles, ReplacesAnExistingFileAndKeepsItsPermissions) {
    write_old();
    fs::permissions(target_, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    ASSERT_TRUE(save_preset(target_, preset_).ok());
    EXPECT_EQ(read_text(target_), text_of(preset_));
    EXPECT_EQ(fs::status(target_).permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    EXPECT_EQ(names_in(dir_), std::vector<std::string>{"gold.json"});
}

TEST_F(PresetSaveFiles, EveryStepIsTakenInOrder) {
    std::vector<SaveStep> steps;
    const ScopedFault fault([&](SaveStep step) {
        steps.push_back(step);
        return 0;
    });
    ASSERT_TRUE(save_preset(target_, preset_).ok());
    const std::vector<SaveStep> expected{SaveStep::CreateTemp, SaveStep::Write, SaveStep::Sync, SaveStep::Close,
                                         SaveStep::Rename};
    EXPECT_EQ(steps, expected);
}

TEST_F(PresetSaveFiles, TemporaryNameClashIsRetried) {
    int calls = 0;
    const ScopedFault fault([&](SaveStep step) { return step == SaveStep::CreateTemp && calls++ < 3 ? EEXIST : 0; });
    ASSERT_TRUE(save_preset(target_, preset_).ok());
    EXPECT_EQ(read_text(target_), text_of(preset_));
    EXPECT_EQ(names_in(dir_), std::vector<std::string>{"gold.json"});
}

struct Fault {
    SaveStep step;
    int error;
    const char* what;  // the message's words for the step
};

TEST_F(PresetSaveFiles, AFailureAtAnyStepLeavesTheOldFileAndNoTemporary) {
    const Fault faults[] = {
        {SaveStep::CreateTemp, EACCES, "cannot create a temporary file in "},   // read-only folder
        {SaveStep::CreateTemp, EROFS, "cannot create a temporary file in "},    // read-only file system
        {SaveStep::Write, ENOSPC, "cannot write the temporary file: "},        // disk full
        {SaveStep::Write, EDQUOT, "cannot write the temporary file: "},
        {SaveStep::Sync, EIO, "cannot sync the temporary file: "},
        {SaveStep::Close, EIO, "cannot close the temporary file: "},
        {SaveStep::Rename, EXDEV, "cannot move the temporary file into place: "},
        {SaveStep::Rename, EISDIR, "cannot move the temporary file into place: "},
    };
    for (const Fault& f : faults) {
        SCOPED_TRACE(f.what + std::string(std::strerror(f.error)));
        write_old();
        const ScopedFault fault([&](SaveStep step) { return step == f.step ? f.error : 0; });
        const std::string m = save_error_of(save_preset(target_, preset_));
        EXPECT_TRUE(starts_with(m, target_.string() + ": cannot save: " + f.what)) << m;
        EXPECT_TRUE(contains(m, std::strerror(f.error))) << m;
        EXPECT_TRUE(contains(m, "(the existing file is unchanged)")) << m;
        expect_old_untouched();
    }
}

TEST_F(PresetSaveFiles, DiskFullMessageExactly) {
    write_old();
    const ScopedFault fault([](SaveStep step) { return step == SaveStep::Write ? ENOSPC : 0; });
    EXPECT_EQ(save_error_of(save_preset(target_, preset_)),
              target_.string() + ": cannot save: cannot write the temporary file: No space left on device (the "
                                 "existing file is unchanged)");
    expect_old_untouched();
}

TEST_F(PresetSaveFiles, AFailedFirstSaveLeavesNoFile) {
    const ScopedFault fault([](SaveStep step) { return step == SaveStep::Sync ? EIO : 0; });
    const std::string m = save_error_of(save_preset(target_, preset_));
    EXPECT_TRUE(contains(m, "(nothing was written)")) << m;
    EXPECT_TRUE(names_in(dir_).empty());
}

TEST_F(PresetSaveFiles, ReadOnlyFolderByPermissions) {
    if (::geteuid() == 0) {
        GTEST_SKIP() << "running as root, where a read-only folder mode does not stop writes; "
                        "AFailureAtAnyStepLeavesTheOldFileAndNoTemporary covers EACCES through the fault hook";
    }
    write_old();
    fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec);
    const std::string m = save_error_of(save_preset(target_, preset_));
    fs::permissions(dir_, fs::perms::owner_all);
    EXPECT_TRUE(contains(m, "Permission denied")) << m;
    expect_old_untouched();
}

TEST_F(PresetSaveFiles, RefusesToReplaceADirectory) {
    fs::create_directory(target_);
    write_text(target_ / "inside.txt", "x");
    EXPECT_EQ(save_error_of(save_preset(target_, preset_)),
              target_.string() + ": cannot save: is a directory, not a regular file; refusing to replace it (the "
                                 "existing file is unchanged)");
    EXPECT_TRUE(fs::is_directory(target_));
    EXPECT_EQ(read_text(target_ / "inside.txt"), "x");
    EXPECT_EQ(names_in(dir_), std::vector<std::string>{"gold.json"});
}

// A device would do too, but never /dev/full or any real device: a bug here would replace the
// node. A FIFO in the test's own folder takes the same path.
TEST_F(PresetSaveFiles, RefusesToReplaceAFifo) {
    ASSERT_EQ(::mkfifo(target_.c_str(), 0600), 0) << std::strerror(errno);
    const std::string m = save_error_of(save_preset(target_, preset_));
    EXPECT_TRUE(contains(m, "is a FIFO (named pipe), not a regular file; refusing to replace it")) << m;
    EXPECT_EQ(fs::status(target_).type(), fs::file_type::fifo);
    EXPECT_EQ(names_in(dir_), std::vector<std::string>{"gold.json"});
}

TEST_F(PresetSaveFiles, RefusesToReplaceASymbolicLink) {
    write_text(dir_ / "real.json", old_);
    fs::create_symlink("real.json", target_);
    const std::string m = save_error_of(save_preset(target_, preset_));
    EXPECT_TRUE(contains(m, "is a symbolic link; refusing to replace it")) << m;
    EXPECT_TRUE(fs::is_symlink(target_));
    EXPECT_EQ(read_text(dir_ / "real.json"), old_);
    EXPECT_EQ(names_in(dir_), (std::vector<std::string>{"gold.json", "real.json"}));
}

TEST_F(PresetSaveFiles, MissingFolder) {
    const fs::path path = dir_ / "no" / "such" / "gold.json";
    const std::string m = save_error_of(save_preset(path, preset_));
    EXPECT_TRUE(starts_with(m, path.string() + ": cannot save: cannot create a temporary file in ")) << m;
    EXPECT_TRUE(contains(m, "No such file or directory (nothing was written)")) << m;
}

TEST_F(PresetSaveFiles, NotAFileName) {
    EXPECT_TRUE(contains(save_error_of(save_preset(dir_ / "..", preset_)), "not a file name"));
    EXPECT_TRUE(contains(save_error_of(save_preset(fs::path(dir_.string() + "/"), preset_)), "not a file name"));
}

TEST_F(PresetSaveFiles, InvalidSceneWritesNothing) {
    preset_.scene.material.shininess = 1e9f;
    const std::string m = save_error_of(save_preset(target_, preset_));
    EXPECT_TRUE(starts_with(m, target_.string() + ": cannot save: material.shininess: ")) << m;
    EXPECT_TRUE(names_in(dir_).empty());
}

TEST_F(PresetSaveFiles, PathWithoutAFolderIsTheWorkingDirectory) {
    const fs::path before = fs::current_path();
    fs::current_path(dir_);
    const auto result = save_preset("plain.json", preset_);
    fs::current_path(before);
    ASSERT_TRUE(result.ok()) << result.error().message;
    EXPECT_EQ(read_text(dir_ / "plain.json"), text_of(preset_));
    EXPECT_EQ(names_in(dir_), std::vector<std::string>{"plain.json"});
}

// save_preset(..., Replace::Never): what import uses so that no file is ever replaced.
TEST_F(PresetSaveFiles, NoReplaceCreatesTheFile) {
    ASSERT_TRUE(save_preset(target_, preset_, phonglab::Replace::Never).ok());
    EXPECT_EQ(read_text(target_), text_of(preset_));
    EXPECT_EQ(names_in(dir_), std::vector<std::string>{"gold.json"});
}

TEST_F(PresetSaveFiles, NoReplaceLeavesAnExistingFileAndSaysItExists) {
    write_old();
    const auto saved = save_preset(target_, preset_, phonglab::Replace::Never);
    ASSERT_FALSE(saved.ok());
    EXPECT_TRUE(saved.error().exists);
    EXPECT_EQ(saved.error().message, target_.string() + ": cannot save: exists; not replaced (the existing file is unchanged)");
    expect_old_untouched();
}

// The racing process: the file appears after save_preset looked, just before the last step.
TEST_F(PresetSaveFiles, NoReplaceLeavesAFileCreatedBehindItsBack) {
    for (const bool link_fallback : {false, true}) {
        SCOPED_TRACE(link_fallback ? "link(2) fallback" : "renameat2(RENAME_NOREPLACE)");
        fs::remove(target_);
        phonglab::set_no_replace_link_fallback(link_fallback);
        const ScopedFault fault([&](SaveStep step) {
            if (step == SaveStep::Rename) write_old();
            return 0;
        });
        const auto saved = save_preset(target_, preset_, phonglab::Replace::Never);
        phonglab::set_no_replace_link_fallback(false);
        ASSERT_FALSE(saved.ok());
        EXPECT_TRUE(saved.error().exists);
        EXPECT_EQ(saved.error().message,
                  target_.string() + ": cannot save: exists; not replaced (the existing file is unchanged)");
        expect_old_untouched();
    }
}

TEST_F(PresetSaveFiles, AnOrdinaryFailureIsNotExists) {
    write_old();
    const ScopedFault fault([](SaveStep step) { return step == SaveStep::Sync ? EIO : 0; });
    const auto saved = save_preset(target_, preset_);
    ASSERT_FALSE(saved.ok());
    EXPECT_FALSE(saved.error().exists);
}

// ---------------------------------------------------------------------------------------------
// File names
// ---------------------------------------------------------------------------------------------

TEST(SanitizeFileName, Examples) {
    const std::pair<std::string, std::string> cases[] = {
        {"emerald", "emerald"},
        {"black plastic", "black-plastic"},
        {"Gold (polished) #2", "Gold-(polished)-#2"},
        {"", "untitled"},
        {"...", "untitled"},
        {" - . - ", "untitled"},
        {"../../etc/passwd", "etc-passwd"},
        {"a/b\\c", "a-b-c"},
        {".hidden", "hidden"},
        {"a..b...c", "a.b.c"},
        {"end.", "end"},
        {"-rf", "rf"},
        {"tab\tname\n", "tabname"},
        {"  spaced  out  ", "spaced-out"},
        {"what?*<>|:\"now", "what-now"},
        {"CON", "_CON"},
        {"nul.json", "_nul.json"},
        {"com1", "_com1"},
        {"LPT9", "_LPT9"},
        {"COM10", "COM10"},
        {"console", "console"},
        {"Gold – 金", "Gold-–-金"},
        {"a\xFF\xFE" "b", "ab"},
        {"\xC0\xAF" "x", "x"},                  // an overlong '/': dropped, not decoded
        {"a\u202Eb\u200Bc", "abc"},             // bidi override, zero-width space
        {"a\x7F" "b\xC2\x85" "c", "abc"},       // DEL and C1 control NEL
    };
    for (const auto& [name, expected] : cases) EXPECT_EQ(sanitize_file_name(name), expected) << name;
}

TEST(SanitizeFileName, LengthIsCappedBetweenCharacters) {
    EXPECT_EQ(sanitize_file_name(std::string(300, 'x')), std::string(phonglab::kMaxFileStemBytes, 'x'));
    const std::string accented = std::string(phonglab::kMaxFileStemBytes - 1, 'x') + "é";
    EXPECT_EQ(sanitize_file_name(accented), std::string(phonglab::kMaxFileStemBytes - 1, 'x'));
    EXPECT_EQ(sanitize_file_name(std::string(99, 'x') + ".json"), std::string(99, 'x'));  // no trailing dot
}

TEST(SanitizeFileName, AlwaysASafeSingleComponent) {
    std::mt19937 rng(7);
    std::vector<std::string> inputs = {"/", "\\", "..", ".", std::string("\0a", 2), "\xE2\x80", "~", "a/../b", "..\\..\\x"};
    for (int i = 0; i < 2000; ++i) {
        std::string s;
        const int n = static_cast<int>(rng() % 40);
        for (int k = 0; k < n; ++k) {
            const char pool[] = "./\\-. a\x01\x7f\xc3\xa9\xe2\x80\xae\xff:*?\"<>|C O N";
            s.push_back(pool[rng() % (sizeof pool - 1)]);
        }
        inputs.push_back(s);
    }
    for (const std::string& input : inputs) {
        const std::string out = sanitize_file_name(input);
        SCOPED_TRACE(input);
        ASSERT_FALSE(out.empty());
        EXPECT_LE(out.size(), phonglab::kMaxFileStemBytes);
        EXPECT_TRUE(phonglab::is_valid_utf8(out)) << out;
        EXPECT_EQ(out.find('/'), std::string::npos) << out;
        EXPECT_EQ(out.find('\\'), std::string::npos) << out;
        EXPECT_EQ(out.find(".."), std::string::npos) << out;
        EXPECT_NE(out.front(), '.') << out;
        for (const char c : out) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 || c == 0x7f) << out;
        EXPECT_EQ(fs::path(out).filename().string(), out);
        EXPECT_EQ(sanitize_file_name(out), out) << "not idempotent";
    }
}

}  // namespace
