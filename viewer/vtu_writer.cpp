// SPDX-License-Identifier: Apache-2.0
#include "viewer/vtu_writer.h"

#include <fmt/format.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkType.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <filesystem>
#include <system_error>

#include "core/check.h"
#include "core/error.h"
#include "io/atomic_file.h"

namespace clay::viewer {
namespace {

constexpr const char* kRegionArray = "region";
constexpr const char* kNamesSuffix = "_names";

// Collects VTK's error and warning events, which VTK would otherwise print (through its
// logger, to stderr): library code reports through exceptions instead. Observe the
// algorithm and its executive (which adds "returned failure for request" after every
// error); the first error is the specific one and the only one kept.
class VtkMessages {
 public:
  VtkMessages() {
    callback_->SetClientData(this);
    callback_->SetCallback(&VtkMessages::record);
  }
  void observe(vtkObject* object) {
    object->AddObserver(vtkCommand::ErrorEvent, callback_);
    object->AddObserver(vtkCommand::WarningEvent, callback_);
  }
  vtkCommand* command() { return callback_; }
  bool hasError() const { return failed_; }
  const std::string& error() const { return error_; }

 private:
  static void record(vtkObject*, unsigned long event, void* self, void* message) {
    auto* messages = static_cast<VtkMessages*>(self);
    if (event != vtkCommand::ErrorEvent || messages->failed_) return;
    messages->failed_ = true;
    std::string text = message ? static_cast<const char*>(message) : "unknown VTK error";
    // VTK prefixes "ERROR: In <file>, line <n>\n<class> (<address>): "; keep the message.
    const auto colon = text.find("): ");
    if (colon != std::string::npos) text = text.substr(colon + 3);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    messages->error_ = text;
  }

  vtkNew<vtkCallbackCommand> callback_;
  bool failed_ = false;
  std::string error_;
};

// Adds `arrays` to the grid as cell data, field data (the labels' names) and point data.
void addArrays(vtkUnstructuredGrid& grid, const tet::TetMesh& mesh, const TetArrays& arrays) {
  const auto tetCount = static_cast<vtkIdType>(mesh.tets.size());
  for (const auto& [name, values] : arrays.cellValues) {
    CLAY_CHECK_MSG(values.size() == mesh.tets.size(),
                   "cell array " + name + " has a value per tet");
    vtkNew<vtkDoubleArray> array;
    array->SetName(name.c_str());
    array->SetNumberOfValues(tetCount);
    for (vtkIdType t = 0; t < tetCount; ++t) array->SetValue(t, values[size_t(t)]);
    grid.GetCellData()->AddArray(array);
  }
  for (const TetArrays::Labels& labels : arrays.cellLabels) {
    CLAY_CHECK_MSG(labels.values.size() == mesh.tets.size(),
                   "cell array " + labels.name + " has a value per tet");
    vtkNew<vtkIntArray> array;
    array->SetName(labels.name.c_str());
    array->SetNumberOfValues(tetCount);
    for (vtkIdType t = 0; t < tetCount; ++t) {
      const std::int32_t v = labels.values[size_t(t)];
      CLAY_CHECK_MSG(v >= -1 && v < static_cast<std::int32_t>(labels.names.size()),
                     "label " + labels.name + " indexes its names");
      array->SetValue(t, v);
    }
    grid.GetCellData()->AddArray(array);
    vtkNew<vtkStringArray> names;
    names->SetName((labels.name + kNamesSuffix).c_str());
    names->SetNumberOfValues(static_cast<vtkIdType>(labels.names.size()));
    for (size_t k = 0; k < labels.names.size(); ++k) {
      names->SetValue(static_cast<vtkIdType>(k), labels.names[k]);
    }
    grid.GetFieldData()->AddArray(names);
  }
  for (const auto& [name, values] : arrays.pointVectors) {
    CLAY_CHECK_MSG(values.size() == mesh.points.size(),
                   "point array " + name + " has a value per point");
    vtkNew<vtkDoubleArray> array;
    array->SetName(name.c_str());
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    for (size_t i = 0; i < values.size(); ++i) {
      array->SetTuple3(static_cast<vtkIdType>(i), values[i].x(), values[i].y(), values[i].z());
    }
    grid.GetPointData()->AddArray(array);
  }
}

vtkNew<vtkUnstructuredGrid> toGrid(const tet::TetMesh& mesh, const TetArrays& arrays) {
  const auto pointCount = static_cast<vtkIdType>(mesh.points.size());
  const auto tetCount = static_cast<vtkIdType>(mesh.tets.size());
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(pointCount);
  for (vtkIdType i = 0; i < pointCount; ++i) {
    const Vec3& p = mesh.points[size_t(i)];
    points->SetPoint(i, p.x(), p.y(), p.z());
  }
  grid->SetPoints(points);

  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(tetCount + 1);
  connectivity->SetNumberOfValues(4 * tetCount);
  for (vtkIdType t = 0; t < tetCount; ++t) {
    offsets->SetValue(t, 4 * t);
    for (int k = 0; k < 4; ++k) {
      const std::uint32_t v = mesh.tets[size_t(t)][size_t(k)];
      CLAY_CHECK(v < mesh.points.size());
      connectivity->SetValue(4 * t + k, vtkIdType(v));
    }
  }
  offsets->SetValue(tetCount, 4 * tetCount);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  grid->SetCells(VTK_TETRA, cells);

  if (!mesh.tetRegion.empty()) {
    CLAY_CHECK(mesh.tetRegion.size() == mesh.tets.size());
    vtkNew<vtkIntArray> region;
    region->SetName(kRegionArray);
    region->SetNumberOfValues(tetCount);
    for (vtkIdType t = 0; t < tetCount; ++t) region->SetValue(t, mesh.tetRegion[size_t(t)]);
    grid->GetCellData()->AddArray(region);
  }
  addArrays(*grid, mesh, arrays);
  return grid;
}

// A one-component cell array: labels when it holds integers and has its names, else values.
void readCellArray(vtkUnstructuredGrid& grid, vtkDataArray& array, const std::string& name,
                   TetArrays& arrays) {
  const vtkIdType count = array.GetNumberOfTuples();
  auto* names = vtkStringArray::SafeDownCast(
      grid.GetFieldData()->GetAbstractArray((name + kNamesSuffix).c_str()));
  const bool integral = array.GetDataType() != VTK_FLOAT && array.GetDataType() != VTK_DOUBLE;
  if (integral && names) {
    TetArrays::Labels labels{name, std::vector<std::int32_t>(size_t(count)), {}};
    for (vtkIdType t = 0; t < count; ++t) {
      labels.values[size_t(t)] = static_cast<std::int32_t>(array.GetTuple1(t));
    }
    for (vtkIdType k = 0; k < names->GetNumberOfValues(); ++k) {
      labels.names.push_back(names->GetValue(k));
    }
    arrays.cellLabels.push_back(std::move(labels));
    return;
  }
  std::vector<double> values(static_cast<size_t>(count));
  for (vtkIdType t = 0; t < count; ++t) values[size_t(t)] = array.GetTuple1(t);
  arrays.cellValues.emplace_back(name, std::move(values));
}

void readPointVectors(vtkUnstructuredGrid& grid, TetArrays& arrays) {
  vtkPointData* data = grid.GetPointData();
  for (int a = 0; a < data->GetNumberOfArrays(); ++a) {
    vtkDataArray* array = data->GetArray(a);
    if (!array || array->GetNumberOfComponents() != 3 || !array->GetName()) continue;
    std::vector<Vec3> values(static_cast<size_t>(array->GetNumberOfTuples()));
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i) {
      const double* v = array->GetTuple3(i);
      values[size_t(i)] = Vec3(v[0], v[1], v[2]);
    }
    arrays.pointVectors.emplace_back(array->GetName(), std::move(values));
  }
}

}  // namespace

