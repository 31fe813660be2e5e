#pragma once
// Mesh files (OBJ, PLY, STL) through VTK's readers, triangulated.

#include <filesystem>

#include "scene/scene.h"

namespace mocapnav::scene {

// Reads a mesh file as triangles in its own coordinates; the file is taken as Z up and in
// metres. Throws InputError naming the file when it cannot be read or holds no triangles.
TriangleMesh LoadMeshFile(const std::filesystem::path& path);

}  // namespace mocapnav::scene
