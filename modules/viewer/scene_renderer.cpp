#include "scene_renderer.h"

#include <unistd.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkErrorCode.h>
#include <vtkGlyph3D.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <stdexcept>
#include <system_error>

#include "png_file.h"
#include "scene_decorations.h"

namespace vtloc::viewer {

namespace {

void set_matrix(vtkActor* actor, const geometry::Pose& pose) {
  const Eigen::Matrix3d r = pose.orientation.toRotationMatrix();
  vtkNew<vtkMatrix4x4> m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m->SetElement(i, j, r(i, j));
    m->SetElement(i, 3, pose.position[i]);
  }
  actor->SetUserMatrix(m);
}

void set_points(vtkPolyData* data, const std::vector<geometry::Vector3>& points, bool verts) {
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble();
  p->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
    p->SetPoint(static_cast<vtkIdType>(i), points[i].data());
  data->Initialize();
  data->SetPoints(p);
  if (verts) {
    vtkNew<vtkCellArray> cells;
    for (vtkIdType i = 0; i < static_cast<vtkIdType>(points.size()); ++i)
      cells->InsertNextCell(1, &i);
    data->SetVerts(cells);
  }
  data->Modified();
}

void set_color(vtkProperty* p, const geometry::Vector3& c) { p->SetColor(c.x(), c.y(), c.z()); }

}  // namespace

class SceneRenderer::Vtk {
 public:
  Vtk(const geometry::TriangleMesh& mesh, const ViewerSettings& settings)
      : decorations_(renderer_, settings) {
    const CameraSettings& cam = settings.camera;
    const StyleSettings& style = settings.style;
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    for (const auto& v : mesh.vertices) points->InsertNextPoint(v.data());
    vtkNew<vtkCellArray> triangles;
    for (const auto& f : mesh.faces) {
      const vtkIdType ids[3] = {f[0], f[1], f[2]};
      triangles->InsertNextCell(3, ids);
    }
    mesh_->SetPoints(points);
    mesh_->SetPolys(triangles);
    mesh_mapper_->SetInputData(mesh_);

    estimate_->SetMapper(mesh_mapper_);
    set_color(estimate_->GetProperty(), style.estimate_color);
    estimate_->GetProperty()->SetAmbient(0.25);
    estimate_->GetProperty()->SetDiffuse(0.75);
    truth_->SetMapper(mesh_mapper_);
    set_color(truth_->GetProperty(), style.truth_color);
    truth_->GetProperty()->SetOpacity(style.truth_opacity);
    truth_->GetProperty()->SetAmbient(0.3);
    truth_->GetProperty()->SetDiffuse(0.7);
    if (style.truth_edges) {
      truth_->GetProperty()->EdgeVisibilityOn();
      truth_->GetProperty()->SetEdgeColor(0.6 * style.truth_color.x(), 0.6 * style.truth_color.y(),
                                          0.6 * style.truth_color.z());
      truth_->GetProperty()->SetLineWidth(2.0);
    }

    tracker_->SetMapper(mesh_mapper_);
    set_color(tracker_->GetProperty(), style.tracker_color);
    tracker_->GetProperty()->SetRepresentationToWireframe();
    tracker_->GetProperty()->LightingOff();
    tracker_->GetProperty()->SetLineWidth(2.0);

    cloud_mapper_->SetInputData(cloud_);
    cloud_actor_->SetMapper(cloud_mapper_);
    set_color(cloud_actor_->GetProperty(), style.cloud_color);
    cloud_actor_->GetProperty()->SetPointSize(static_cast<float>(style.point_size));
    cloud_actor_->GetProperty()->LightingOff();

    sphere_->SetRadius(style.contact_radius);
    sphere_->SetThetaResolution(16);
    sphere_->SetPhiResolution(12);
    glyphs_->SetSourceConnection(sphere_->GetOutputPort());
    glyphs_->SetInputData(contacts_);
    glyphs_->ScalingOff();
    glyphs_->OrientOff();
    contacts_mapper_->SetInputConnection(glyphs_->GetOutputPort());
    contacts_actor_->SetMapper(contacts_mapper_);
    set_color(contacts_actor_->GetProperty(), style.contact_color);

    tip_sphere_->SetRadius(style.fingertip_radius);
    tip_sphere_->SetThetaResolution(16);
    tip_sphere_->SetPhiResolution(12);
    tip_glyphs_->SetSourceConnection(tip_sphere_->GetOutputPort());
    tip_glyphs_->SetInputData(fingertips_);
    tip_glyphs_->ScalingOff();
    tip_glyphs_->OrientOff();
    tips_mapper_->SetInputConnection(tip_glyphs_->GetOutputPort());
    tips_actor_->SetMapper(tips_mapper_);
    set_color(tips_actor_->GetProperty(), style.hand_color);
    fingers_mapper_->SetInputData(fingers_);
    fingers_actor_->SetMapper(fingers_mapper_);
    set_color(fingers_actor_->GetProperty(), style.hand_color);
    fingers_actor_->GetProperty()->SetLineWidth(2.0);
    fingers_actor_->GetProperty()->LightingOff();

    // Legend, top left: one line per kind drawn, in its colour.
    const geometry::Vector3* colors[kLegend] = {&style.estimate_color, &style.truth_color,
                                                &style.tracker_color,  &style.cloud_color,
                                                &style.contact_color,  &style.hand_color};
    const char* labels[kLegend] = {"estimate", "ground truth", "tracker",
                                   "cloud",    "contacts",     "fingertips"};
    for (int i = 0; i < kLegend; ++i) {
      legend_[i]->SetInput(labels[i]);
      vtkTextProperty* t = legend_[i]->GetTextProperty();
      t->SetFontSize(14);
      t->SetColor(colors[i]->x(), colors[i]->y(), colors[i]->z());
      t->BoldOn();
      legend_[i]->SetVisibility(0);
      renderer_->AddActor2D(legend_[i]);
    }
    legend_on_ = style.legend;
    height_ = cam.height;

    renderer_->SetBackground(style.background.x(), style.background.y(), style.background.z());
    renderer_->AddActor(estimate_);
    renderer_->AddActor(cloud_actor_);
    renderer_->AddActor(contacts_actor_);
    renderer_->AddActor(tracker_);
    renderer_->AddActor(tips_actor_);
    renderer_->AddActor(fingers_actor_);
    renderer_->AddActor(truth_);  // translucent: VTK draws it after the opaque actors
    vtkCamera* c = renderer_->GetActiveCamera();
    c->SetViewUp(cam.up.data());
    c->SetViewAngle(cam.fov_deg);
    window_->SetOffScreenRendering(1);
    window_->SetMultiSamples(0);
    window_->SetSize(cam.width, cam.height);
    window_->AddRenderer(renderer_);
  }

