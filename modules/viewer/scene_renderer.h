#pragma once
// The viewer's VTK scene, rendered off-screen to PNG files: the object mesh at the estimate
// (opaque) and at the ground truth (translucent, edges drawn), the cloud as points and the
// contacts as small spheres, seen from the configured camera.
//
// VTK's OpenGL context belongs to one thread, so every VTK object lives in a worker thread owned
// by the renderer; render() hands it a scene and waits for the file. Callers from any thread
// are served one at a time.
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "viewer_settings.h"
#include "vtloc/geometry/pose.h"
#include "vtloc/geometry/triangle_mesh.h"

namespace vtloc::viewer {

struct Scene {
  std::optional<geometry::Pose> estimate;
  std::optional<geometry::Pose> truth;
  std::vector<geometry::Vector3> cloud;
  std::vector<geometry::Vector3> contacts;
};

class SceneRenderer {
 public:
  /// Needs a display (render::OffscreenDisplay) for as long as it exists.
  SceneRenderer(geometry::TriangleMesh mesh, CameraSettings camera, StyleSettings style);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Renders `scene` and writes it to `png` (through a temporary file in the same directory,
  /// renamed at the end, so a reader never sees half a file). Throws std::runtime_error.
  void render(const Scene& scene, const std::filesystem::path& png);

 private:
  struct Job {
    Scene scene;
    std::filesystem::path png;
    std::promise<void> done;
  };
  class Vtk;  // the VTK objects, used only in the worker thread

  void run();

  geometry::TriangleMesh mesh_;
  CameraSettings camera_;
  StyleSettings style_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Job*> jobs_;
  bool stopping_ = false;
  std::thread worker_;
};

}  // namespace vtloc::viewer
