// SPDX-License-Identifier: Apache-2.0
#include "viewer/interactive_view.h"

#include <fmt/format.h>
#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkImplicitPlaneRepresentation.h>
#include <vtkImplicitPlaneWidget2.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLineSource.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPlane.h>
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
#include <vtkWidgetEventTranslator.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>

#include "core/colour.h"
#include "core/error.h"
#include "core/stopwatch.h"
#include "io/frame_pattern.h"
#include "render/image_plugin.h"
#include "vdb/slice_raster.h"
#include "viewer/slice_props.h"
#include "viewer/surface_actors.h"

namespace clay::viewer {

namespace {

// How often the watch is polled.
constexpr unsigned long kWatchMilliseconds = 20;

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
  void onTimer(vtkObject*, unsigned long, void* timerId);
  void pollWatch();   // asks the watch, shows what it brings
  void drawn();       // the window has drawn a frame
  void setUpTexts();  // the status line, the keys' help, the error box
  std::size_t triangleCount() const;
  void updatePrimitives();
  void screenshot();
  void status();

  std::function<ViewFrame(int)> frameAt_;
  ViewOptions o_;
  ViewFrame frame_;
  int current_ = 1, shots_ = 0;
  std::string failed_;   // the last screenshot error, reported when the view closes
  std::string updated_;  // the last watch update's summary, until the window draws it
  int watchResults_ = 0;
  int watchTimer_ = 0;
  std::chrono::steady_clock::time_point renderStart_;  // of the last watch result's render
  std::exception_ptr failure_;                         // what the watch threw
  bool showPrimitives_ = false, showFlesh_ = true, showSlice_ = true, cutaway_ = true;
  vtkNew<vtkPlane> clip_;  // the cutaway: the surface's half nearer the camera is removed
  vtkNew<vtkRenderer> renderer_;
  vtkNew<vtkRenderWindow> window_;
  vtkNew<vtkRenderWindowInteractor> interactor_;
  SurfaceActors surface_;
  std::vector<vtkSmartPointer<vtkProp3D>> sliceProps_, primitiveProps_;
  vtkNew<vtkImplicitPlaneRepresentation> planeRep_;
  vtkNew<vtkImplicitPlaneWidget2> plane_;
  vtkNew<vtkSliderRepresentation2D> sliderRep_;
  vtkNew<vtkSliderWidget> slider_;
  vtkNew<vtkTextActor> status_, help_, error_;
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
          triangleCount(), showPrimitives_ ? "on" : "off", showFlesh_ ? "on" : "off",
          showSlice_ ? "on" : "off")
          .c_str());
}

void View::loadFrame(int f) {
  current_ = std::clamp(f, o_.firstFrame, o_.lastFrame);
  frame_ = frameAt_(current_);
  showFrame();
}

std::size_t View::triangleCount() const {
  std::size_t n = 0;
  for (const auto& piece : frame_.pieces) n += piece->triangles.size();
  return n;
}

void View::showFrame() {
  surface_.show(frame_.pieces, frame_.grids.meta.components, clip_, renderer_);
  surface_.setFleshVisible(showFlesh_);
  updatePrimitives();
  updateSlice();
  slider_->GetSliderRepresentation()->SetValue(current_);
  status();
  if (o_.message) o_.message(fmt::format("frame {}: {} triangles", current_, triangleCount()));
}

void View::onTimer(vtkObject*, unsigned long, void* timerId) {
  if (!timerId || *static_cast<int*>(timerId) != watchTimer_) return;
  pollWatch();
  // A one-shot timer armed anew after each poll: VTK's X repeating timer, once a callback
  // has outlasted its period by a second, fell behind and fired once a second.
  watchTimer_ = interactor_->CreateOneShotTimer(kWatchMilliseconds);
}

void View::pollWatch() {
  WatchResult r;
  try {
    r = o_.watch(current_);
  } catch (...) {
    // Not through VTK's C callbacks: the error ends the view and run() rethrows it.
    failure_ = std::current_exception();
    interactor_->TerminateApp();
    return;
  }
  if (!r.frame && r.error.empty()) return;
  ++watchResults_;
  if (r.frame) {
    const auto t0 = std::chrono::steady_clock::now();
    error_->SetVisibility(false);
    frame_ = std::move(*r.frame);
    showFrame();
    updated_ = fmt::format("{}, put on screen in {:.0f} ms",
                           r.summary.empty() ? "updated" : r.summary, 1e3 * secondsSince(t0));
  } else {
    // The last good picture stays; the error shows over it, as the terminal shows it.
    error_->SetInput(r.error.c_str());
    error_->SetVisibility(true);
    updated_ = "error shown";
  }
  renderStart_ = std::chrono::steady_clock::now();
  window_->Render();
  if (o_.screenshotUpdates) key("i");
  if (o_.exitAfterUpdates > 0 && watchResults_ >= o_.exitAfterUpdates) {
    interactor_->TerminateApp();
  }
}

