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
  Vtk(const geometry::TriangleMesh& mesh, const CameraSettings& cam, const StyleSettings& style) {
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

    // Legend, top left: one line per kind drawn, in its colour.
    const geometry::Vector3* colors[4] = {&style.estimate_color, &style.truth_color,
                                          &style.cloud_color, &style.contact_color};
    const char* labels[4] = {"estimate", "ground truth", "cloud", "contacts"};
    for (int i = 0; i < 4; ++i) {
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
    renderer_->AddActor(truth_);  // translucent: VTK draws it after the opaque actors
    vtkCamera* c = renderer_->GetActiveCamera();
    c->SetPosition(cam.eye.data());
    c->SetFocalPoint(cam.target.data());
    c->SetViewUp(cam.up.data());
    c->SetViewAngle(cam.fov_deg);
    window_->SetOffScreenRendering(1);
    window_->SetMultiSamples(0);
    window_->SetSize(cam.width, cam.height);
    window_->AddRenderer(renderer_);
  }

  void render(const Scene& scene, const std::filesystem::path& png) {
    estimate_->SetVisibility(scene.estimate.has_value());
    if (scene.estimate) set_matrix(estimate_, *scene.estimate);
    truth_->SetVisibility(scene.truth.has_value());
    if (scene.truth) set_matrix(truth_, *scene.truth);
    set_points(cloud_, scene.cloud, true);
    cloud_actor_->SetVisibility(!scene.cloud.empty());
    set_points(contacts_, scene.contacts, false);
    contacts_actor_->SetVisibility(!scene.contacts.empty());
    const bool shown[4] = {scene.estimate.has_value(), scene.truth.has_value(),
                           !scene.cloud.empty(), !scene.contacts.empty()};
    int line = 0;
    for (int i = 0; i < 4; ++i) {
      legend_[i]->SetVisibility(legend_on_ && shown[i]);
      if (legend_on_ && shown[i]) legend_[i]->SetDisplayPosition(8, height_ - 22 - 18 * line++);
    }
    renderer_->ResetCameraClippingRange();  // near/far planes around what is visible
    window_->Render();

    vtkNew<vtkWindowToImageFilter> image;
    image->SetInput(window_);
    image->ReadFrontBufferOff();
    image->Update();
    // Hidden temporary name (not `"." + string`: GCC 12 -O3 reports a false -Wrestrict on it).
    std::string tmp_name(1, '.');
    tmp_name += png.filename().string();
    tmp_name += ".tmp-";
    tmp_name += std::to_string(::getpid());
    const std::filesystem::path tmp = png.parent_path() / tmp_name;
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(tmp.c_str());
    writer->SetInputConnection(image->GetOutputPort());
    writer->Write();
    std::error_code ec;
    if (writer->GetErrorCode() != vtkErrorCode::NoError || !std::filesystem::exists(tmp, ec)) {
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("cannot write " + png.string() + " (" +
                               vtkErrorCode::GetStringFromErrorCode(writer->GetErrorCode()) + ")");
    }
    std::filesystem::rename(tmp, png, ec);
    if (ec) {
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("cannot write " + png.string() + ": " + ec.message());
    }
  }

 private:
  vtkNew<vtkPolyData> mesh_;
  vtkNew<vtkPolyDataMapper> mesh_mapper_;
  vtkNew<vtkActor> estimate_, truth_;
  vtkNew<vtkPolyData> cloud_;
  vtkNew<vtkPolyDataMapper> cloud_mapper_;
  vtkNew<vtkActor> cloud_actor_;
  vtkNew<vtkPolyData> contacts_;
  vtkNew<vtkSphereSource> sphere_;
  vtkNew<vtkGlyph3D> glyphs_;
  vtkNew<vtkPolyDataMapper> contacts_mapper_;
  vtkNew<vtkActor> contacts_actor_;
  vtkNew<vtkTextActor> legend_[4];
  bool legend_on_ = true;
  int height_ = 0;
  vtkNew<vtkRenderer> renderer_;
  vtkNew<vtkRenderWindow> window_;
};

SceneRenderer::SceneRenderer(geometry::TriangleMesh mesh, CameraSettings camera,
                             StyleSettings style)
    : mesh_(std::move(mesh)), camera_(camera), style_(style), worker_([this] { run(); }) {}

SceneRenderer::~SceneRenderer() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void SceneRenderer::render(const Scene& scene, const std::filesystem::path& png) {
  Job job{scene, png, {}};
  std::future<void> done = job.done.get_future();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) throw std::runtime_error("the renderer is stopping");
    jobs_.push_back(&job);
  }
  wake_.notify_all();
  done.get();  // rethrows the worker's exception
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
      if (!vtk) vtk = std::make_unique<Vtk>(mesh_, camera_, style_);
      vtk->render(job->scene, job->png);
      job->done.set_value();
    } catch (...) {
      job->done.set_exception(std::current_exception());
    }
  }
}

}  // namespace vtloc::viewer
