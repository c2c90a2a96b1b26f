// The editor's A/B comparison on the GL side: draws the pinned state A with the live camera
// into its own target (or holds a loaded screenshot as A), and keeps the diff heat map and its
// metrics (core/imaging/image_diff.hpp; with the FLIP map, core/imaging/flip.hpp and its mean)
// up to date while B changes.
#pragma once

#include "renderer/gl/handles.hpp"
#include "renderer/gl/offscreen_target.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "core/imaging/image.hpp"
#include "core/geometry/mesh.hpp"
#include "core/support/result.hpp"
#include "ui/preview_panel.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace phonglab {

class AbCompare {
public:
    AbCompare();

    void pin(const Scene& scene);
    // A := the picture in a PNG (any PNG; a phonglab screenshot shows its own camera).
    // An error names the file, and nothing changes then.
    Status load_picture(const std::filesystem::path& path);
    void clear();
    bool active() const { return pinned_.has_value() || picture_.has_value(); }
    // A loaded picture fixes the size B is drawn at, so the two line up pixel for pixel.
    std::optional<std::pair<int, int>> picture_size() const;

    // Brings A and the diff up to date after B was drawn into `b` (b_changed: it was redrawn
    // this frame). A pinned A is drawn on `live`'s shape and model transform unless
    // `a_own_shape`. Returns whether anything changed on screen.
    bool update(gl::PhongRenderer& renderer, const Scene& live, const gl::OffscreenTarget& b,
                ui::CompareMode mode, ui::DiffMap map, const CustomMesh* custom, bool b_changed,
                bool a_own_shape = false);

    // The picture in `b` against the ground truth of `live` (Analytic, silhouettes 4x4
    // supersampled): returns the metrics line; the heat map is accuracy_frame().
    std::string measure_accuracy(const Scene& live, const gl::OffscreenTarget& b);
    ui::PreviewFrame accuracy_frame() const;
    const std::optional<Image>& accuracy_image() const { return accuracy_image_; }

    ui::PreviewFrame a_frame() const;
    ui::PreviewFrame diff_frame() const;
    const std::string& metrics() const { return metrics_; }
    const std::optional<Image>& diff_image() const { return diff_image_; }

private:
    std::optional<Scene> pinned_;
    std::optional<Image> picture_;  // top row first
    gl::OffscreenTarget a_target_;
    gl::Texture picture_texture_;
    gl::Texture diff_texture_;
    std::optional<Image> diff_image_;
    gl::Texture accuracy_texture_;
    std::optional<Image> accuracy_image_;
    std::optional<Scene> a_drawn_for_;  // A's scene with the camera it was drawn with
    std::string a_mesh_key_;            // and the custom mesh (empty: the shape)
    bool diff_stale_ = true;            // A or B changed since the diff was made
    ui::DiffMap diff_map_ = ui::DiffMap::Abs;  // the map diff_image_ shows
    bool a_changed_ = false;
    std::string metrics_;
};

}  // namespace phonglab