  void render(const Scene& scene, const CameraPose& camera, const std::filesystem::path& png) {
    vtkCamera* c = renderer_->GetActiveCamera();
    c->SetPosition(camera.eye.data());
    c->SetFocalPoint(camera.target.data());
    decorations_.update(scene.info, (camera.target - camera.eye).norm());
    estimate_->SetVisibility(scene.estimate.has_value());
    if (scene.estimate) set_matrix(estimate_, *scene.estimate);
    truth_->SetVisibility(scene.truth.has_value());
    if (scene.truth) set_matrix(truth_, *scene.truth);
    tracker_->SetVisibility(scene.tracker.has_value());
    if (scene.tracker) set_matrix(tracker_, *scene.tracker);
    std::vector<geometry::Vector3> tips, finger_lines;
    if (scene.hand) {
      tips.assign(scene.hand->fingertips.begin(), scene.hand->fingertips.end());
      finger_lines.push_back(scene.hand->wrist);
      finger_lines.insert(finger_lines.end(), tips.begin(), tips.end());
    }
    set_points(fingertips_, tips, false);
    tips_actor_->SetVisibility(!tips.empty());
    set_points(fingers_, finger_lines, false);
    vtkNew<vtkCellArray> lines;
    for (vtkIdType i = 1; i < static_cast<vtkIdType>(finger_lines.size()); ++i) {
      const vtkIdType ids[2] = {0, i};
      lines->InsertNextCell(2, ids);
    }
    fingers_->SetLines(lines);
    fingers_actor_->SetVisibility(!tips.empty());
    set_points(cloud_, scene.cloud, true);
    cloud_actor_->SetVisibility(!scene.cloud.empty());
    set_points(contacts_, scene.contacts, false);
    contacts_actor_->SetVisibility(!scene.contacts.empty());
    const bool shown[kLegend] = {scene.estimate.has_value(), scene.truth.has_value(),
                                 scene.tracker.has_value(),  !scene.cloud.empty(),
                                 !scene.contacts.empty(),    !tips.empty()};
    int line = 0;
    for (int i = 0; i < kLegend; ++i) {
      legend_[i]->SetVisibility(legend_on_ && shown[i]);
      if (legend_on_ && shown[i]) legend_[i]->SetDisplayPosition(8, height_ - 22 - 18 * line++);
    }
    renderer_->ResetCameraClippingRange();  // near/far planes around what is visible
    window_->Render();

    vtkNew<vtkWindowToImageFilter> image;
    image->SetInput(window_);
    image->ReadFrontBufferOff();
    image->Update();
    write_png(image->GetOutput(), png);
  }

