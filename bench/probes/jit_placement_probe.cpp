// How fast one compiled instance of a specialised program runs, against where llvmpipe put its
// machine code (README, "The speed check"). Builds INSTANCES renderers of the same scene (the
// first LIGHTS lights of `bench --specialisation`'s eight-light scene), notes the executable
// pages each one's first draw made executable (the longest run: its fragment code), times each instance (the median
// of FRAMES draws, round-robin) and marks those 1.25x slower than the fastest. With --remap,
// each slow instance's code gets new physical pages at the same virtual addresses (mmap
// MAP_FIXED over them, the bytes copied back) and is timed again: still slow means that the
// virtual address of the code matters, not the memory behind it. Linux only (/proc/self/maps).
//
//   build/bench/phonglab_jit_placement_probe [INSTANCES] [LIGHTS] [WxH] [FRAMES] [--remap] [--others] [--dump FILE]
// --others builds and draws first what bench --specialisation builds beside the program.
// --dump FILE writes the code pages instance 0's first draw made (FILE.0, FILE.1, ...), for
// `objdump -D -b binary -m i386:x86-64 FILE.0`.
//   (defaults 24, 8, 512x512, 3)
#include "bench/bench_report.hpp"
#include "bench/bench_scenes.hpp"
#include "renderer/gl/offscreen_target.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "renderer/headless/headless_context.hpp"
#include "core/scene/params.hpp"

#include <glad/gl.h>
#include <sys/mman.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

using Range = std::pair<std::uintptr_t, std::uintptr_t>;

// The anonymous executable mappings of this process under 1 MiB: where JIT code goes.
std::set<Range> executable_mappings() {
    std::set<Range> out;
    std::ifstream maps("/proc/self/maps");
    std::string line;
    while (std::getline(maps, line)) {
        std::istringstream fields(line);
        std::string range, perms, offset, device, inode, path;
        fields >> range >> perms >> offset >> device >> inode >> path;
        const auto dash = range.find('-');
        if (dash == std::string::npos || perms.size() < 3 || perms[0] != 'r' || perms[2] != 'x' || !path.empty()) continue;
        const std::uintptr_t lo = std::stoull(range.substr(0, dash), nullptr, 16);
        const std::uintptr_t hi = std::stoull(range.substr(dash + 1), nullptr, 16);
        if (hi - lo < (std::uintptr_t(1) << 20)) out.insert({lo, hi});
    }
    return out;
}

// The runs of pages executable in `after` and not in `before` (mappings next to each other with
// the same permissions show as one, so an instance's code can join a neighbour's).
std::vector<Range> new_runs(const std::set<Range>& before, const std::set<Range>& after) {
    constexpr std::uintptr_t kPage = 4096;
    const auto was_mapped = [&](std::uintptr_t page) {
        for (const Range& r : before) {
            if (page >= r.first && page < r.second) return true;
        }
        return false;
    };
    std::vector<Range> runs;
    for (const Range& r : after) {
        std::uintptr_t run = 0;
        for (std::uintptr_t page = r.first; page < r.second; page += kPage) {
            if (was_mapped(page)) {
                if (run != 0) runs.push_back({run, page});
                run = 0;
                continue;
            }
            if (run == 0) run = page;
        }
        if (run != 0) runs.push_back({run, r.second});
    }
    return runs;
}

// The longest of them: the fragment code.
Range largest_new_run(const std::vector<Range>& runs) {
    Range best{0, 0};
    for (const Range& r : runs) {
        if (r.second - r.first > best.second - best.first) best = r;
    }
    return best;
}

