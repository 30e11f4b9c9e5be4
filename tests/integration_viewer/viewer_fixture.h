#pragma once
// What the viewer's tests share: the viewer process (ViewerEnv), a fixed test camera and its
// pinhole projection (computed independently of VTK), PNG decoding with VTK's reader, colour
// distances and the pose messages.
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <array>
#include <cmath>
#include <numbers>

#include "../integration_modules/module_fixture.h"

namespace vtloc::test::viewer {

inline constexpr const char* kRpc = "/vtloc-viewer/rpc";

// The test's camera and colours, given on the command line (independent of viewer.ini).
inline const vg::Vector3 kEye(0.90, 0.0, 0.60), kTarget(0.30, 0.0, 0.05), kUp(0, 0, 1);
inline constexpr double kFovDeg = 45.0;
inline constexpr int kWidth = 320, kHeight = 240;

/// The viewer on the test camera. `decorated` false: the camera fixed, no table and no axes (the
/// pictures the first tests were written for); true: the defaults, camera mode auto.
inline std::vector<std::string> viewer_args(const std::filesystem::path& out, bool decorated) {
  std::vector<std::string> plain = {"--camera::mode", "fixed",         "--table::show",
                                    "false",          "--style::axes", "false"};
  std::vector<std::string> args = {"vtloc-viewer",
                                   "--output_dir",
                                   out.string(),
                                   "--camera::eye",
                                   "(0.90 0.0 0.60)",
                                   "--camera::target",
                                   "(0.30 0.0 0.05)",
                                   "--camera::up",
                                   "(0 0 1)",
                                   "--camera::fov_deg",
                                   "45",
                                   "--camera::width",
                                   "320",
                                   "--camera::height",
                                   "240",
                                   "--style::background",
                                   "(1 1 1)",
                                   "--style::estimate_color",
                                   "(0.9 0.5 0.1)",
                                   "--style::truth_color",
                                   "(0.1 0.7 0.2)",
                                   "--style::truth_opacity",
                                   "0.5",
                                   "--style::cloud_color",
                                   "(0.1 0.2 0.9)",
                                   "--style::point_size",
                                   "4",
                                   "--style::contact_color",
                                   "(0.9 0.1 0.1)",
                                   "--style::contact_radius",
                                   "0.012"};
  if (!decorated) args.insert(args.end(), plain.begin(), plain.end());
  return args;
}

/// Pixel (column from the left, row from the bottom, as VTK's image data) of a root-frame point
/// through a pinhole camera with vertical view angle kFovDeg.
inline std::array<int, 2> project(const vg::Vector3& p) {
  const vg::Vector3 f = (kTarget - kEye).normalized();
  const vg::Vector3 r = f.cross(kUp).normalized();
  const vg::Vector3 u = r.cross(f);
  const vg::Vector3 d = p - kEye;
  const double t = std::tan(kFovDeg * std::numbers::pi / 360.0);
  const double aspect = static_cast<double>(kWidth) / kHeight;
  const double nx = d.dot(r) / (d.dot(f) * t * aspect), ny = d.dot(u) / (d.dot(f) * t);
  return {static_cast<int>(std::floor((nx + 1) / 2 * kWidth)),
          static_cast<int>(std::floor((ny + 1) / 2 * kHeight))};
}

struct Image {
  int width = 0, height = 0, components = 0;
  std::vector<std::array<int, 3>> rgb;  // row-major from the bottom row
  std::array<int, 3> at(std::array<int, 2> px) const {
    EXPECT_TRUE(px[0] >= 0 && px[0] < width && px[1] >= 0 && px[1] < height)
        << px[0] << "," << px[1];
    if (!(px[0] >= 0 && px[0] < width && px[1] >= 0 && px[1] < height)) return {-1, -1, -1};
    return rgb[static_cast<std::size_t>(px[1] * width + px[0])];
  }
};

inline std::optional<Image> read_png(const std::filesystem::path& path) {
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str())) return std::nullopt;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  Image im;
  int dims[3];
  data->GetDimensions(dims);
  im.width = dims[0];
  im.height = dims[1];
  im.components = data->GetNumberOfScalarComponents();
  for (int j = 0; j < im.height; ++j)
    for (int i = 0; i < im.width; ++i) {
      std::array<int, 3> c{};
      for (int k = 0; k < 3 && k < im.components; ++k)
        c[static_cast<std::size_t>(k)] =
            static_cast<int>(data->GetScalarComponentAsDouble(i, j, 0, k));
      im.rgb.push_back(c);
    }
  return im;
}