void View::drawn() {
  if (updated_.empty() || !o_.message) return;
  // Wall-clock time, so that a process that saved the script can measure the latency.
  const double now =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  o_.message(fmt::format("{}, drawn in {:.0f} ms; drawn at {:.6f}", updated_,
                         1e3 * secondsSince(renderStart_), now));
  updated_.clear();
}

void View::updatePrimitives() {
  for (const auto& p : primitiveProps_) renderer_->RemoveViewProp(p);
  primitiveProps_.clear();
  if (!showPrimitives_ || !frame_.scene) return;
  const Scene& s = *frame_.scene;
  for (const SceneComponent& c : s.components) {
    if (!showFlesh_ && isFleshComponent(c.name)) continue;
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
    surface_.setFleshVisible(showFlesh_);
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

void View::setUpTexts() {
  status_->GetTextProperty()->SetFontSize(16);
  status_->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  status_->SetDisplayPosition(10, o_.height - 28);
  help_->SetInput(viewKeyHelp().c_str());
  help_->GetTextProperty()->SetFontSize(12);
  help_->GetTextProperty()->SetColor(0.25, 0.25, 0.25);
  help_->SetDisplayPosition(10, 60);
  // A script's error, monospaced so that the caret stands under its column.
  error_->GetTextProperty()->SetFontFamilyToCourier();
  error_->GetTextProperty()->SetFontSize(16);
  error_->GetTextProperty()->SetColor(0.75, 0.05, 0.05);
  error_->GetTextProperty()->SetBackgroundColor(1.0, 1.0, 1.0);
  error_->GetTextProperty()->SetBackgroundOpacity(0.85);
  error_->GetTextProperty()->SetVerticalJustificationToTop();
  error_->SetDisplayPosition(10, o_.height - 44);
  error_->SetVisibility(false);
  renderer_->AddViewProp(status_);
  renderer_->AddViewProp(help_);
  renderer_->AddViewProp(error_);
}

void View::run() {
  renderer_->SetBackground(0.93, 0.93, 0.95);
  window_->AddRenderer(renderer_);
  window_->SetSize(o_.width, o_.height);
  // Multisampling made each frame of a fine surface 3.5 times dearer on a software renderer
  // (Mesa's llvmpipe under Xvfb: 1.4 s against 0.4 s for the Dancer at voxel 0.05).
  window_->SetMultiSamples(0);
  window_->SetWindowName("clay view");
  interactor_->SetRenderWindow(window_);
  vtkNew<ViewStyle> style;
  style->view = this;
  interactor_->SetInteractorStyle(style);
  setUpTexts();
  // The first frame fixes the bounds the plane widget and slices use.
  current_ = o_.firstFrame;
  frame_ = frameAt_(current_);
  for (const auto& piece : frame_.pieces) {
    for (const Vec3& p : piece->points) bounds_.extend(p);
  }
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
  // VTK's widgets turn themselves off on the i key by default, and the plane's moves it on
  // the arrow keys: here i is the screenshot key and the arrows step frames.
  plane_->KeyPressActivationOff();
  plane_->GetEventTranslator()->RemoveTranslation(vtkCommand::KeyPressEvent);
  plane_->GetEventTranslator()->RemoveTranslation(vtkCommand::KeyReleaseEvent);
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
  slider_->KeyPressActivationOff();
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
  window_->AddObserver(vtkCommand::EndEvent, this, &View::drawn);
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
  if (o_.watch) updated_ = fmt::format("frame {} first shown", current_);
  renderStart_ = std::chrono::steady_clock::now();
  window_->Render();
  for (const std::string& k : o_.keys) {
    interactor_->SetKeySym(k.c_str());
    interactor_->SetKeyCode(k.size() == 1 ? k[0] : '\0');
    interactor_->InvokeEvent(vtkCommand::KeyPressEvent);
    interactor_->InvokeEvent(vtkCommand::CharEvent);
    window_->Render();
  }
  if (o_.watch) {
    interactor_->AddObserver(vtkCommand::TimerEvent, this, &View::onTimer);
    watchTimer_ = interactor_->CreateOneShotTimer(kWatchMilliseconds);
  }
  // A watch keeps the window open for its updates, scripted keys or not.
  if (!o_.exitAfterKeys || o_.watch) interactor_->Start();
  plane_->Off();
  slider_->Off();
  if (failure_) std::rethrow_exception(failure_);
  if (!failed_.empty()) throw IoError(failed_);
}

}  // namespace

void runView(const std::function<ViewFrame(int)>& frameAt, const ViewOptions& options) {
  requireDisplay("view");
  View view(frameAt, options);
  view.run();
}

}  // namespace clay::viewer