 private:
  static constexpr int kLegend = 6;
  vtkNew<vtkRenderer> renderer_;  // first: the decorations add their actors to it
  vtkNew<vtkRenderWindow> window_;
  SceneDecorations decorations_;
  vtkNew<vtkPolyData> mesh_;
  vtkNew<vtkPolyDataMapper> mesh_mapper_;
  vtkNew<vtkActor> estimate_, truth_, tracker_;
  vtkNew<vtkPolyData> cloud_;
  vtkNew<vtkPolyDataMapper> cloud_mapper_;
  vtkNew<vtkActor> cloud_actor_;
  vtkNew<vtkPolyData> contacts_;
  vtkNew<vtkSphereSource> sphere_;
  vtkNew<vtkGlyph3D> glyphs_;
  vtkNew<vtkPolyDataMapper> contacts_mapper_;
  vtkNew<vtkActor> contacts_actor_;
  vtkNew<vtkPolyData> fingertips_;
  vtkNew<vtkSphereSource> tip_sphere_;
  vtkNew<vtkGlyph3D> tip_glyphs_;
  vtkNew<vtkPolyDataMapper> tips_mapper_;
  vtkNew<vtkActor> tips_actor_;
  vtkNew<vtkPolyData> fingers_;
  vtkNew<vtkPolyDataMapper> fingers_mapper_;
  vtkNew<vtkActor> fingers_actor_;
  vtkNew<vtkTextActor> legend_[kLegend];
  bool legend_on_ = true;
  int height_ = 0;
};

SceneRenderer::SceneRenderer(geometry::TriangleMesh mesh, ViewerSettings settings)
    : mesh_(std::move(mesh)),
      settings_(std::move(settings)),
      model_box_(bounding_box_corners(mesh_.vertices)),
      follower_(settings_.camera.follow_time),
      worker_([this] { run(); }) {}

SceneRenderer::~SceneRenderer() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
}

CameraPose SceneRenderer::place_camera(const Scene& scene) {
  const CameraSettings& cam = settings_.camera;
  if (!cam.auto_frame) return fixed_camera(cam);
  const double axes = settings_.style.axes && cam.frame_axes ? settings_.style.axes_length : 0.0;
  const auto goal = frame_points(framing_points(scene, model_box_, axes), cam);
  const auto now = std::chrono::steady_clock::now();
  const double dt = last_render_ ? std::chrono::duration<double>(now - *last_render_).count() : 0.0;
  last_render_ = now;
  return follower_.update(goal ? *goal : fixed_camera(cam), dt);
}

CameraPose SceneRenderer::render(const Scene& scene, const std::filesystem::path& png) {
  Job job{scene, png, {}};
  std::future<CameraPose> done = job.done.get_future();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) throw std::runtime_error("the renderer is stopping");
    jobs_.push_back(&job);
  }
  wake_.notify_all();
  return done.get();  // rethrows the worker's exception
}

void SceneRenderer::run() {
  std::unique_ptr<Vtk> vtk;
  for (;;) {
    Job* job = nullptr;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
      if (jobs_.empty()) break;  // stopping with nothing left to do
      job = jobs_.front();
      jobs_.pop_front();
    }
    try {
      if (!vtk) vtk = std::make_unique<Vtk>(mesh_, settings_);
      const CameraPose camera = place_camera(job->scene);
      vtk->render(job->scene, camera, job->png);
      job->done.set_value(camera);
    } catch (...) {
      job->done.set_exception(std::current_exception());
    }
  }
}

}  // namespace vtloc::viewer
