#include "report/vtk_export.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyLine.h>
#include <vtkXMLPolyDataWriter.h>

#include "core/atomic_file.h"
#include "core/error.h"

namespace mocapnav::report {

void WriteVtp(const PolyData& data, const std::filesystem::path& path) {
    vtkNew<vtkPoints> points;
    for (const Eigen::Vector3d& p : data.points) points->InsertNextPoint(p.x(), p.y(), p.z());
    vtkNew<vtkCellArray> lines;
    for (const auto& line : data.lines) {
        if (line.size() < 2) continue;  // VTK cannot write a polyline of fewer points
        lines->InsertNextCell(static_cast<vtkIdType>(line.size()));
        for (int i : line) lines->InsertCellPoint(i);
    }
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetLines(lines);
    if (data.vertices) {
        vtkNew<vtkCellArray> verts;
        for (vtkIdType i = 0; i < static_cast<vtkIdType>(data.points.size()); ++i) {
            verts->InsertNextCell(1);
            verts->InsertCellPoint(i);
        }
        poly->SetVerts(verts);
    }
    for (const auto& [name, values] : data.point_scalars) {
        vtkNew<vtkDoubleArray> a;
        a->SetName(name.c_str());
        for (double v : values) a->InsertNextValue(v);
        poly->GetPointData()->AddArray(a);
    }
    for (const auto& [name, values] : data.line_scalars) {
        vtkNew<vtkDoubleArray> a;
        a->SetName(name.c_str());
        if (data.vertices) {
            for (size_t i = 0; i < data.points.size(); ++i)
                a->InsertNextValue(0);  // vertex cells come first
        }
        for (double v : values) a->InsertNextValue(v);
        poly->GetCellData()->AddArray(a);
    }
    core::TempFile temp(path);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(temp.path().c_str());
    writer->SetInputData(poly);
    writer->SetDataModeToBinary();
    if (writer->Write() != 1)
        throw core::InputError({path.string()}, "VTK could not write this file");
    temp.Commit();
}

}  // namespace mocapnav::report