// New physical pages for [lo, hi), at the same virtual addresses, holding the same bytes.
bool give_new_physical_pages(const Range& r) {
    const std::size_t size = r.second - r.first;
    auto* start = reinterpret_cast<unsigned char*>(r.first);
    const std::vector<unsigned char> copy(start, start + size);
    void* mapped = mmap(start, size, PROT_READ | PROT_WRITE, MAP_FIXED | MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (mapped != start) return false;
    std::memcpy(mapped, copy.data(), size);
    return mprotect(mapped, size, PROT_READ | PROT_EXEC) == 0;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace phonglab;
    std::vector<std::string> args(argv + 1, argv + argc);
    const bool remap = std::erase(args, std::string("--remap")) > 0;
    const bool others = std::erase(args, std::string("--others")) > 0;
    std::string dump_path;
    if (const auto dump = std::find(args.begin(), args.end(), std::string("--dump")); dump != args.end() && dump + 1 != args.end()) {
        dump_path = *(dump + 1);
        args.erase(dump, dump + 2);
    }
    int instances = 24, lights = 8, frames = 3;
    std::optional<std::pair<int, int>> size = std::pair(512, 512);
    try {
        if (args.size() > 0) instances = std::stoi(args[0]);
        if (args.size() > 1) lights = std::stoi(args[1]);
        if (args.size() > 2) size = parse_image_size(args[2]);
        if (args.size() > 3) frames = std::stoi(args[3]);
    } catch (const std::exception&) {
        size.reset();
    }
    if (!size || args.size() > 4 || instances < 1 || lights < 0 || lights > kMaxLights || frames < 1) {
        std::fprintf(stderr, "usage: %s [INSTANCES] [LIGHTS 0-%d] [WxH] [FRAMES] [--remap] [--others] [--dump FILE]\n", argv[0], kMaxLights);
        return 2;
    }

    HeadlessGl gl = create_headless_context();
    Scene scene = specialisation_bench_scenes()[1].scene;
    scene.lights.resize(std::size_t(lights));
    const gl::OffscreenTarget target(size->first, size->second);

    // --others: the programs bench --specialisation builds beside it first (every scene's, by a
    // specialised and a generic renderer), drawn once each, as in its warm-up.
    std::optional<gl::PhongRenderer> other_specialised, other_generic;
    if (others) {
        other_specialised.emplace();
        other_generic.emplace();
        other_generic->set_shader_mode(ShaderMode::Generic);
        for (const BenchScene& s : specialisation_bench_scenes()) {
            other_specialised->render(s.scene, target);
            other_generic->render(s.scene, target);
        }
        glFinish();
    }
    std::vector<std::unique_ptr<gl::PhongRenderer>> renderers;
    std::vector<Range> code;  // each instance's fragment code: the largest mapping its first draw made
    std::vector<Range> first_runs;  // every mapping instance 0's first draw made
    for (int i = 0; i < instances; ++i) {
        renderers.push_back(std::make_unique<gl::PhongRenderer>());
        const std::set<Range> before = executable_mappings();
        renderers.back()->render(scene, target);
        glFinish();
        const std::vector<Range> runs = new_runs(before, executable_mappings());
        if (i == 0) first_runs = runs;
        code.push_back(largest_new_run(runs));
    }
    const auto frame = [&](int i) {
        const auto start = std::chrono::steady_clock::now();
        renderers[std::size_t(i)]->render(scene, target);
        glFinish();
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    };
    std::vector<std::vector<double>> times(static_cast<std::size_t>(instances));
    for (int f = 0; f < frames; ++f) {
        for (int i = 0; i < instances; ++i) times[std::size_t(i)].push_back(frame(i));
    }
    std::vector<double> medians;
    for (const auto& t : times) medians.push_back(summarize(t).median);
    const double fastest = *std::min_element(medians.begin(), medians.end());

    std::printf("%d instances of the program for %d of the eight lights, %dx%d, median of %d frames each\n", instances,
                lights, size->first, size->second, frames);
    std::printf("%9s %14s %8s %10s\n", "instance", "code at", "KiB", "ms");
    int slow = 0;
    for (int i = 0; i < instances; ++i) {
        const Range& r = code[std::size_t(i)];
        const bool is_slow = medians[std::size_t(i)] > 1.25 * fastest;
        slow += is_slow ? 1 : 0;
        std::printf("%9d %14llx %8llu %10.2f%s\n", i, static_cast<unsigned long long>(r.first),
                    static_cast<unsigned long long>((r.second - r.first) / 1024), medians[std::size_t(i)],
                    is_slow ? "  slow" : "");
    }
    std::printf("%d of %d slow (over 1.25x the fastest, %.2f ms)\n", slow, instances, fastest);
    if (!dump_path.empty()) {
        // Every mapping instance 0's first draw made executable (its vertex, setup and fragment
        // code), as raw bytes: FILE.0, FILE.1, ... for objdump -D -b binary -m i386:x86-64.
        for (std::size_t k = 0; k < first_runs.size(); ++k) {
            const std::string path = dump_path + "." + std::to_string(k);
            std::ofstream out(path, std::ios::binary);
            out.write(reinterpret_cast<const char*>(first_runs[k].first),
                      std::streamsize(first_runs[k].second - first_runs[k].first));
            std::printf("instance 0's code at %llx (%llu KiB) written to %s\n",
                        static_cast<unsigned long long>(first_runs[k].first),
                        static_cast<unsigned long long>((first_runs[k].second - first_runs[k].first) / 1024),
                        path.c_str());
        }
    }
    if (!remap) return 0;
    for (int i = 0; i < instances; ++i) {
        if (!(medians[std::size_t(i)] > 1.25 * fastest) || code[std::size_t(i)].first == 0) continue;
        std::vector<double> before, after;
        for (int f = 0; f < frames; ++f) before.push_back(frame(i));
        if (!give_new_physical_pages(code[std::size_t(i)])) {
            std::perror("mmap");
            return 1;
        }
        for (int f = 0; f < frames; ++f) after.push_back(frame(i));
        std::printf("instance %d: %.2f ms, with new physical pages at the same addresses %.2f ms\n", i, summarize(before).median,
                    summarize(after).median);
    }
    return 0;
}
