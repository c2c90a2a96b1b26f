// A command's preset argument as the user types it: a path, or the name of a preset as
// `phonglab presets` lists it ("gold", "black plastic") or its file's stem ("black-plastic").
#pragma once

#include "core/support/result.hpp"

#include <filesystem>
#include <string>

namespace phonglab {

// What `argument` stands for. A path that exists (file, folder, even a dangling link, for its
// reader to report), or one that cannot be a name (it has a '/' or a .json/.png extension, or is
// empty), is itself. Otherwise it is the one preset in `library` (built-in) or `user` (yours)
// whose name or file stem is `argument`; none is an error saying so, and a name both folders
// hold (or two files of one) is an error naming the files, so that a script never gets one of
// them by chance.
Result<std::filesystem::path> resolve_preset(const std::string& argument, const std::filesystem::path& library,
                                             const std::filesystem::path& user);

// The same, with the built-in library and the user's preset folder.
Result<std::filesystem::path> resolve_preset(const std::string& argument);

}  // namespace phonglab
