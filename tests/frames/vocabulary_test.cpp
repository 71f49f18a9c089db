// SPDX-License-Identifier: Apache-2.0
#include "frames/vocabulary.h"

#include <gtest/gtest.h>

#include <string>

namespace clay::frames {
namespace {

TEST(Vocabulary, GridsAreIndexedByTheirKindInFileOrder) {
  const GridKind kinds[] = {GridKind::Density, GridKind::Velocity,  GridKind::Surface,
                            GridKind::Colour,  GridKind::Component, GridKind::Field};
  for (std::size_t i = 0; i < kGrids.size(); ++i) {
    EXPECT_EQ(kGrids[i].kind, kinds[i]);
    EXPECT_EQ(&gridSpec(kinds[i]), &kGrids[i]);
  }
  EXPECT_STREQ(gridName(GridKind::Velocity), "vel");
  EXPECT_STREQ(gridName(GridKind::Colour), "Cd");
}

TEST(Vocabulary, ValueTypesAreOpenVdbsNamesOfTheTypesClayWrites) {
  EXPECT_EQ(gridSpec(GridKind::Density).valueType, openvdb::typeNameAsString<float>());
  EXPECT_EQ(gridSpec(GridKind::Surface).valueType, openvdb::typeNameAsString<float>());
  EXPECT_EQ(gridSpec(GridKind::Field).valueType, openvdb::typeNameAsString<float>());
  EXPECT_EQ(gridSpec(GridKind::Velocity).valueType, openvdb::typeNameAsString<openvdb::Vec3s>());
  EXPECT_EQ(gridSpec(GridKind::Colour).valueType, openvdb::typeNameAsString<openvdb::Vec3s>());
  EXPECT_EQ(gridSpec(GridKind::Component).valueType,
            openvdb::typeNameAsString<std::int32_t>());
  EXPECT_EQ(gridSpec(GridKind::Density).gridClass, openvdb::GRID_FOG_VOLUME);
  EXPECT_EQ(gridSpec(GridKind::Surface).gridClass, openvdb::GRID_LEVEL_SET);
}

}  // namespace
}  // namespace clay::frames
