// SPDX-License-Identifier: Apache-2.0
// .vtu writing: exact round trip of points and tets through VTK's XML reader, cell data by
// name, validation, and atomic failure in a missing directory.
#include "viewer/vtu_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/check.h"
#include "core/error.h"
#include "tests/support/temp_dir.h"

namespace clay::viewer {
namespace {

namespace fs = std::filesystem;

// Two tets sharing a face, with coordinates that float32 would round.
tet::TetMesh twoTets() {
  tet::TetMesh m;
  m.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0.1, 0.2, 1.0 / 3.0),
              Vec3(0.1, 0.2, -1.0 / 3.0)};
  m.tets = {{0, 1, 2, 3}, {0, 2, 1, 4}};
  return m;
}

class VtuWriter : public test::TempDirTest {};

TEST_F(VtuWriter, RoundTripIsExactAndKeepsCellData) {
  const fs::path dir = dir_;
  tet::TetMesh mesh = twoTets();
  mesh.tetRegion = {3, -1};
  TetArrays data;
  data.cellValues = {{"quality", {0.5, 1.0 / 7.0}}};
  data.cellLabels = {{"component", {2, -1}, {"A/a", "A/b", "B/c"}}};
  data.pointVectors = {
      {"velocity",
       {Vec3(1, 2, 3), Vec3(0, 0, 0), Vec3(-1.0 / 3.0, 0, 1), Vec3(4, 5, 6), Vec3(0.1, 0.2, 0.3)}}};
  const std::string path = (dir / "m.vtu").string();
  writeVtu(path, mesh, data);
  ASSERT_TRUE(fs::exists(path));

  // Binary appended, compressed (the header says so; the data is not base64 text); labels
  // are Int32, their names a string array in the field data.
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("vtkZLibDataCompressor"), std::string::npos);
  EXPECT_NE(text.find("format=\"appended\""), std::string::npos);
  EXPECT_NE(text.find("encoding=\"raw\""), std::string::npos);
  EXPECT_NE(text.find("Float64"), std::string::npos);
  EXPECT_NE(text.find("<DataArray type=\"Int32\" Name=\"component\""), std::string::npos);
  EXPECT_NE(text.find("<FieldData>"), std::string::npos);
  EXPECT_NE(text.find("Name=\"component_names\""), std::string::npos);
  EXPECT_NE(text.find("<PointData>"), std::string::npos);

  TetArrays back;
  const tet::TetMesh read = readVtu(path, &back);
  EXPECT_EQ(read.points, mesh.points);  // doubles, bit for bit
  EXPECT_EQ(read.tets, mesh.tets);
  EXPECT_EQ(read.tetRegion, mesh.tetRegion);
  ASSERT_EQ(back.cellValues.size(), 1u);
  EXPECT_EQ(back.cellValues[0], data.cellValues[0]);
  ASSERT_EQ(back.cellLabels.size(), 1u);
  EXPECT_EQ(back.cellLabels[0].name, "component");
  EXPECT_EQ(back.cellLabels[0].values, data.cellLabels[0].values);
  EXPECT_EQ(back.cellLabels[0].names, data.cellLabels[0].names);
  ASSERT_EQ(back.pointVectors.size(), 1u);
  EXPECT_EQ(back.pointVectors[0], data.pointVectors[0]);
  // Writing again replaces the file and leaves no temporary.
  writeVtu(path, twoTets());
  EXPECT_TRUE(readVtu(path).tetRegion.empty());
  size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1u);
  fs::remove_all(dir);
}

TEST_F(VtuWriter, MissingDirectoryIsAnIoErrorAndLeavesNothing) {
  const fs::path dir = dir_ / "missing";
  ASSERT_FALSE(fs::exists(dir));
  try {
    writeVtu((dir / "m.vtu").string(), twoTets());
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir));
}

TEST_F(VtuWriter, InconsistentMeshIsAnInternalError) {
  const fs::path dir = dir_;
  const std::string path = (dir / "m.vtu").string();
  TetArrays shortValues;
  shortValues.cellValues = {{"short", {1.0}}};
  EXPECT_THROW(writeVtu(path, twoTets(), shortValues), InternalError);
  TetArrays badLabel;
  badLabel.cellLabels = {{"component", {0, 2}, {"A/a", "A/b"}}};  // 2 has no name
  EXPECT_THROW(writeVtu(path, twoTets(), badLabel), InternalError);
  TetArrays shortPoints;
  shortPoints.pointVectors = {{"velocity", {Vec3(1, 2, 3)}}};
  EXPECT_THROW(writeVtu(path, twoTets(), shortPoints), InternalError);
  tet::TetMesh broken = twoTets();
  broken.tets[1][3] = 99;
  EXPECT_THROW(writeVtu(path, broken), InternalError);
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST_F(VtuWriter, ReadingAMissingOrBrokenFileIsAnIoError) {
  const fs::path dir = dir_;
  EXPECT_THROW(readVtu((dir / "none.vtu").string()), IoError);
  const std::string junk = (dir / "junk.vtu").string();
  std::ofstream(junk) << "not xml at all";
  EXPECT_THROW(readVtu(junk), IoError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace clay::viewer
