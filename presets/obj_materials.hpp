// The materials an OBJ's faces are drawn with: the files its mtllib statements name (read by
// load_obj, core/geometry/mesh_obj.hpp), parsed by the MTL reader (mtl_reader.hpp), and each
// usemtl group matched to the material of its name. `render --obj` and the editor use it.
#pragma once

#include "core/geometry/mesh_obj.hpp"
#include "core/imaging/image.hpp"
#include "core/scene/scene.hpp"
#include "core/support/result.hpp"

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace phonglab {

struct ObjMaterials {
    // The materials the mesh's groups name and the libraries hold, in the order the groups come
    // (each once): what Scene::mesh_materials holds for the mesh.
    std::vector<NamedMaterial> materials;
    // For each of `materials`: the library that defines it (an index into the libraries given)
    // and how many triangles its group holds.
    std::vector<std::size_t> library;
    std::vector<std::uint32_t> triangles;
    std::vector<std::string> warnings;
};

// - Each library is parsed by parse_mtl (`colours` as it says; MTL colours are linear unless the
//   file was written for three.js's MTLLoader), its warnings kept as it gives them
//   ("<mtl>:<line>: ..."); one that does not parse (UTF-16, a NUL byte, no material) is a
//   warning naming the OBJ's line ("model.obj:2: mtllib \"a.mtl\": a.mtl: ...; its materials
//   ignored"), and the others are still read.
// - A name the libraries define twice is the first one's (a warning names the second).
// - The groups whose name no library defines are one warning, naming them with their triangle
//   count ("model.obj: usemtl \"red\" (12 triangles), \"blue\" (2 triangles): no such material in
//   a.mtl; drawn with the current material"); faces before the first usemtl (the group "") are
//   drawn with the current material without a word.
// - A material's map_Kd path, relative to its MTL file's folder in the file, is made absolute
//   (from that folder); whoever draws reads the image (PhongRenderer::set_mesh_textures).
// `obj_label` names the OBJ in messages.
ObjMaterials read_obj_materials(const std::string& obj_label, const Mesh& mesh,
                                const std::vector<MaterialLibrary>& libraries,
                                Encoding colours = Encoding::Linear);

// The images of the materials' textures (map_Kd), each file read once, by path (as
// PhongRenderer::set_mesh_textures and render_reference take them); one that cannot be read is a
// warning ("model.obj: material \"wood\": map_Kd <why>; drawn without its texture"), and its
// material is drawn in its colour alone. A path that names no file but for the case of its
// letters (an MTL written on Windows: "SP_LUK.JPG" for sp_luk.JPG) reads the one file that
// matches it, with a warning; never a guess between two.
std::map<std::string, Image> load_material_textures(const std::string& obj_label,
                                                    const std::vector<NamedMaterial>& materials,
                                                    std::vector<std::string>& warnings);

// Writes the materials back into the libraries they came from (`library[i]` holds
// `materials[i]`, as ObjMaterials gives them, edited since): each library whose text the edits
// change (rewrite_mtl: only Ka, Kd, Ks, Ke and Ns statements) is replaced atomically, and its
// `text` becomes what was written. Each library is first read again: one whose file no longer
// holds the text it was read with (changed on disk since) is an error, and then nothing is
// written. Returns what changed, one entry a statement ("scene.mtl: Kd of \"red\""); empty
// when nothing did. A write that fails is an error naming the file, which is unchanged (those
// written before it stay written).
Result<std::vector<std::string>> save_obj_materials(std::vector<MaterialLibrary>& libraries,
                                                    const std::vector<std::size_t>& library,
                                                    const std::vector<NamedMaterial>& materials);

}  // namespace phonglab
