#include "report/vtk_export.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyLine.h>
#include <vtkXMLPolyDataReader.h>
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

PolyData ReadVtp(const std::filesystem::path& path) {
    if (!std::filesystem::exists(path)) throw core::InputError({path.string()}, "no such file");
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    if (reader->GetErrorCode() != 0 || !poly) {
        throw core::InputError({path.string()}, "VTK cannot read this PolyData file");
    }
    PolyData out;
    for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) {
        double p[3];
        poly->GetPoint(i, p);
        out.points.emplace_back(p[0], p[1], p[2]);
    }
    vtkCellArray* lines = poly->GetLines();
    vtkNew<vtkIdList> ids;
    lines->InitTraversal();
    while (lines->GetNextCell(ids)) {
        std::vector<int> line;
        for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
            line.push_back(static_cast<int>(ids->GetId(k)));
        out.lines.push_back(std::move(line));
    }
    return out;
}

}  // namespace mocapnav::report
