#include "ui/file_browser.hpp"

#include "core/support/file_read.hpp"
#include "ui/item_log.hpp"

#include <imgui.h>

#include <algorithm>

namespace phonglab::ui {
void FileBrowser::start(const std::string& path, std::vector<FileFilter> filters) {
    filters_ = std::move(filters);
    if (filters_.empty()) filters_.push_back({"all files", {}});
    filter_ = 0;
    const std::filesystem::path p(path);
    folder_ = p.parent_path();  // "a/b/" and "a/b/c.json" alike: "a/b"
    if (folder_.empty()) folder_ = ".";
    listing_.reset();
    selected_ = -1;
}

std::vector<DirEntry> FileBrowser::shown() const {
    std::vector<DirEntry> out;
    if (filters_.empty()) return out;  // not started
    // ".." first, to go up by keyboard too (the root has none).
    if (folder_.has_parent_path() && folder_ != folder_.root_path() && folder_ != ".") out.push_back({"..", true});
    if (!listing_) return out;
    const std::vector<std::string>& extensions = filters_[std::size_t(filter_)].extensions;
    for (const DirEntry& e : listing_->entries) {
        const std::string ext = extension_lower(e.name);
        const bool match = e.folder || extensions.empty() ||
                           std::find(extensions.begin(), extensions.end(), ext) != extensions.end();
        if (match) out.push_back(e);
    }
    return out;
}

void FileBrowser::go_to(const std::filesystem::path& folder, std::string& path) {
    folder_ = folder.lexically_normal();
    if (folder_.has_filename() == false && folder_ != folder_.root_path()) folder_ = folder_.parent_path();
    if (folder_.empty()) folder_ = ".";
    listing_.reset();
    selected_ = -1;
    std::string text = folder_.string();
    if (text.empty() || text.back() != '/') text += '/';
    path = text;
}

std::optional<std::filesystem::path> FileBrowser::draw(std::string& path, const DirectoryLister& lister, Keys keys) {
    if (!listing_) listing_ = lister ? lister(folder_) : DirListing{{}, "no folder listing"};
    std::optional<std::filesystem::path> chosen;

    ImGui::TextDisabled("in %s", folder_.string().c_str());
    if (filters_.size() > 1) {
        ImGui::SetNextItemWidth(320);
        if (ImGui::BeginCombo("type", filters_[std::size_t(filter_)].label.c_str())) {
            for (std::size_t i = 0; i < filters_.size(); ++i) {
                if (ImGui::Selectable(filters_[i].label.c_str(), int(i) == filter_)) {
                    filter_ = int(i);
                    selected_ = -1;
                }
            }
            ImGui::EndCombo();
        }
    }

    const std::vector<DirEntry> entries = shown();
    const int count = int(entries.size());
    if (keys.down && count > 0) selected_ = std::min(count - 1, selected_ + 1);
    if (keys.up && count > 0) selected_ = std::max(0, selected_ - 1);
    const auto path_of = [&](const DirEntry& e) { return e.name == ".." ? folder_.parent_path() : folder_ / e.name; };
    if ((keys.up || keys.down) && selected_ >= 0) {
        path = path_of(entries[std::size_t(selected_)]).string() + (entries[std::size_t(selected_)].folder ? "/" : "");
    }

    int open_index = -1;
    ImGui::BeginChild("##entries", ImVec2(420, 220), true);
    if (!listing_->error.empty()) ImGui::TextDisabled("%s", listing_->error.c_str());
    for (int i = 0; i < count; ++i) {
        const DirEntry& e = entries[std::size_t(i)];
        const std::string label = e.folder ? e.name + "/" : e.name;
        if (ImGui::Selectable(label.c_str(), i == selected_, ImGuiSelectableFlags_AllowDoubleClick)) {
            selected_ = i;
            path = path_of(e).string() + (e.folder ? "/" : "");
            if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) open_index = i;
        }
        ItemLog::instance().note_last_item("entry " + label);
        if ((keys.up || keys.down) && i == selected_) ImGui::SetScrollHereY();
        if (e.folder && e.name != ".." && ImGui::IsItemHovered()) ImGui::SetTooltip("double-click or Enter: open the folder");
    }
    ImGui::EndChild();

    if (keys.enter && selected_ >= 0 && selected_ < count) open_index = selected_;
    // A folder typed into the field ("…/presets/"), Enter: go there.
    if (keys.enter && open_index < 0 && selected_ < 0 && !path.empty() && path.back() == '/') {
        go_to(std::filesystem::path(path), path);
    }
    if (open_index >= 0) {
        const DirEntry& e = entries[std::size_t(open_index)];
        if (e.folder) {
            go_to(path_of(e), path);
        } else {
            chosen = path_of(e);
        }
    }
    return chosen;
}

}  // namespace phonglab::ui
