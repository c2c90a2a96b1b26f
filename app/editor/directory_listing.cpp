#include "app/editor/directory_listing.hpp"

#include "core/support/atomic_file.hpp"

#include <algorithm>
#include <system_error>

namespace phonglab {

ui::DirListing list_directory(const std::filesystem::path& folder) {
    ui::DirListing listing;
    std::error_code ec;
    std::filesystem::directory_iterator it(folder, std::filesystem::directory_options::skip_permission_denied, ec);
    if (ec) {
        listing.error = folder.string() + ": " + ec.message();
        return listing;
    }
    std::size_t left_out = 0;
    // Incremented with an error code: an entry that vanishes mid-listing ends it, never throws.
    for (; it != std::filesystem::directory_iterator(); it.increment(ec)) {
        if (ec) break;
        const std::filesystem::directory_entry& entry = *it;
        const std::string name = entry.path().filename().string();
        if (name.empty() || name.front() == '.' || is_atomic_temp_name(name)) continue;
        std::error_code type_ec;
        const bool folder_entry = entry.is_directory(type_ec);
        if (!folder_entry && !entry.is_regular_file(type_ec)) continue;  // sockets, FIFOs, devices
        if (listing.entries.size() >= kMaxListedEntries) {
            ++left_out;
            continue;
        }
        listing.entries.push_back({name, folder_entry});
    }
    std::sort(listing.entries.begin(), listing.entries.end(), [](const ui::DirEntry& a, const ui::DirEntry& b) {
        return a.folder != b.folder ? a.folder : a.name < b.name;
    });
    if (left_out > 0) listing.error = std::to_string(left_out) + " more entries not shown";
    return listing;
}

}  // namespace phonglab
