// vtloc-gtruth: ground-truth object pose from a camera image of the ArUco grid board glued on
// the object (or, with --render, a synthetic image of the board at a given pose).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../common/cli_flags.h"
#include "../common/cli_main.h"
#include "../common/cli_numbers.h"
#include "vtloc/groundtruth/board.h"
#include "vtloc/groundtruth/synthetic.h"

namespace vg = vtloc::geometry;
namespace gt = vtloc::groundtruth;

namespace {

constexpr const char* kHelp =
    R"(vtloc-gtruth: ground-truth object pose from an ArUco grid board seen by a calibrated camera.

usage: vtloc-gtruth --image FILE --camera fx,fy,cx,cy [options]      estimate the pose
       vtloc-gtruth --render OUT.png --pose x,y,z,phi,theta,psi --camera fx,fy,cx,cy [options]
                                                                     write a synthetic image
       vtloc-gtruth --print-board OUT.png [--dpi N] [--board ...]       write the board to print

  --image FILE        camera image (PNG, JPEG, ...; read as grey), no lens distortion
  --camera fx,fy,cx,cy
                      pinhole intrinsics in pixels (pixel centres at integer coordinates)
  --camera-pose x,y,z,phi,theta,psi
                      camera frame (x right, y down, z forward) in the root frame
                      (m, rad; R = Rz(phi) Ry(theta) Rx(psi)); default identity
  --board MXxMY:SIDE:GAP[:DICT]
                      grid board layout (m); default 6x4:0.027:0.005:DICT_4X4_250
  --object-size w,d,h box size (m): the object pose is the board pose shifted to the box
                      centre by (w/2, d/2, -h/2) in the board frame; without it the board
                      pose itself is printed
  --min-markers N     fewer board markers detected -> no estimate (default 1)
  --json              print the result as one JSON object
  --render OUT.png    write a synthetic image instead of estimating
  --pose x,y,z,phi,theta,psi
                      with --render: the object pose (the board pose without --object-size)
                      in the root frame
  --image-size WxH    with --render: image size (default 640x480)
  --noise SIGMA       with --render: Gaussian pixel noise, grey levels (default 0)
  --seed S            with --render: noise seed (default 1)
  --print-board OUT.png
                      write the board (OpenCV's GridBoard::draw) at --dpi dots per inch
                      (default 300), with a white margin of half a marker: printed at that
                      resolution its markers have the --board side (check with a ruler)
  --dpi N             with --print-board: resolution (default 300)
  --help              this text

Board frame: origin at the outer corner of the bottom-left marker as printed, x along a row,
y up along a column, z out of the board. Exit status: 0 pose found (or image written),
1 no board in the image, 2 bad input.
)";

struct Args {
  std::string image, render, print_board;
  double dpi = 300.0;
  std::optional<std::vector<double>> camera;
  std::vector<double> camera_pose = {0, 0, 0, 0, 0, 0};
  std::optional<std::vector<double>> pose;
  std::optional<vg::Vector3> object_size;
  gt::BoardSpec board;
  int min_markers = 1;
  int width = 640, height = 480;
  double noise = 0.0;
  unsigned long long seed = 1;
  bool json = false;
};

using vtloc::cli::parse_double;
using vtloc::cli::parse_integer;
using vtloc::cli::parse_list;

Args parse(int argc, char** argv) {
  Args a;
  const std::vector<std::string> valued = {
      "--image",       "--camera", "--camera-pose", "--board", "--object-size",
      "--min-markers", "--render", "--print-board", "--dpi",   "--pose",
      "--image-size",  "--noise",  "--seed"};
  for (int i = 1; i < argc; ++i) {
    const auto [flag, value] = vtloc::cli::next_flag(argc, argv, i, valued);
    if (flag == "--image") {
      a.image = value;
    } else if (flag == "--camera") {
      a.camera = parse_list(flag, value, 4);
    } else if (flag == "--camera-pose") {
      a.camera_pose = parse_list(flag, value, 6);
    } else if (flag == "--board") {
      a.board = gt::parse_board_spec(value);
    } else if (flag == "--object-size") {
      const auto v = parse_list(flag, value, 3);
      a.object_size = vg::Vector3(v[0], v[1], v[2]);
      if ((a.object_size->array() <= 0.0).any()) {
        throw std::invalid_argument("--object-size: w, d, h must be > 0");
      }
    } else if (flag == "--min-markers") {
      a.min_markers = static_cast<int>(parse_integer(flag, value, 1, 100000));
    } else if (flag == "--render") {
      a.render = value;
    } else if (flag == "--print-board") {
      a.print_board = value;
    } else if (flag == "--dpi") {
      a.dpi = parse_double(flag, value);
      if (a.dpi <= 0) throw std::invalid_argument("--dpi must be > 0");
    } else if (flag == "--pose") {
      a.pose = parse_list(flag, value, 6);
    } else if (flag == "--image-size") {
      const auto x = value.find_first_of("xX");
      if (x == std::string::npos) {
        throw std::invalid_argument("--image-size: expected WxH, got '" + value + "'");
      }
      a.width = static_cast<int>(parse_integer(flag, value.substr(0, x), 1, 20000));
      a.height = static_cast<int>(parse_integer(flag, value.substr(x + 1), 1, 20000));
    } else if (flag == "--noise") {
      a.noise = parse_double(flag, value);
      if (a.noise < 0) throw std::invalid_argument("--noise must be >= 0");
    } else if (flag == "--seed") {
      a.seed = static_cast<unsigned long long>(parse_integer(flag, value, 0, 9000000000000000LL));
    } else if (flag == "--json") {
      a.json = true;
    } else {
      throw std::invalid_argument("unknown argument '" + flag + "' (see --help)");
    }
  }
  const int modes = !a.image.empty() + !a.render.empty() + !a.print_board.empty();
  if (modes != 1) {
    throw std::invalid_argument(
        "give exactly one of --image FILE, --render OUT.png and --print-board OUT.png");
  }
  if (!a.print_board.empty()) return a;
  if (!a.camera) throw std::invalid_argument("--camera fx,fy,cx,cy is required");
  if (!a.render.empty() && !a.pose) throw std::invalid_argument("--render needs --pose");
  if (a.render.empty() && a.pose) throw std::invalid_argument("--pose is only for --render");
  return a;
}

vg::Pose pose_of(const std::vector<double>& v) {
  return vg::Pose::from_euler_zyx(vg::Vector3(v[0], v[1], v[2]), v[3], v[4], v[5]);
}

// The quaternion with w >= 0 (q and -q are the same rotation).
Eigen::Quaterniond canonical(const Eigen::Quaterniond& q) {
  return q.w() < 0.0 ? Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z()) : q;
}

