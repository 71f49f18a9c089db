// SPDX-License-Identifier: Apache-2.0
// The view's surface on screen: a frame's mesh pieces (vdb/mesh_pieces.h), each drawn by two
// actors — its body and its flesh triangles, so that the flesh can be hidden — in component
// colours. Showing the next frame keeps the actors of the pieces it shares with the one on
// screen (the same pointers), so an edit's update redraws only the pieces it changed.
#pragma once

#include <vtkActor.h>
#include <vtkPlane.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/triangle_mesh.h"

namespace clay::viewer {

/// Whether a scene component (by its name in the frames) is of the flesh layer.
bool isFleshComponent(const std::string& name);

class SurfaceActors {
 public:
  /// Puts `pieces` on `renderer` in place of those shown, clipped by `clip`; `components`
  /// names the components the meshes' vertices carry (to tell flesh from body).
  void show(const std::vector<std::shared_ptr<const TriangleMesh>>& pieces,
            const std::vector<std::string>& components, vtkPlane* clip, vtkRenderer* renderer);
  void setFleshVisible(bool visible);

 private:
  struct Piece {
    std::shared_ptr<const TriangleMesh> mesh;  // kept alive while its actors show it
    vtkSmartPointer<vtkActor> body, flesh;
  };
  std::map<const TriangleMesh*, Piece> shown_;
};

}  // namespace clay::viewer
