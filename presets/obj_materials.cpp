#include "presets/obj_materials.hpp"

#include "core/imaging/image_file.hpp"
#include "core/support/utf8.hpp"
#include "presets/mtl_reader.hpp"

#include <map>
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
    std::vector<std::string> library_names;  // quoted, for messages
};

Defined read_libraries(const std::string& obj_label, const std::vector<MaterialLibrary>& libraries,
                       Encoding colours, std::vector<std::string>& warnings) {
    Defined defined;
    for (const MaterialLibrary& library : libraries) {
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
    for (const NamedMaterial& m : materials) {
        const std::string& path = m.material.diffuse_texture;
        if (path.empty() || textures.count(path) || failed.count(path)) continue;
        Result<Image> image = load_image_file(path);
        if (image) {
            textures.emplace(path, std::move(image).value());
        } else {
            failed.insert(path);
            warnings.push_back(obj + ": material \"" + printable_field(m.name) + "\": map_Kd " +
                               image.error().message + "; drawn without its texture");
        }
    }
    return textures;
}

}  // namespace phonglab
