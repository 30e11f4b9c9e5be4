#pragma once
// The viewer's VTK scene, rendered off-screen to PNG files: the object mesh at the estimate
// (opaque), at the ground truth (translucent, edges drawn) and at the tracker's pose (edges
// only), the cloud as points, the contacts and fingertips as small spheres (the fingertips
// joined to the wrist by lines), with the decorations of scene_decorations.h, seen from the
// configured camera or, in auto mode, from one that frames the scene and follows it
// (camera_framing.h).
//
// VTK's OpenGL context belongs to one thread, so every VTK object lives in a worker thread owned
// by the renderer; render() hands it a scene and waits for the file. Callers from any thread
// are served one at a time.
#include <chrono>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "camera_framing.h"
#include "scene.h"
#include "viewer_settings.h"
#include "vtloc/geometry/pose.h"
#include "vtloc/geometry/triangle_mesh.h"

namespace vtloc::viewer {

class SceneRenderer {
 public:
  /// Needs a display (render::OffscreenDisplay) for as long as it exists.
  SceneRenderer(geometry::TriangleMesh mesh, ViewerSettings settings);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Renders `scene` and writes it to `png` (through a temporary file in the same directory,
  /// renamed at the end, so a reader never sees half a file). Returns the camera used. Throws
  /// std::runtime_error.
  CameraPose render(const Scene& scene, const std::filesystem::path& png);

 private:
  struct Job {
    Scene scene;
    std::filesystem::path png;
    std::promise<CameraPose> done;
  };
  class Vtk;  // the VTK objects, used only in the worker thread

  void run();

  /// The camera for `scene` now (render thread only).
  CameraPose place_camera(const Scene& scene);

  geometry::TriangleMesh mesh_;
  ViewerSettings settings_;
  std::vector<geometry::Vector3> model_box_;  // the mesh's bounding box corners
  CameraFollower follower_;
  std::optional<std::chrono::steady_clock::time_point> last_render_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Job*> jobs_;
  bool stopping_ = false;
  std::thread worker_;
};

}  // namespace vtloc::viewer
