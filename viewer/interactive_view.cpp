// SPDX-License-Identifier: Apache-2.0
#include "viewer/interactive_view.h"

#include <fmt/format.h>
#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkImplicitPlaneRepresentation.h>
#include <vtkImplicitPlaneWidget2.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLineSource.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPlane.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSliderRepresentation2D.h>
#include <vtkSliderWidget.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

#include "core/colour.h"
#include "core/error.h"
#include "io/frame_pattern.h"
#include "render/image_plugin.h"
#include "vdb/slice_raster.h"
#include "viewer/slice_props.h"

namespace clay::viewer {

namespace {

bool isFlesh(const std::string& name) {
  return name.find("/flesh") != std::string::npos || name.find("/strand#") != std::string::npos;
}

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
    const bool inFlesh = c >= 0 && std::size_t(c) < names.size() && isFlesh(names[std::size_t(c)]);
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

class View;

// Trackball camera with the view's keys first (the style's own p, f, s, ... are replaced).
class ViewStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static ViewStyle* New();
  vtkTypeMacro(ViewStyle, vtkInteractorStyleTrackballCamera) View* view = nullptr;
  void OnChar() override;
  void OnKeyPress() override;
};
vtkStandardNewMacro(ViewStyle);

class View {
 public:
  View(const std::function<ViewFrame(int)>& frameAt, const ViewOptions& o)
      : frameAt_(frameAt), o_(o) {}

  void run();
  bool key(const std::string& sym);  // true if it was one of the view's keys
  /// Resamples the section at `pixels` x `pixels` (coarse while the plane is dragged).
  void updateSlice(int pixels = 320);
  void goTo(int f) {
    if (f == current_) return;
    loadFrame(f);
    window_->Render();
  }

 private:
  void loadFrame(int f);  // fetches frame f, then showFrame()
  void showFrame();       // puts frame_ on screen
  void updatePrimitives();
  void screenshot();
  void status();

  std::function<ViewFrame(int)> frameAt_;
  ViewOptions o_;
  ViewFrame frame_;
  int current_ = 1, shots_ = 0;
  std::string failed_;  // the last screenshot error, reported when the view closes
  bool showPrimitives_ = false, showFlesh_ = true, showSlice_ = true, cutaway_ = true;
  vtkNew<vtkPlane> clip_;  // the cutaway: the surface's half nearer the camera is removed
  vtkNew<vtkRenderer> renderer_;
  vtkNew<vtkRenderWindow> window_;
  vtkNew<vtkRenderWindowInteractor> interactor_;
  vtkNew<vtkActor> body_, flesh_;
  std::vector<vtkSmartPointer<vtkProp3D>> sliceProps_, primitiveProps_;
  vtkNew<vtkImplicitPlaneRepresentation> planeRep_;
  vtkNew<vtkImplicitPlaneWidget2> plane_;
  vtkNew<vtkSliderRepresentation2D> sliderRep_;
  vtkNew<vtkSliderWidget> slider_;
  vtkNew<vtkTextActor> status_, help_;
  Aabb bounds_;
};

void ViewStyle::OnChar() {
  // Every key is handled in OnKeyPress; swallowing chars keeps the style's defaults
  // (wireframe, pick, fly-to, ...) from also firing, except its quit keys.
  const std::string sym = GetInteractor()->GetKeySym() ? GetInteractor()->GetKeySym() : "";
  if (sym == "q" || sym == "e") vtkInteractorStyleTrackballCamera::OnChar();
}

void ViewStyle::OnKeyPress() {
  const char* s = GetInteractor()->GetKeySym();
  if (!s || !view || !view->key(s)) vtkInteractorStyleTrackballCamera::OnKeyPress();
}

void View::status() {
  status_->SetInput(
      fmt::format(
          "frame {}{}  ·  {} triangles  ·  primitives {}  ·  flesh {}  ·  slice {}", current_,
          o_.lastFrame > o_.firstFrame ? fmt::format(" of {}-{}", o_.firstFrame, o_.lastFrame) : "",
          frame_.mesh.triangles.size(), showPrimitives_ ? "on" : "off", showFlesh_ ? "on" : "off",
          showSlice_ ? "on" : "off")
          .c_str());
}

void View::loadFrame(int f) {
  current_ = std::clamp(f, o_.firstFrame, o_.lastFrame);
  frame_ = frameAt_(current_);
  showFrame();
}

void View::showFrame() {
  for (const bool flesh : {false, true}) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(meshPolyData(frame_.mesh, frame_.grids.meta.components, flesh));
    mapper->AddClippingPlane(clip_);
    (flesh ? flesh_ : body_)->SetMapper(mapper);
  }
  flesh_->SetVisibility(showFlesh_);
  updatePrimitives();
  updateSlice();
  slider_->GetSliderRepresentation()->SetValue(current_);
  status();
  if (o_.message) {
    o_.message(fmt::format("frame {}: {} triangles", current_, frame_.mesh.triangles.size()));
  }
}