void writeVtu(const std::string& path, const tet::TetMesh& tets, const TetArrays& arrays) {
  vtkNew<vtkUnstructuredGrid> grid = toGrid(tets, arrays);
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  VtkMessages messages;
  messages.observe(writer);
  messages.observe(writer->GetExecutive());
  // Written to memory, then to the file whole or not at all.
  writer->WriteToOutputStringOn();
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();  // raw binary, not base64
  writer->SetCompressorTypeToZLib();
  writer->SetHeaderTypeToUInt64();  // arrays over 4 GiB
  const int ok = writer->Write();
  if (!ok || messages.hasError() || writer->GetErrorCode() != vtkErrorCode::NoError) {
    const unsigned long code = writer->GetErrorCode();
    throw IoError(fmt::format("cannot write {}: {}", path,
                              messages.hasError() ? messages.error()
                              : code != 0         ? vtkErrorCode::GetStringFromErrorCode(code)
                                                  : "VTK writer failed"));
  }
  io::writeFileAtomically(path, writer->GetOutputString());
}

tet::TetMesh readVtu(const std::string& path, TetArrays* arrays) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw IoError(fmt::format("cannot read {}: no such file", path));
  }
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  VtkMessages messages;
  messages.observe(reader);
  messages.observe(reader->GetExecutive());
  reader->SetReaderErrorObserver(messages.command());
  reader->SetParserErrorObserver(messages.command());
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  if (messages.hasError() || reader->GetErrorCode() != vtkErrorCode::NoError || !grid) {
    throw IoError(fmt::format("cannot read {}: {}", path,
                              messages.hasError() ? messages.error() : "not a VTK XML grid"));
  }
  tet::TetMesh mesh;
  mesh.points.resize(size_t(grid->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) {
    double p[3];
    grid->GetPoint(i, p);
    mesh.points[size_t(i)] = Vec3(p[0], p[1], p[2]);
  }
  const vtkIdType cellCount = grid->GetNumberOfCells();
  mesh.tets.resize(size_t(cellCount));
  vtkCellArray* cells = grid->GetCells();
  for (vtkIdType c = 0; c < cellCount; ++c) {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    cells->GetCellAtId(c, size, ids);
    if (grid->GetCellType(c) != VTK_TETRA || size != 4) {
      throw IoError(fmt::format("cannot read {}: cell {} is not a tetrahedron", path, c));
    }
    for (int k = 0; k < 4; ++k) mesh.tets[size_t(c)][size_t(k)] = std::uint32_t(ids[k]);
  }
  vtkCellData* data = grid->GetCellData();
  for (int a = 0; a < data->GetNumberOfArrays(); ++a) {
    vtkDataArray* array = data->GetArray(a);
    if (!array || array->GetNumberOfComponents() != 1 || array->GetNumberOfTuples() != cellCount) {
      continue;
    }
    const std::string name = array->GetName() ? array->GetName() : "";
    if (name == kRegionArray) {
      mesh.tetRegion.resize(size_t(cellCount));
      for (vtkIdType t = 0; t < cellCount; ++t) {
        mesh.tetRegion[size_t(t)] = static_cast<std::int32_t>(array->GetTuple1(t));
      }
    } else if (arrays) {
      readCellArray(*grid, *array, name, *arrays);
    }
  }
  if (arrays) readPointVectors(*grid, *arrays);
  return mesh;
}

}  // namespace clay::viewer