inline int distance(const std::array<int, 3>& a, const std::array<int, 3>& b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

inline std::string str(const std::array<int, 3>& c) {
  return std::to_string(c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(c[2]);
}

inline vp::Bottle estimate_bottle(const vg::Pose& p) {
  vp::Bottle b;
  const vg::Vector3 e = p.euler_zyx();
  for (double v : {p.position.x(), p.position.y(), p.position.z(), p.orientation.x(),
                   p.orientation.y(), p.orientation.z(), p.orientation.w(), e[0], e[1], e[2]})
    b.addFloat64(v);
  b.addInt64(30);
  return b;
}

inline vp::Bottle truth_bottle(const vg::Pose& p) {
  vp::Bottle b;
  for (double v : {p.position.x(), p.position.y(), p.position.z(), p.orientation.x(),
                   p.orientation.y(), p.orientation.z(), p.orientation.w()})
    b.addFloat64(v);
  return b;
}

inline bool is_fail(const vp::Bottle& r) {
  return r.get(0).asString() == "fail" && r.get(1).isString() && !r.get(1).asString().empty();
}

class ViewerEnv : public ModuleEnv {
 protected:
  /// Starts the viewer; stopped with SIGTERM (not SIGKILL) at the end so that its private Xvfb
  /// is stopped too, even when a test fails half-way.
  void start_viewer(std::vector<std::string> extra = {}, bool decorated = false) {
    auto args = viewer_args(home_ / "out", decorated);
    args.insert(args.end(), extra.begin(), extra.end());
    start_viewer_with(args);
  }
  /// The viewer with exactly these arguments (its output directory: home_/out).
  void start_viewer_with(std::vector<std::string> args) {
    out_ = home_ / "out";
    // Under LeakSanitizer the GL driver that Mesa dlopens and dlcloses leaves 112 bytes that
    // cannot be attributed (their frames are in an unloaded module, so no suppression can name
    // them): leak checking is off for the viewer's process only; ASan and UBSan stay on.
    std::map<std::string, std::string> env;
    if (const char* asan = std::getenv("ASAN_OPTIONS"))
      env["ASAN_OPTIONS"] = std::string(asan) + ":detect_leaks=0";
    viewer_ = start(args, env);
    ASSERT_TRUE(wait_registered(kRpc));
    rpc_ = rpc_client(kRpc);
  }
  void TearDown() override {
    if (viewer_) {
      viewer_->signal(SIGTERM);
      viewer_->wait(10000);
    }
    viewer_.reset();
    rpc_.reset();
    ModuleEnv::TearDown();
  }
  void quit() {
    EXPECT_EQ(call(*rpc_, "quit").toString(), "[bye]");
    EXPECT_EQ(viewer_->wait(10000), 0);
    EXPECT_TRUE(wait_unregistered(kRpc));
  }
  std::unique_ptr<vp::Port> sender(const std::string& name, const std::string& to) {
    auto p = std::make_unique<vp::Port>();
    p->open("/test/" + name, port_options());
    EXPECT_TRUE(connect("/test/" + name, to));
    return p;
  }

  std::filesystem::path out_;
  std::unique_ptr<ChildProcess> viewer_;
  std::unique_ptr<vp::RpcClient> rpc_;
};

inline const vg::Pose kEstimate =
    vg::Pose::from_euler_zyx(vg::Vector3(0.30, -0.17, 0.03), 0.3, 0.0, 0.0);
inline const vg::Pose kTruth =
    vg::Pose::from_euler_zyx(vg::Vector3(0.30, 0.17, 0.03), -0.4, 0.0, 0.0);
inline const vg::Vector3 kCloudCentre(0.30, 0.0, 0.25);
inline const vg::Vector3 kContact(0.45, 0.0, -0.02);

/// A 4 cm square of points (1 mm apart) around kCloudCentre, facing the camera roughly.
inline std::vector<vg::Vector3> cloud_patch() {
  std::vector<vg::Vector3> pts;
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j)
      pts.push_back(kCloudCentre + vg::Vector3(0, 0.001 * i, 0.001 * j));
  return pts;
}

}  // namespace vtloc::test::viewer
