#include "presets/obj_materials.hpp"

#include "core/imaging/image_file.hpp"
#include "core/support/utf8.hpp"
#include "core/support/atomic_file.hpp"
#include "core/support/file_read.hpp"
#include "presets/mtl_reader.hpp"
#include "presets/preset_detail.hpp"
#include "presets/mtl_rewrite.hpp"

#include <map>
#include <optional>
#include <set>

namespace phonglab {
namespace {

namespace fs = std::filesystem;

std::string quoted_name(const std::string& name) { return "\"" + printable_field(name) + "\""; }

// "a" and "b", "a", "b" and "c": the names as a sentence lists them.
std::string listed(const std::vector<std::string>& items) {
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (i > 0) out += i + 1 == items.size() ? " and " : ", ";
        out += items[i];
    }
    return out;
}

// What the libraries define, by name: the first definition of each.
struct Defined {
    std::map<std::string, NamedMaterial> by_name;
    std::map<std::string, std::size_t> library_of;
    std::vector<std::string> library_names;  // quoted, for messages
};

Defined read_libraries(const std::string& obj_label, const std::vector<MaterialLibrary>& libraries,
                       Encoding colours, std::vector<std::string>& warnings) {
    Defined defined;
    for (std::size_t index = 0; index < libraries.size(); ++index) {
        const MaterialLibrary& library = libraries[index];
        defined.library_names.push_back(quoted_name(library.name));
        Result<MtlImport> parsed = parse_mtl(library.text, library.path.string(), colours);
        if (!parsed) {
            warnings.push_back(obj_label + ":" + std::to_string(library.line) + ": mtllib " + quoted_name(library.name) +
                               ": " + parsed.error().message + "; its materials ignored");
            continue;
        }
        for (std::string& w : parsed->warnings) warnings.push_back(std::move(w));
        const fs::path folder = library.path.parent_path();
        for (MtlMaterial& m : parsed->materials) {
            if (defined.by_name.count(m.name) > 0) {
                warnings.push_back(m.origin + ": newmtl " + quoted_name(m.name) + " is defined before (" +
                                   defined.by_name[m.name].name + "); the first is used");
                continue;
            }
            std::string& texture = m.material.diffuse_texture;
            if (!texture.empty() && fs::path(texture).is_relative()) texture = (folder / texture).lexically_normal().string();
            // The first definition's origin, for the message above; replaced by the name below.
            defined.by_name.emplace(m.name, NamedMaterial{m.origin, m.material});
            defined.library_of.emplace(m.name, index);
        }
    }
    for (auto& [name, named] : defined.by_name) named.name = name;
    return defined;
}

}  // namespace

ObjMaterials read_obj_materials(const std::string& obj_label, const Mesh& mesh,
                                const std::vector<MaterialLibrary>& libraries, Encoding colours) {
    ObjMaterials out;
    if (mesh.groups.empty()) return out;
    const Defined defined = read_libraries(obj_label, libraries, colours, out.warnings);
    std::vector<std::string> missing;
    for (const MeshGroup& group : mesh.groups) {
        if (group.material.empty()) continue;
        const auto it = defined.by_name.find(group.material);
        if (it == defined.by_name.end()) {
            missing.push_back(quoted_name(group.material) + " (" + std::to_string(group.count / 3) + " triangles)");
            continue;
        }
        out.materials.push_back(it->second);
        out.library.push_back(defined.library_of.at(group.material));
        out.triangles.push_back(group.count / 3);
    }
    if (!missing.empty()) {
        const std::string where = defined.library_names.empty() ? "no mtllib is read"
                                                                : "no such material in " + listed(defined.library_names);
        out.warnings.push_back(obj_label + ": usemtl " + listed(missing) + ": " + where +
                               "; drawn with the current material");
    }
    return out;
}

std::map<std::string, Image> load_material_textures(const std::string& obj, const std::vector<NamedMaterial>& materials,
                                                    std::vector<std::string>& warnings) {
    std::map<std::string, Image> textures;
    std::set<std::string> failed;
    std::vector<std::string> respelt;  // found in another case: one warning for them all
    for (const NamedMaterial& m : materials) {
        const std::string& path = m.material.diffuse_texture;
        if (path.empty() || textures.count(path) || failed.count(path)) continue;
        const std::string named = obj + ": material \"" + printable_field(m.name) + "\": map_Kd ";
        // Exporters on Windows, where case does not matter, name "SP_LUK.JPG" for sp_luk.JPG.
        fs::path file = path;
        std::error_code ec;
        if (!fs::exists(file, ec)) {
            if (const std::optional<fs::path> found = find_in_another_case(file)) {
                // Named as far as they differ: the file names, or the whole paths.
                const bool same_folder = fs::path(path).parent_path() == found->parent_path();
                const std::string wanted = same_folder ? fs::path(path).filename().string() : path;
                const std::string read = same_folder ? found->filename().string() : found->string();
                respelt.push_back(named + printable_field(wanted, 400) + ": read " + printable_field(read, 400));
                file = *found;
            }
        }
        Result<Image> image = load_image_file(file);
        if (image) {
            textures.emplace(path, std::move(image).value());
        } else {
            failed.insert(path);
            warnings.push_back(named + image.error().message + "; drawn without its texture");
        }
    }
    if (!respelt.empty()) {
        warnings.push_back(respelt.front() + " (the MTL spells it in another case" +
                           (respelt.size() > 1 ? "; so do " + std::to_string(respelt.size() - 1) + " more map_Kd paths" : "") +
                           ")");
    }
    return textures;
}

Result<std::vector<std::string>> save_obj_materials(std::vector<MaterialLibrary>& libraries,
                                                    const std::vector<std::size_t>& library,
                                                    const std::vector<NamedMaterial>& materials) {
    // Every new text first: nothing is written unless each library can be.
    std::vector<std::optional<std::string>> texts(libraries.size());
    std::vector<std::string> changed;
    for (std::size_t l = 0; l < libraries.size(); ++l) {
        std::vector<NamedMaterial> its;
        for (std::size_t m = 0; m < materials.size() && m < library.size(); ++m) {
            if (library[m] == l) its.push_back(materials[m]);
        }
        if (its.empty()) continue;
        const MaterialLibrary& lib = libraries[l];
        const std::string label = detail::message_label(lib.path.string());
        Result<MtlRewrite> rewritten = rewrite_mtl(lib.text, lib.path.string(), its);
        if (!rewritten) return rewritten.error();
        if (rewritten->changed.empty()) continue;
        Result<std::string> on_disk = read_regular_file(lib.path, kMaxMtlBytes, "MTL files");
        if (!on_disk) return Error{label + ": " + on_disk.error().message + "; no MTL file was written"};
        if (*on_disk != lib.text) {
            return Error{label + ": changed on disk since the model was loaded; no MTL file was written "
                                 "(load the OBJ again to edit what it holds now)"};
        }
        for (const std::string& c : rewritten->changed) changed.push_back(lib.path.filename().string() + ": " + c);
        texts[l] = std::move(rewritten->text);
    }
    for (std::size_t l = 0; l < libraries.size(); ++l) {
        if (!texts[l]) continue;
        const auto written = write_file_atomically(libraries[l].path, *texts[l]);
        if (!written) return Error{detail::message_label(libraries[l].path.string()) + ": cannot save: " + written.error().describe()};
        libraries[l].text = std::move(*texts[l]);
    }
    return changed;
}

}  // namespace phonglab
