#include "exports.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "vtloc/geometry/point_cloud.h"

namespace vtloc::experiment {

namespace {

std::ofstream open(const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
  f.precision(9);
  return f;
}

void pose_columns(std::ofstream& f, const geometry::Pose& p) {
  const geometry::Vector3 e = p.euler_zyx();
  f << p.position.x() << ',' << p.position.y() << ',' << p.position.z() << ',' << e[0] << ','
    << e[1] << ',' << e[2];
}

void vec(std::ofstream& f, const geometry::Vector3& v) {
  f << v.x() << ',' << v.y() << ',' << v.z();
}

}  // namespace

void export_trial(const TrialRecord& trial, const std::string& dir, bool everything) {
  std::filesystem::create_directories(dir);
  {
    const std::string path = dir + "/steps.csv";
    auto f = open(path);
    f << "trial,filter,step,time,phase,x_real,y_real,z_real,phi_real,theta_real,psi_real,"
         "x_est,y_est,z_est,phi_est,theta_est,psi_est,translation_error_mm,rotation_error_deg,"
         "add_s_mm,points,step_ms\n";
    for (const StepRecord& s : trial.steps) {
      f << trial.index << ',' << s.filter << ',' << s.step << ',' << s.time << ',' << s.phase
        << ',';
      pose_columns(f, s.truth);
      f << ',';
      pose_columns(f, s.estimate);
      f << ',' << s.error.translation_mm << ',' << s.error.rotation_deg << ',' << s.error.add_s_mm
        << ',' << s.points << ',' << s.step_ms << '\n';
    }
    if (!f) throw std::runtime_error("cannot write '" + path + "'");
  }
  if (!everything) return;
  for (std::size_t i = 0; i < trial.clouds.size(); ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "/cloud_%03zu.ply", i);
    geometry::PointCloud cloud;
    cloud.points = trial.clouds[i].points;
    geometry::write_ply_cloud(cloud, dir + name, geometry::PlyFormat::ascii);
  }
  {
    const std::string path = dir + "/contacts.csv";
    auto f = open(path);
    f << "time,finger,x,y,z,true_x,true_y,true_z,tip_x,tip_y,tip_z\n";
    for (const sim::Contacts& c : trial.contacts) {
      for (const sim::FingertipContact& t : c.fingertips) {
        f << c.time << ',' << sim::finger_name(t.finger) << ',';
        vec(f, t.point);
        f << ',';
        vec(f, t.true_point);
        f << ',';
        vec(f, t.tip_centre);
        f << '\n';
      }
    }
    if (!f) throw std::runtime_error("cannot write '" + path + "'");
  }
  {
    const std::string path = dir + "/ground_truth.csv";
    auto f = open(path);
    f << "time,x,y,z,qw,qx,qy,qz\n";
    for (const sim::TimedPose& g : trial.ground_truth) {
      const auto& q = g.pose.orientation;
      f << g.time << ',';
      vec(f, g.pose.position);
      f << ',' << q.w() << ',' << q.x() << ',' << q.y() << ',' << q.z() << '\n';
    }
    if (!f) throw std::runtime_error("cannot write '" + path + "'");
  }
}

}  // namespace vtloc::experiment