void View::updatePrimitives() {
  for (const auto& p : primitiveProps_) renderer_->RemoveViewProp(p);
  primitiveProps_.clear();
  if (!showPrimitives_ || !frame_.scene) return;
  const Scene& s = *frame_.scene;
  for (const SceneComponent& c : s.components) {
    if (!showFlesh_ && isFlesh(c.name)) continue;
    for (std::uint32_t k = c.firstPrimitive; k < c.firstPrimitive + c.primitiveCount; ++k) {
      const Primitive& p = s.primitives[k];
      // Spheres and capsules of the radius in isolation: the primitive's own surface.
      const double r = p.potential.isoRadius(s.iso).value_or(0.05 * p.radius());
      vtkNew<vtkPolyDataMapper> mapper;
      if (p.generator == GeneratorKind::Point) {
        vtkNew<vtkSphereSource> sphere;
        sphere->SetCenter(p.center.data());
        sphere->SetRadius(r);
        sphere->SetThetaResolution(20);
        sphere->SetPhiResolution(12);
        mapper->SetInputConnection(sphere->GetOutputPort());
      } else {
        vtkNew<vtkLineSource> line;
        line->SetPoint1(p.center.data());
        line->SetPoint2(p.end.data());
        vtkNew<vtkTubeFilter> tube;
        tube->SetInputConnection(line->GetOutputPort());
        tube->SetRadius(r);
        tube->SetNumberOfSides(16);
        tube->CappingOn();
        mapper->SetInputConnection(tube->GetOutputPort());
      }
      auto actor = vtkSmartPointer<vtkActor>::New();
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(linearToSrgb(c.colour.r), linearToSrgb(c.colour.g),
                                     linearToSrgb(c.colour.b));
      actor->GetProperty()->SetOpacity(p.strength() > 0 ? 0.45 : 0.9);
      if (p.strength() < 0) actor->GetProperty()->SetColor(0.1, 0.1, 0.1);
      renderer_->AddViewProp(actor);
      primitiveProps_.push_back(actor);
    }
  }
}

void View::updateSlice(int pixels) {
  for (const auto& p : sliceProps_) renderer_->RemoveViewProp(p);
  sliceProps_.clear();
  planeRep_->SetVisibility(showSlice_);
  double origin[3], normal[3];
  planeRep_->GetOrigin(origin);
  planeRep_->GetNormal(normal);
  {
    // Keep the half of the surface beyond the plane as seen from the camera.
    double eye[3];
    renderer_->GetActiveCamera()->GetPosition(eye);
    double side = 0;
    for (int a = 0; a < 3; ++a) side += (eye[a] - origin[a]) * normal[a];
    const double k = showSlice_ && cutaway_ ? (side > 0 ? -1.0 : 1.0) : 0.0;
    clip_->SetOrigin(origin);
    // A zero normal would clip nothing useful: move the plane far away instead.
    if (k == 0) {
      clip_->SetNormal(0, 0, 1);
      clip_->SetOrigin(0, 0, -1e30);
    } else {
      clip_->SetNormal(k * normal[0], k * normal[1], k * normal[2]);
    }
  }
  if (!showSlice_) return;
  const SlicePlane plane =
      planeThrough(Vec3(origin[0], origin[1], origin[2]), Vec3(normal[0], normal[1], normal[2]));
  const vdb::SliceWindow w = vdb::fitWindow(bounds_, plane, pixels, pixels, 0.0);
  vdb::SliceRaster raster;
  if (frame_.scene) {
    raster = vdb::sliceScene(*frame_.scene, o_.field, plane, w);
  } else if (frame_.grids.field || frame_.grids.density) {
    raster = vdb::sliceGrids(frame_.grids, plane, w);
  } else {
    return;
  }
  SliceStyle style;
  style.primitives = showPrimitives_;
  vtkNew<vtkMatrix4x4> m;  // plane coordinates (a, b, z) to world
  for (int r = 0; r < 3; ++r) {
    m->SetElement(r, 0, plane.u[r]);
    m->SetElement(r, 1, plane.v[r]);
    m->SetElement(r, 2, plane.normal()[r]);
    m->SetElement(r, 3, plane.origin[r]);
  }
  for (const auto& p : sliceProps(raster, style)) {
    p->SetUserMatrix(m);
    renderer_->AddViewProp(p);
    sliceProps_.push_back(p);
  }
}

