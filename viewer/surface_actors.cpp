// SPDX-License-Identifier: Apache-2.0
#include "viewer/surface_actors.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkUnsignedCharArray.h>

#include "core/colour.h"

namespace clay::viewer {

bool isFleshComponent(const std::string& name) {
  return name.find("/flesh") != std::string::npos || name.find("/strand#") != std::string::npos;
}

namespace {

// The mesh's triangles whose first vertex is (or is not) in a flesh component.
vtkSmartPointer<vtkPolyData> meshPolyData(const TriangleMesh& m,
                                          const std::vector<std::string>& names, bool flesh) {
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(vtkIdType(m.points.size()));
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    points->SetPoint(vtkIdType(i), m.points[i].data());
  }
  vtkNew<vtkCellArray> cells;
  for (const auto& t : m.triangles) {
    const std::int32_t c = m.components.empty() ? -1 : m.components[t[0]];
    const bool inFlesh =
        c >= 0 && std::size_t(c) < names.size() && isFleshComponent(names[std::size_t(c)]);
    if (inFlesh != flesh) continue;
    const vtkIdType ids[3] = {vtkIdType(t[0]), vtkIdType(t[1]), vtkIdType(t[2])};
    cells->InsertNextCell(3, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(cells);
  if (m.normals.size() == m.points.size()) {
    vtkNew<vtkFloatArray> n;
    n->SetNumberOfComponents(3);
    n->SetNumberOfTuples(vtkIdType(m.normals.size()));
    for (std::size_t i = 0; i < m.normals.size(); ++i) {
      n->SetTuple3(vtkIdType(i), m.normals[i].x(), m.normals[i].y(), m.normals[i].z());
    }
    poly->GetPointData()->SetNormals(n);
  }
  if (m.colours.size() == m.points.size()) {
    vtkNew<vtkUnsignedCharArray> c;
    c->SetNumberOfComponents(3);
    c->SetNumberOfTuples(vtkIdType(m.colours.size()));
    for (std::size_t i = 0; i < m.colours.size(); ++i) {
      c->SetTuple3(vtkIdType(i), 255 * linearToSrgb(m.colours[i].x()),
                   255 * linearToSrgb(m.colours[i].y()), 255 * linearToSrgb(m.colours[i].z()));
    }
    poly->GetPointData()->SetScalars(c);
  }
  return poly;
}

}  // namespace

void SurfaceActors::show(const std::vector<std::shared_ptr<const TriangleMesh>>& pieces,
                         const std::vector<std::string>& components, vtkPlane* clip,
                         vtkRenderer* renderer) {
  std::map<const TriangleMesh*, Piece> next;
  for (const auto& mesh : pieces) {
    auto old = shown_.find(mesh.get());
    if (old != shown_.end()) {
      next.insert(shown_.extract(old));
      continue;
    }
    Piece piece{mesh, vtkSmartPointer<vtkActor>::New(), vtkSmartPointer<vtkActor>::New()};
    for (const bool flesh : {false, true}) {
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputData(meshPolyData(*mesh, components, flesh));
      mapper->AddClippingPlane(clip);
      vtkActor* actor = flesh ? piece.flesh : piece.body;
      actor->SetMapper(mapper);
      renderer->AddActor(actor);
    }
    next.emplace(mesh.get(), std::move(piece));
  }
  for (const auto& [mesh, piece] : shown_) {  // the pieces no longer shown
    renderer->RemoveActor(piece.body);
    renderer->RemoveActor(piece.flesh);
  }
  shown_ = std::move(next);
}

void SurfaceActors::setFleshVisible(bool visible) {
  for (const auto& [mesh, piece] : shown_) piece.flesh->SetVisibility(visible);
}

}  // namespace clay::viewer
