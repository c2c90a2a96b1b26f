// The headless backends from the command line: --backend and --gpu on render and bench, the
// environment's PHONGLAB_BACKEND and PHONGLAB_EGL_DEVICE, the backend recorded in a screenshot,
// and `phonglab info`. The GL suite itself runs on each backend the build has (tests/CMakeLists.txt).
#include "core/imaging/image.hpp"
#include "core/imaging/png_io.hpp"
#include "tests/support/images.hpp"
#include "tests/support/run_phonglab.hpp"
#include "tests/support/text_files.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#if !defined(PHONGLAB_HAVE_OSMESA) || !defined(PHONGLAB_HAVE_EGL)
#error "tests/CMakeLists.txt passes PHONGLAB_HAVE_OSMESA and PHONGLAB_HAVE_EGL"
#endif

namespace {

namespace fs = std::filesystem;
using phonglab::testing::describe;
using phonglab::testing::RunResult;
using phonglab::testing::RunSettings;

// The backends this build has, as --backend names them, with the name a screenshot records.
struct Built {
    const char* flag;
    const char* recorded;
};
std::vector<Built> built_backends() {
    std::vector<Built> b;
    if (PHONGLAB_HAVE_OSMESA) b.push_back({"osmesa", "osmesa"});
    if (PHONGLAB_HAVE_EGL) b.push_back({"surfaceless", "egl-surfaceless"});
    return b;
}

class BackendCli : public phonglab::testing::CliTest {
protected:
    BackendCli() : CliTest("backend-cli") {}
    RunResult run(const std::vector<std::string>& args, std::vector<std::string> env = {}) {
        RunSettings settings;
        settings.extra_env = std::move(env);
        return phonglab::testing::run_phonglab(args, work_, capture_, settings);
    }
    // A command that must fail with exit 2 and one line naming every keyword, writing nothing.
    void expect_refused(const RunResult& r, const std::vector<std::string>& keywords) {
        EXPECT_EQ(r.exit_code, 2) << describe(r);
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << describe(r);
        for (const std::string& k : keywords) EXPECT_NE(r.err.find(k), std::string::npos) << k << '\n' << describe(r);
        EXPECT_TRUE(fs::is_empty(work_)) << describe(r);
    }
    std::string recorded_backend(const fs::path& png) {
        phonglab::PngText text;
        (void)phonglab::testing::must_read_png(png, &text);
        const auto it = text.find("phonglab.render");
        if (it == text.end()) return "(no phonglab.render)";
        return nlohmann::json::parse(it->second).value("gl_backend", "(absent)");
    }
};

// Every backend the build has draws the default preset to the same bytes (all of them are
// llvmpipe here), says which it is with --verbose and records it in the screenshot.
TEST_F(BackendCli, EveryBuiltBackendRendersTheSamePixelsAndRecordsItself) {
    std::vector<phonglab::Image> pictures;
    for (const Built& b : built_backends()) {
        SCOPED_TRACE(b.flag);
        const std::string out = std::string(b.flag) + ".png";
        const RunResult r = run({"render", phonglab::testing::default_preset().string(), "--size", "96x64", "--backend",
                                 b.flag, "--verbose", "-o", out});
        ASSERT_EQ(r.exit_code, 0) << describe(r);
        EXPECT_NE(r.err.find(std::string("phonglab render: backend ") + b.recorded + ": "), std::string::npos) << describe(r);
        EXPECT_EQ(recorded_backend(work_ / out), b.recorded);
        pictures.push_back(phonglab::testing::must_read_png(work_ / out));
    }
    // Mesa's software EGL device too, through the device platform, where EGL lists one.
    const RunResult info = run({"info", "--json"});
    ASSERT_EQ(info.exit_code, 0) << describe(info);
    const nlohmann::json listed = nlohmann::json::parse(info.out);
    for (const nlohmann::json& b : listed.at("backends")) {
        const std::string name = b.at("name").get<std::string>();
        if (name.rfind("egl-device ", 0) != 0 || b.at("detail").get<std::string>() != "software") continue;
        SCOPED_TRACE(name);
        const RunResult r = run({"render", phonglab::testing::default_preset().string(), "--size", "96x64", "--gpu",
                                 name.substr(11), "-o", "device.png"});
        ASSERT_EQ(r.exit_code, 0) << describe(r);
        EXPECT_EQ(recorded_backend(work_ / "device.png"), name);
        pictures.push_back(phonglab::testing::must_read_png(work_ / "device.png"));
        fs::remove(work_ / "device.png");
    }
    ASSERT_FALSE(pictures.empty());
    for (const phonglab::Image& p : pictures) EXPECT_EQ(p.pixels, pictures.front().pixels);
}

// The environment chooses when no flag does, and a flag overrides it.
TEST_F(BackendCli, TheEnvironmentChoosesAndAFlagOverridesIt) {
    const std::vector<Built> built = built_backends();
    for (const Built& by_env : built) {
        for (const Built& by_flag : built) {
            SCOPED_TRACE(std::string(by_env.flag) + " then " + by_flag.flag);
            fs::remove_all(work_);
            fs::create_directory(work_);
            const RunResult env_only = run({"render", "--size", "8x8", "-o", "a.png"},
                                           {std::string("PHONGLAB_BACKEND=") + by_env.flag});
            ASSERT_EQ(env_only.exit_code, 0) << describe(env_only);
            EXPECT_EQ(recorded_backend(work_ / "a.png"), by_env.recorded);
            const RunResult flag = run({"render", "--size", "8x8", "--backend", by_flag.flag, "-o", "b.png"},
                                       {std::string("PHONGLAB_BACKEND=") + by_env.flag});
            ASSERT_EQ(flag.exit_code, 0) << describe(flag);
            EXPECT_EQ(recorded_backend(work_ / "b.png"), by_flag.recorded);
        }
    }
}

TEST_F(BackendCli, BadChoicesAreOneLineAndExitTwo) {
    expect_refused(run({"render", "-o", "x.png", "--backend", "vulkan"}), {"--backend", "vulkan", "osmesa", "egl"});
    expect_refused(run({"render", "-o", "x.png"}, {"PHONGLAB_BACKEND=gles"}), {"PHONGLAB_BACKEND", "gles"});
    expect_refused(run({"render", "-o", "x.png"}, {"PHONGLAB_EGL_DEVICE=first"}), {"PHONGLAB_EGL_DEVICE", "first"});
    expect_refused(run({"render", "-o", "x.png", "--gpu", "-1"}), {"--gpu", "-1"});
    expect_refused(run({"bench", "--frames", "1", "--backend", "vulkan"}), {"phonglab bench", "--backend", "vulkan"});
    if (PHONGLAB_HAVE_EGL) {
        // A device named is that device or nothing: no quiet fallback to another backend.
        expect_refused(run({"render", "-o", "x.png", "--gpu", "31"}), {"egl-device 31", "no such EGL device"});
    }
    if (PHONGLAB_HAVE_OSMESA && PHONGLAB_HAVE_EGL) {
        expect_refused(run({"render", "-o", "x.png", "--backend", "osmesa", "--gpu", "0"}), {"--gpu", "osmesa"});
    }
    if (!PHONGLAB_HAVE_OSMESA) {
        expect_refused(run({"render", "-o", "x.png", "--backend", "osmesa"}), {"built without OSMesa"});
    }
    if (!PHONGLAB_HAVE_EGL) {
        expect_refused(run({"render", "-o", "x.png", "--backend", "egl"}), {"built without EGL"});
    }
}

// info lists what the build has, each backend starting, and the one render would use.
TEST_F(BackendCli, InfoListsTheBackendsThatStart) {
    const RunResult r = run({"info", "--json"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    const nlohmann::json info = nlohmann::json::parse(r.out);
    std::vector<std::string> names;
    for (const nlohmann::json& b : info.at("backends")) {
        if (!b.at("started").get<bool>()) continue;
        names.push_back(b.at("name").get<std::string>());
        EXPECT_NE(b.at("renderer").get<std::string>(), "") << b.dump();
    }
    for (const Built& b : built_backends()) {
        EXPECT_NE(std::find(names.begin(), names.end(), b.recorded), names.end()) << b.recorded << '\n' << r.out;
    }
    // The test environment pins the backend (tests/CMakeLists.txt), and info says so.
    EXPECT_EQ(info.at("chosen").at("backend").get<std::string>(), built_backends().front().recorded) << r.out;
    const RunResult text = run({"info"});
    ASSERT_EQ(text.exit_code, 0) << describe(text);
    EXPECT_NE(text.out.find("render and bench use: "), std::string::npos) << text.out;
}

// bench draws on the backend chosen and names it in its heading.
TEST_F(BackendCli, BenchNamesTheBackendItMeasures) {
    for (const Built& b : built_backends()) {
        SCOPED_TRACE(b.flag);
        const RunResult r =
            run({"bench", "--size", "32x32", "--frames", "1", "--modes", "fragment/phong/L2", "--backend", b.flag});
        ASSERT_EQ(r.exit_code, 0) << describe(r);
        EXPECT_NE(r.out.find(std::string("(") + b.recorded + ")"), std::string::npos) << r.out;
    }
}

}  // namespace
