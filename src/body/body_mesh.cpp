#include "body/body_mesh.h"

#include <algorithm>
#include <cmath>

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkQuadricDecimation.h>

#include "body/skin_weights.h"
#include "core/error.h"

namespace mocapnav::body {
namespace {

// Polynomial smooth minimum (after I. Quilez): min(a, b) where they differ by more than k,
// rounded by up to k / 4 where they meet.
double SmoothMin(double a, double b, double k) {
    const double h = std::max(k - std::abs(a - b), 0.0) / k;
    return std::min(a, b) - 0.25 * k * h * h;
}

// The smooth union's signed distance on a regular grid. Each piece is splatted into the
// voxels of its own bounds (grown by the blend and two voxels): every voxel next to the
// surface is then exact, and the far ones only need the right sign.
struct DistanceGrid {
    Eigen::Vector3d origin;
    double h = 0.01;
    std::array<int, 3> n{};
    std::vector<float> value;
    size_t Index(int x, int y, int z) const {
        return (static_cast<size_t>(z) * static_cast<size_t>(n[1]) + static_cast<size_t>(y)) *
                   static_cast<size_t>(n[0]) +
               static_cast<size_t>(x);
    }
};

Eigen::AlignedBox3d PieceBounds(const BodyPiece& p, double margin) {
    const Eigen::Vector3d r = Eigen::Vector3d::Constant(std::max(p.radius_a, p.radius_b) + margin);
    Eigen::AlignedBox3d box(p.a.cwiseMin(p.b) - r, p.a.cwiseMax(p.b) + r);
    return box;
}

DistanceGrid SampleUnion(const BodyPlan& plan, const BodyMeshSettings& s) {
    const double margin = s.blend_m + 3 * s.voxel_m;
    Eigen::AlignedBox3d all;
    for (const BodyPiece& p : plan.pieces) all.extend(PieceBounds(p, margin));
    DistanceGrid g;
    g.h = s.voxel_m;
    g.origin = all.min();
    for (int k = 0; k < 3; ++k)
        g.n[static_cast<size_t>(k)] = static_cast<int>(std::ceil(all.sizes()[k] / g.h)) + 1;
    g.value.assign(
        static_cast<size_t>(g.n[0]) * static_cast<size_t>(g.n[1]) * static_cast<size_t>(g.n[2]),
        1.0f);
    for (const BodyPiece& p : plan.pieces) {
        const Eigen::AlignedBox3d box = PieceBounds(p, margin);
        std::array<int, 3> lo{}, hi{};
        for (int k = 0; k < 3; ++k) {
            const auto kk = static_cast<size_t>(k);
            lo[kk] = std::max(0, static_cast<int>(std::floor((box.min()[k] - g.origin[k]) / g.h)));
            hi[kk] = std::min(g.n[kk] - 1,
                              static_cast<int>(std::ceil((box.max()[k] - g.origin[k]) / g.h)));
        }
        for (int z = lo[2]; z <= hi[2]; ++z) {
            for (int y = lo[1]; y <= hi[1]; ++y) {
                for (int x = lo[0]; x <= hi[0]; ++x) {
                    const Eigen::Vector3d q = g.origin + g.h * Eigen::Vector3d(x, y, z);
                    float& v = g.value[g.Index(x, y, z)];
                    const double d = RoundConeDistance(q, p.a, p.b, p.radius_a, p.radius_b);
                    v = static_cast<float>(SmoothMin(static_cast<double>(v), d, s.blend_m));
                }
            }
        }
    }
    return g;
}

// Contours the grid at zero and decimates the contour to the budget.
vtkSmartPointer<vtkPolyData> Contour(const DistanceGrid& g, int budget) {
    vtkNew<vtkImageData> image;
    image->SetDimensions(g.n[0], g.n[1], g.n[2]);
    image->SetSpacing(g.h, g.h, g.h);
    image->SetOrigin(g.origin.x(), g.origin.y(), g.origin.z());
    vtkNew<vtkFloatArray> scalars;
    scalars->SetNumberOfValues(static_cast<vtkIdType>(g.value.size()));
    for (size_t i = 0; i < g.value.size(); ++i)
        scalars->SetValue(static_cast<vtkIdType>(i), g.value[i]);
    image->GetPointData()->SetScalars(scalars);

    vtkNew<vtkFlyingEdges3D> contour;
    contour->SetInputData(image);
    contour->SetValue(0, 0.0);
    contour->ComputeNormalsOff();
    contour->ComputeGradientsOff();
    contour->ComputeScalarsOff();
    contour->Update();
    vtkSmartPointer<vtkPolyData> surface = contour->GetOutput();
    const vtkIdType cells = surface->GetNumberOfPolys();
    if (cells == 0) throw core::InternalError("body: the surface of the body is empty");
    if (cells <= budget) return surface;
    vtkNew<vtkQuadricDecimation> decimate;
    decimate->SetInputData(surface);
    decimate->SetTargetReduction(1.0 - static_cast<double>(budget) / static_cast<double>(cells));
    decimate->VolumePreservationOn();
    decimate->Update();
    return decimate->GetOutput();
}

}  // namespace

BodyMesh BuildBodyMesh(const BodyPlan& plan, const BodyMeshSettings& s) {
    if (plan.pieces.empty()) throw core::InternalError("body: no pieces to build a body from");
    const vtkSmartPointer<vtkPolyData> surface =
        Contour(SampleUnion(plan, s), std::max(100, s.triangles));
    BodyMesh mesh;
    vtkPoints* points = surface->GetPoints();
    mesh.vertices.resize(static_cast<size_t>(points->GetNumberOfPoints()));
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) {
        double p[3];
        points->GetPoint(i, p);
        mesh.vertices[static_cast<size_t>(i)] = Eigen::Vector3d(p[0], p[1], p[2]).cast<float>();
    }
    vtkCellArray* polys = surface->GetPolys();
    polys->InitTraversal();
    vtkNew<vtkIdList> ids;
    double volume6 = 0;
    while (polys->GetNextCell(ids)) {
        if (ids->GetNumberOfIds() != 3) continue;
        const Eigen::Vector3i t(static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)),
                                static_cast<int>(ids->GetId(2)));
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
        const auto v = [&](int k) {
            return mesh.vertices[static_cast<size_t>(t[k])].cast<double>();
        };
        volume6 += v(0).dot(v(1).cross(v(2)));
        mesh.triangles.push_back(t);
    }
    // Outward winding: a closed surface so wound encloses a positive volume.
    if (volume6 < 0) {
        for (Eigen::Vector3i& t : mesh.triangles) std::swap(t[1], t[2]);
    }
    AssignSkinWeights(plan, s.weight_falloff_m, mesh);
    return mesh;
}

}  // namespace mocapnav::body
