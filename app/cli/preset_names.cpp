#include "app/cli/preset_names.hpp"

#include "app/user_dirs.hpp"
#include "core/support/utf8.hpp"
#include "presets/preset_io.hpp"

#include <vector>

namespace phonglab {
namespace fs = std::filesystem;

namespace {

bool could_be_a_name(const std::string& argument) {
    if (argument.empty() || argument.find('/') != std::string::npos) return false;
    const std::string ext = fs::path(argument).extension().string();
    return ext != ".json" && ext != ".png";
}

}  // namespace

Result<fs::path> resolve_preset(const std::string& argument, const fs::path& library, const fs::path& user) {
    std::error_code ec;
    if (fs::symlink_status(argument, ec).type() != fs::file_type::not_found || !could_be_a_name(argument)) {
        return fs::path(argument);
    }
    std::vector<fs::path> found;
    for (const fs::path& dir : {library, user}) {
        for (const LibraryEntry& entry : list_library(dir)) {
            if (entry.name == argument || entry.path.stem().string() == argument) found.push_back(entry.path);
        }
    }
    const std::string shown_name = printable_field(argument, 200);
    if (found.empty()) {
        return Error{shown_name + ": no such file, and no preset by that name (`phonglab presets` lists them)"};
    }
    if (found.size() > 1) {
        std::string paths;
        for (const fs::path& path : found) paths += (paths.empty() ? "" : ", ") + printable_field(path.string(), 1024);
        return Error{shown_name + ": " + std::to_string(found.size()) + " presets by that name (" + paths +
                     "): give the file's path"};
    }
    return found.front();
}

Result<fs::path> resolve_preset(const std::string& argument) {
    return resolve_preset(argument, library_dir(), user_preset_dir());
}

}  // namespace phonglab
