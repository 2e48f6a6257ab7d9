#pragma once
// MeshFormat: the file formats screwmesh writes (and reads back), with their names and extensions.
#include <filesystem>
#include <optional>
#include <span>
#include <string_view>

namespace screwmesh::export_ {

// step is no mesh: exact B-rep solids written by cad::write_step from the parts' exact solids
// (write_mesh refuses it); the rest are triangle meshes.
enum class MeshFormat { stl_binary, stl_ascii, obj, ply, glb, threemf, step };

// Every mesh format (write_mesh's), in the order a run writes them.
std::span<const MeshFormat> all_formats();

// Every format a spec may name: the mesh formats, then step.
std::span<const MeshFormat> spec_formats();

// The format's name as the CLI spells it: "stl", "stl-ascii", "obj", "ply", "glb", "3mf", "step".
std::string_view format_name(MeshFormat f);

// The inverse of format_name; nullopt for an unknown name.
std::optional<MeshFormat> parse_format(std::string_view name);

// The file extension with its dot (".stl" for both STL flavours, ".step").
std::string_view extension(MeshFormat f);

// True when the format keeps several named, coloured parts in one file (OBJ, glTF, 3MF; STEP keeps
// named solids, uncoloured); STL and
// PLY hold one nameless mesh, so an assembly written to them is the union of its parts.
bool keeps_parts(MeshFormat f);

// File length units per millimetre: 1 for every format but glTF, whose unit is the metre (0.001),
// so that Blender and web viewers show a part at its real size. The reader undoes it.
double file_units_per_millimetre(MeshFormat f);

// File length units per millimetre for a file to be read, judged by its extension (.glb/.gltf are
// metres, everything else millimetres).
double file_units_per_millimetre(const std::filesystem::path& path);

}  // namespace screwmesh::export_