nlohmann::json pose_json(const vg::Pose& p) {
  const Eigen::Quaterniond q = canonical(p.orientation);
  const vg::Vector3 e = p.euler_zyx();
  return {{"position", {p.position.x(), p.position.y(), p.position.z()}},
          {"quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}},
          {"euler_zyx", {e[0], e[1], e[2]}}};
}

int run(const Args& a) {
  if (!a.print_board.empty()) {
    const gt::GrayImage print = gt::board_printout(a.board, a.dpi / 0.0254);
    gt::write_image(a.print_board, print);
    std::cout << "written       " << a.print_board << " (" << print.width << "x" << print.height
              << " at " << a.dpi << " dpi: markers " << a.board.marker_side * 1e3
              << " mm when printed at " << a.dpi << " dpi)\n";
    return 0;
  }
  gt::CameraModel camera;
  camera.fx = (*a.camera)[0];
  camera.fy = (*a.camera)[1];
  camera.cx = (*a.camera)[2];
  camera.cy = (*a.camera)[3];
  camera.pose = pose_of(a.camera_pose);

  if (!a.render.empty()) {
    camera.width = a.width;
    camera.height = a.height;
    const vg::Pose given = pose_of(*a.pose);
    const vg::Pose board = a.object_size ? gt::board_pose(given, *a.object_size) : given;
    gt::RenderOptions options;
    options.noise_sigma = a.noise;
    options.seed = a.seed;
    gt::write_image(a.render, gt::render_board(a.board, camera, board, options));
    if (a.json) {
      nlohmann::json j = pose_json(a.object_size ? given : board);
      j["board"] = pose_json(board);
      j["written"] = a.render;
      std::cout << j.dump() << "\n";
    } else {
      std::cout << "written       " << a.render << " (" << a.width << "x" << a.height << ")\n";
    }
    return 0;
  }

  const gt::GrayImage image = gt::read_gray_image(a.image);
  camera.width = image.width;
  camera.height = image.height;
  gt::EstimateOptions options;
  options.min_markers = a.min_markers;
  const auto estimate = gt::estimate_board_pose(image.view(), a.board, camera, options);
  if (!estimate) {
    if (a.json) std::cout << nlohmann::json{{"found", false}}.dump() << "\n";
    std::cerr << "vtloc-gtruth: no board found in '" << a.image << "' (fewer than " << a.min_markers
              << " of its " << a.board.marker_count() << " markers detected)\n";
    return 1;
  }
  const vg::Pose object = a.object_size ? gt::object_pose(estimate->board_in_root, *a.object_size)
                                        : estimate->board_in_root;
  if (a.json) {
    nlohmann::json j = pose_json(object);
    j["found"] = true;
    j["markers"] = estimate->markers;
    j["marker_ids"] = estimate->marker_ids;
    j["reprojection_error_px"] = estimate->reprojection_error_px;
    j["board"] = pose_json(estimate->board_in_root);
    j["board_in_camera"] = pose_json(estimate->board_in_camera);
    std::cout << j.dump() << "\n";
  } else {
    const Eigen::Quaterniond q = canonical(object.orientation);
    std::cout << (a.object_size ? "object pose" : "board pose") << '\n'
              << "position      " << object.position.transpose() << " m\n"
              << "quaternion    " << q.x() << ' ' << q.y() << ' ' << q.z() << ' ' << q.w()
              << " (xyzw)\n"
              << "euler_zyx     " << object.euler_zyx().transpose() << " rad\n"
              << "markers       " << estimate->markers << " of " << a.board.marker_count() << '\n'
              << "reprojection  " << estimate->reprojection_error_px << " px (RMS)\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return vtloc::cli::tool_main("vtloc-gtruth", kHelp, argc, argv,
                               [&] { return run(parse(argc, argv)); });
}