void View::screenshot() {
  const render::RenderedImage image = windowImage(window_);
  ++shots_;
  const io::FramePattern pattern(o_.screenshot, true, {".png", ".jpg", ".jpeg", ".exr"});
  const std::string path = pattern.hasFrameToken() ? pattern.path(shots_) : o_.screenshot;
  render::ImageWriteOptions wo;
  wo.opaque = true;
  render::writeImage(path, image, wo);
  if (o_.message) o_.message("screenshot: " + path);
}

bool View::key(const std::string& sym) {
  if (sym == "Right" || sym == "n") {
    if (current_ < o_.lastFrame) loadFrame(current_ + 1);
  } else if (sym == "Left" || sym == "b") {
    if (current_ > o_.firstFrame) loadFrame(current_ - 1);
  } else if (sym == "Home") {
    loadFrame(o_.firstFrame);
  } else if (sym == "End") {
    loadFrame(o_.lastFrame);
  } else if (sym == "p") {
    showPrimitives_ = !showPrimitives_;
    updatePrimitives();
    updateSlice();
  } else if (sym == "f") {
    showFlesh_ = !showFlesh_;
    flesh_->SetVisibility(showFlesh_);
    updatePrimitives();
  } else if (sym == "k") {
    showSlice_ = !showSlice_;
    updateSlice();
  } else if (sym == "c") {
    cutaway_ = !cutaway_;
    updateSlice();
  } else if (sym == "x" || sym == "y" || sym == "z") {
    const double n[3] = {sym == "x" ? 1.0 : 0.0, sym == "y" ? 1.0 : 0.0, sym == "z" ? 1.0 : 0.0};
    planeRep_->SetNormal(n[0], n[1], n[2]);
    updateSlice();
  } else if (sym == "i") {
    window_->Render();
    // A failed screenshot must not end an interactive session: say so, and fail at the end.
    try {
      screenshot();
    } catch (const Error& e) {
      failed_ = e.what();
      if (o_.message) o_.message(std::string("screenshot failed: ") + e.what());
    }
    return true;
  } else {
    return false;
  }
  status();
  window_->Render();
  return true;
}

