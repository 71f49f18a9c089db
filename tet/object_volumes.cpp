// SPDX-License-Identifier: Apache-2.0
#include "tet/object_volumes.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.h"
#include "vdb/mesh.h"

namespace clay::tet {

namespace {

// "Dancer" from "Dancer/l_thigh" (the text before the first '/').
std::string objectOf(const std::string& componentName) {
  return componentName.substr(0, componentName.find('/'));
}

}  // namespace

std::vector<int> componentObjects(const std::vector<std::string>& componentNames,
                                  std::vector<std::string>* objectNames) {
  std::vector<std::string> objects;
  std::vector<int> out;
  for (const std::string& name : componentNames) {
    const std::string o = objectOf(name);
    auto it = std::find(objects.begin(), objects.end(), o);
    if (it == objects.end()) it = objects.insert(objects.end(), o);
    out.push_back(static_cast<int>(it - objects.begin()));
  }
  if (objectNames) *objectNames = std::move(objects);
  return out;
}

std::vector<ObjectVolume> objectVolumes(const openvdb::FloatGrid& density,
                                        const openvdb::Int32Grid& component,
                                        const std::vector<std::string>& componentNames, double iso,
                                        const TetOptions& tetOptions) {
  std::vector<std::string> objects;
  const std::vector<int> objectOfComponent = componentObjects(componentNames, &objects);
  const double voxel = density.voxelSize()[0];
  const double voxelCube = voxel * voxel * voxel;
  std::vector<ObjectVolume> out;
  const auto winners = component.getConstAccessor();
  for (size_t o = 0; o < objects.size(); ++o) {
    ObjectVolume v;
    v.object = objects[o];
    // The object's region: its density where one of its components wins, 0 elsewhere, so
    // the isosurface of the copy is the object's own surface (contact faces included).
    openvdb::FloatGrid::Ptr own = density.deepCopy();
    own->tree().voxelizeActiveTiles();  // so that every active value is one voxel
    for (auto it = own->beginValueOn(); it; ++it) {
      const openvdb::Int32 w = winners.getValue(it.getCoord());
      bool mine = false;
      if (w >= 0) {
        if (static_cast<size_t>(w) >= objectOfComponent.size()) {
          throw ModelError(
              fmt::format("component grid holds index {} but the frame names {} "
                          "components",
                          w, objectOfComponent.size()));
        }
        mine = objectOfComponent[w] == static_cast<int>(o);
      }
      if (!mine) {
        it.setValue(0.0f);
      } else if (static_cast<double>(*it) > iso) {
        ++v.voxels;
      }
    }
    v.voxelVolume = static_cast<double>(v.voxels) * voxelCube;
    if (v.voxels > 0) {
      const TriangleMesh surface = vdb::meshFromDensity(*own, iso, 0.0);
      if (!surface.empty()) {
        const TetMesh tets = tetrahedralize(surface, tetOptions);
        const TetStats s = tetStats(tets);
        v.tetVolume = s.volume;
        v.tets = s.tets;
      }
    }
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace clay::tet
