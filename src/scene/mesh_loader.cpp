#include "scene/mesh_loader.h"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include "core/atomic_file.h"
#include "core/error.h"

namespace mocapnav::scene {
namespace {

template <typename Reader>
vtkSmartPointer<vtkPolyData> Read(const std::filesystem::path& path) {
    vtkNew<Reader> reader;
    reader->SetFileName(path.c_str());
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(reader->GetOutputPort());
    triangles->PassLinesOff();
    triangles->PassVertsOff();
    triangles->Update();
    return triangles->GetOutput();
}

}  // namespace

TriangleMesh LoadMeshFile(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    // Not a device, a FIFO or a folder: a scene naming /dev/zero must not hang the reader.
    if (!core::IsFile(path))
        throw core::InputError({path.string()}, "not a regular file (a mesh must be a file)");
    vtkSmartPointer<vtkPolyData> poly;
    if (ext == ".obj") {
        poly = Read<vtkOBJReader>(path);
    } else if (ext == ".ply") {
        poly = Read<vtkPLYReader>(path);
    } else if (ext == ".stl") {
        poly = Read<vtkSTLReader>(path);
    } else {
        throw core::InputError({path.string()},
                               "unknown mesh format (expected .obj, .ply or .stl)");
    }
    TriangleMesh mesh;
    if (!poly || !poly->GetPoints() || poly->GetNumberOfPolys() == 0) {
        throw core::InputError({path.string()}, "no triangles could be read from this mesh file");
    }
    vtkPoints* points = poly->GetPoints();
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) {
        double p[3];
        points->GetPoint(i, p);
        mesh.vertices.emplace_back(p[0], p[1], p[2]);
    }
    vtkCellArray* polys = poly->GetPolys();
    polys->InitTraversal();
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    while (polys->GetNextCell(n, ids)) {
        if (n == 3)
            mesh.triangles.push_back(
                {static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2])});
    }
    if (mesh.triangles.empty())
        throw core::InputError({path.string()}, "the mesh has no triangles");
    // A NaN or infinite vertex would drop its triangle out of every test silently.
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
        for (const int v : mesh.triangles[t]) {
            const Eigen::Vector3d& p = mesh.vertices[static_cast<size_t>(v)];
            if (!p.allFinite())
                throw core::InputError(
                    {path.string()},
                    fmt::format(
                        "triangle {} has a vertex that is not a finite number: ({}, {}, {})", t + 1,
                        p.x(), p.y(), p.z()));
        }
    }
    return mesh;
}

}  // namespace mocapnav::scene