void View::run() {
  renderer_->SetBackground(0.93, 0.93, 0.95);
  renderer_->AddActor(body_);
  renderer_->AddActor(flesh_);
  window_->AddRenderer(renderer_);
  window_->SetSize(o_.width, o_.height);
  window_->SetWindowName("clay view");
  interactor_->SetRenderWindow(window_);
  vtkNew<ViewStyle> style;
  style->view = this;
  interactor_->SetInteractorStyle(style);
  status_->GetTextProperty()->SetFontSize(16);
  status_->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  status_->SetDisplayPosition(10, o_.height - 28);
  help_->SetInput(viewKeyHelp().c_str());
  help_->GetTextProperty()->SetFontSize(12);
  help_->GetTextProperty()->SetColor(0.25, 0.25, 0.25);
  help_->SetDisplayPosition(10, 60);
  renderer_->AddViewProp(status_);
  renderer_->AddViewProp(help_);
  // The first frame fixes the bounds the plane widget and slices use.
  current_ = o_.firstFrame;
  frame_ = frameAt_(current_);
  for (const Vec3& p : frame_.mesh.points) bounds_.extend(p);
  if (frame_.scene) bounds_.extend(frame_.scene->influenceBounds());
  if (bounds_.empty()) bounds_.extend(Vec3::Zero());
  double b[6] = {bounds_.min.x(), bounds_.max.x(), bounds_.min.y(),
                 bounds_.max.y(), bounds_.min.z(), bounds_.max.z()};
  planeRep_->SetPlaceFactor(1.0);
  planeRep_->PlaceWidget(b);
  const Vec3 c = 0.5 * (bounds_.min + bounds_.max);
  planeRep_->SetOrigin(c.x(), c.y(), c.z());
  planeRep_->SetNormal(0, 0, 1);
  planeRep_->OutlineTranslationOff();
  planeRep_->SetDrawPlane(false);
  plane_->SetInteractor(interactor_);
  plane_->SetRepresentation(planeRep_);
  vtkNew<vtkCallbackCommand> onPlane;
  onPlane->SetClientData(this);
  onPlane->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<View*>(self)->updateSlice();
  });
  plane_->AddObserver(vtkCommand::EndInteractionEvent, onPlane);
  // While dragging, a coarse section follows the plane; letting go refines it.
  vtkNew<vtkCallbackCommand> onDrag;
  onDrag->SetClientData(this);
  onDrag->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<View*>(self)->updateSlice(80);
  });
  plane_->AddObserver(vtkCommand::InteractionEvent, onDrag);
  // Rotating the camera to the other side of the plane flips the cutaway.
  vtkNew<vtkCallbackCommand> onCamera;
  onCamera->SetClientData(this);
  onCamera->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<View*>(self)->updateSlice();
  });
  style->AddObserver(vtkCommand::EndInteractionEvent, onCamera);
  sliderRep_->SetMinimumValue(o_.firstFrame);
  sliderRep_->SetMaximumValue(std::max(o_.lastFrame, o_.firstFrame + 1));
  sliderRep_->SetTitleText("frame");
  sliderRep_->GetPoint1Coordinate()->SetCoordinateSystemToNormalizedDisplay();
  sliderRep_->GetPoint1Coordinate()->SetValue(0.3, 0.06);
  sliderRep_->GetPoint2Coordinate()->SetCoordinateSystemToNormalizedDisplay();
  sliderRep_->GetPoint2Coordinate()->SetValue(0.9, 0.06);
  sliderRep_->SetLabelFormat("%.0f");
  slider_->SetInteractor(interactor_);
  slider_->SetRepresentation(sliderRep_);
  slider_->SetAnimationModeToJump();
  vtkNew<vtkCallbackCommand> onSlider;
  onSlider->SetClientData(this);
  onSlider->SetCallback([](vtkObject* caller, unsigned long, void* self, void*) {
    auto* w = static_cast<vtkSliderWidget*>(caller);
    const int f =
        int(std::lround(static_cast<vtkSliderRepresentation*>(w->GetRepresentation())->GetValue()));
    static_cast<View*>(self)->goTo(f);
  });
  slider_->AddObserver(vtkCommand::EndInteractionEvent, onSlider);
  interactor_->Initialize();
  plane_->On();
  if (o_.lastFrame > o_.firstFrame) slider_->On();
  showFrame();  // frame_ is the first frame, fetched above
  renderer_->ResetCamera();
  // A three-quarter view, so that the slice plane and the surface both show.
  renderer_->GetActiveCamera()->Azimuth(35);
  renderer_->GetActiveCamera()->Elevation(20);
  renderer_->ResetCameraClippingRange();
  updateSlice();  // the cutaway depends on where the camera is
  window_->Render();
  for (const std::string& k : o_.keys) {
    interactor_->SetKeySym(k.c_str());
    interactor_->SetKeyCode(k.size() == 1 ? k[0] : '\0');
    interactor_->InvokeEvent(vtkCommand::KeyPressEvent);
    interactor_->InvokeEvent(vtkCommand::CharEvent);
    window_->Render();
  }
  if (!o_.exitAfterKeys) interactor_->Start();
  plane_->Off();
  slider_->Off();
  if (!failed_.empty()) throw IoError(failed_);
}

}  // namespace

void runView(const std::function<ViewFrame(int)>& frameAt, const ViewOptions& options) {
  requireDisplay("view");
  View view(frameAt, options);
  view.run();
}

}  // namespace clay::viewer
