#include "app/editor/ab_compare.hpp"

#include "renderer/gl/image_texture.hpp"
#include "core/imaging/image_compare.hpp"
#include "core/imaging/image_diff.hpp"
#include "core/imaging/perceptual_diff.hpp"
#include "renderer/reference/reference_renderer.hpp"
#include "core/imaging/png_io.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <utility>

namespace phonglab {
namespace {

// Uploads an image (top row first) into `texture`; bottom_up stores it as GL renders do
// (row 0 at the bottom), so it draws like a render target.
void upload(const gl::Texture& texture, const Image& image, bool bottom_up) {
    gl::upload_image(texture, image, bottom_up, "AbCompare: uploading a texture");
}

}  // namespace

AbCompare::AbCompare()
    : a_target_(1, 1), picture_texture_(gl::make_texture()), diff_texture_(gl::make_texture()),
      accuracy_texture_(gl::make_texture()) {}

std::string AbCompare::measure_accuracy(const Scene& live, const gl::OffscreenTarget& b) {
    const Image actual = b.read_pixels();
    const ReferenceImage truth = render_reference(live, b.width(), b.height(), ReferenceGeometry::Analytic);
    const Image expected = encode_truth_with_smooth_edges(live, truth, 4);
    const DiffMetrics m = compare(actual, expected, DiffOptions{});
    // (A cube's creases and the inner edges of a torus or teapot that hides part of itself
    // count as silhouette pixels, as in bench: reference_regions.)
    const std::vector<PixelRegion> regions = reference_regions(truth);
    const Comparison regions_compared = compare_images(actual, expected, regions);
    accuracy_image_ = heat_map(actual, expected, std::max(1, m.max_delta_any));
    upload(accuracy_texture_, *accuracy_image_, false);
    char text[256];
    std::snprintf(text, sizeof text,
                  "against the truth: interior max %d, mean %.3f; silhouette max %d, mean %.3f (8-bit levels)",
                  regions_compared.interior.max_delta, regions_compared.interior.mean_delta,
                  regions_compared.silhouette.max_delta, regions_compared.silhouette.mean_delta);
    return text;
}

ui::PreviewFrame AbCompare::accuracy_frame() const {
    if (!accuracy_image_) return {};
    return {ui::texture_id(accuracy_texture_.id()), accuracy_image_->width, accuracy_image_->height};
}

void AbCompare::pin(const Scene& scene) {
    diff_stale_ = true;
    pinned_ = scene;
    picture_.reset();
    a_drawn_for_.reset();
    diff_image_.reset();
}

Status AbCompare::load_picture(const std::filesystem::path& path) {
    Result<Image> read = read_png(path);
    if (!read) return read.error();
    Image image = std::move(read).value();
    upload(picture_texture_, image, true);
    picture_ = std::move(image);
    pinned_.reset();
    a_changed_ = true;
    diff_image_.reset();
    return {};
}

void AbCompare::clear() {
    diff_stale_ = true;
    pinned_.reset();
    picture_.reset();
    diff_image_.reset();
    a_drawn_for_.reset();
    metrics_.clear();
}

std::optional<std::pair<int, int>> AbCompare::picture_size() const {
    if (!picture_) return std::nullopt;
    return std::pair{picture_->width, picture_->height};
}

bool AbCompare::update(gl::PhongRenderer& renderer, const Scene& live, const gl::OffscreenTarget& b,
                       ui::CompareMode mode, ui::DiffMap map, const CustomMesh* custom, bool b_changed,
                       bool a_own_shape) {
    if (!active()) return false;
    // Whatever the mode, remember that the diff is out of date; it is made when shown.
    diff_stale_ |= b_changed;
    if (mode == ui::CompareMode::Off) return false;
    bool changed = std::exchange(a_changed_, false);
    if (pinned_) {
        // A keeps its own edits and shares B's camera, and unless it keeps its own shape, B's
        // shape and model transform too (so only material, lights and quality differ).
        Scene a = *pinned_;
        a.camera = live.camera;
        if (!a_own_shape) {
            a.shape = live.shape;
            a.transform = live.transform;
        }
        const std::string mesh_key = custom ? custom->key : std::string();
        if (!a_drawn_for_ || !(*a_drawn_for_ == a) || a_mesh_key_ != mesh_key ||
            a_target_.width() != b.width() || a_target_.height() != b.height()) {
            a_target_.resize(b.width(), b.height());
            renderer.render(a, a_target_, custom);
            a_drawn_for_ = a;
            a_mesh_key_ = mesh_key;
            changed = true;
        }
    }
    diff_stale_ |= changed || map != diff_map_;
    diff_map_ = map;
    if (mode == ui::CompareMode::Diff && (diff_stale_ || !diff_image_)) {
        diff_stale_ = false;
        const Image a_pixels = pinned_ ? a_target_.read_pixels() : *picture_;
        const Image b_pixels = b.read_pixels();
        if (a_pixels.width != b_pixels.width || a_pixels.height != b_pixels.height) {
            metrics_ = "sizes differ: A " + std::to_string(a_pixels.width) + "x" + std::to_string(a_pixels.height) +
                       ", B " + std::to_string(b_pixels.width) + "x" + std::to_string(b_pixels.height);
            diff_image_.reset();
        } else {
            const DiffOptions options;
            const DiffMetrics m = compare(a_pixels, b_pixels, options);
            std::optional<double> flip_mean;
            if (map == ui::DiffMap::Flip) {
                const FlipMap flip = ldr_flip(a_pixels, b_pixels);
                flip_mean = phonglab::flip_mean(flip.error);
                diff_image_ = flip_heat_map(flip);
            } else {
                diff_image_ = heat_map(a_pixels, b_pixels, std::max(1, m.max_delta_any));
            }
            upload(diff_texture_, *diff_image_, false);
            char text[160];
            std::snprintf(text, sizeof text, "max %d, mean %.3f, PSNR %s dB, %zu px differ (%.2f%%)",
                          m.max_delta_any, m.mean_delta_all,
                          m.identical() ? "inf" : std::to_string(int(m.psnr_db * 10) / 10.0).substr(0, 5).c_str(),
                          m.over_threshold, 100.0 * m.over_fraction);
            metrics_ = text;
            if (flip_mean) {
                // First, and on the same line: the panel keeps its height (so the preview keeps
                // its size) and a narrow panel still shows it.
                std::snprintf(text, sizeof text, "FLIP mean %.4f (67 ppd); ", *flip_mean);
                metrics_ = text + metrics_;
            }
        }
        changed = true;
    }
    return changed;
}

ui::PreviewFrame AbCompare::a_frame() const {
    if (picture_) return {ui::texture_id(picture_texture_.id()), picture_->width, picture_->height};
    if (pinned_) return {ui::texture_id(a_target_.colour_texture()), a_target_.width(), a_target_.height()};
    return {};
}

ui::PreviewFrame AbCompare::diff_frame() const {
    if (!diff_image_) return {};
    return {ui::texture_id(diff_texture_.id()), diff_image_->width, diff_image_->height};
}

}  // namespace phonglab
