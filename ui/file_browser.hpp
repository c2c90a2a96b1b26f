// The file browser of the Open and Save As dialogs: the folder (typed, or clicked through), its
// subfolders and the files of the chosen type, and the path field the dialogs already had.
// Mouse: a click selects (its path goes into the field), a double click opens a folder ("..":
// the one above) or chooses a file; a folder's path typed with Enter opens it. Keyboard, while the dialog is open: up and down move the
// selection, Enter opens the selected folder or chooses the file (with nothing selected, the
// dialog takes what the field says). ui/ never touches files: the app gives the listing
// through a DirectoryLister.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace phonglab::ui {

struct DirEntry {
    std::string name;
    bool folder = false;
};
struct DirListing {
    std::vector<DirEntry> entries;  // folders first, then files, each by name
    std::string error;              // the folder could not be read: why
};
using DirectoryLister = std::function<DirListing(const std::filesystem::path& folder)>;

struct FileFilter {
    std::string label;                    // "presets and screenshots (*.json, *.png)"
    std::vector<std::string> extensions;  // lower case, with the dot; empty: every file
};

class FileBrowser {
public:
    // Starts at `path`'s folder (a file's, or the folder itself when it ends in '/').
    void start(const std::string& path, std::vector<FileFilter> filters);
    // Draws the browser below the dialog's path field (`path`, which it edits); returns the file
    // chosen this frame. `keys` are the dialog's key presses this frame (GLFW codes).
    struct Keys {
        bool up = false, down = false, enter = false;
    };
    std::optional<std::filesystem::path> draw(std::string& path, const DirectoryLister& lister, Keys keys);

    const std::filesystem::path& folder() const { return folder_; }
    // The entries shown (after the filter), for tests.
    std::vector<DirEntry> shown() const;
    int selected() const { return selected_; }
    void clear_selection() { selected_ = -1; }

private:
    void go_to(const std::filesystem::path& folder, std::string& path);
    std::filesystem::path folder_;
    std::vector<FileFilter> filters_;
    int filter_ = 0;
    std::optional<DirListing> listing_;  // of folder_, read once per visit
    int selected_ = -1;                  // an index into shown()
};

}  // namespace phonglab::ui
