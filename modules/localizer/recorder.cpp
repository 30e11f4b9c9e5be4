#include "recorder.h"

#include <cstdio>
#include <stdexcept>

#include "vtloc/geometry/point_cloud.h"
#include "vtloc/ports/output_path.h"

namespace vtloc::localizer {

namespace fs = std::filesystem;

void Recorder::start(const std::string& name) {
  if (active()) throw std::invalid_argument("already recording into " + folder_.string());
  if (name.empty() || name.find('/') != std::string::npos)
    throw std::invalid_argument("'" + name + "': a recording name is one folder name");
  // The same confinement as the viewer's snapshots, applied to the folder's first file.
  const fs::path steps = ports::resolve_output_path(output_dir_, name + "/steps.csv", true, ".csv");
  if (fs::exists(steps))
    throw std::invalid_argument("'" + name + "' exists already in " + output_dir_.string());
  steps_.open(steps);
  contacts_.open(steps.parent_path() / "contacts.csv");
  clouds_index_.open(steps.parent_path() / "clouds.csv");
  if (!steps_ || !contacts_ || !clouds_index_) {
    steps_.close();
    contacts_.close();
    clouds_index_.close();
    throw std::invalid_argument("cannot write in " + steps.parent_path().string());
  }
  folder_ = steps.parent_path();
  rows_ = clouds_ = contact_sets_ = 0;
  steps_.precision(9);
  contacts_.precision(9);
  clouds_index_.precision(9);
  steps_ << "time,robot_time,mode,x,y,z,qx,qy,qz,qw,phi,theta,psi,effective_sample_size,points,"
            "contacts\n";
  contacts_ << "time,set,x,y,z\n";
  clouds_index_ << "time,file,points\n";
}

std::size_t Recorder::stop() {
  if (!active()) return 0;
  steps_.close();
  contacts_.close();
  clouds_index_.close();
  return rows_;
}

void Recorder::step(const RecordedStep& s) {
  if (!active()) return;
  const auto& p = s.estimate.position;
  const auto& q = s.estimate.orientation;
  const geometry::Vector3 e = s.estimate.euler_zyx();
  steps_ << s.time << ',';
  if (s.robot_time) steps_ << *s.robot_time;
  steps_ << ',' << s.mode << ',' << p.x() << ',' << p.y() << ',' << p.z() << ',' << q.x() << ','
         << q.y() << ',' << q.z() << ',' << q.w() << ',' << e[0] << ',' << e[1] << ',' << e[2]
         << ',' << s.effective_sample_size << ',' << s.points << ',' << s.contacts << '\n';
  steps_.flush();  // a record must survive the daemon being killed
  ++rows_;
}

void Recorder::cloud(double time, const std::vector<geometry::Vector3>& points) {
  if (!active() || clouds_ >= max_clouds_) return;
  char name[32];
  std::snprintf(name, sizeof name, "cloud_%03zu.ply", clouds_);
  geometry::PointCloud c;
  c.points = points;
  geometry::write_ply_cloud(c, (folder_ / name).string());
  clouds_index_ << time << ',' << name << ',' << points.size() << '\n';
  clouds_index_.flush();
  ++clouds_;
}

void Recorder::contacts(double time, const std::vector<geometry::Vector3>& points) {
  if (!active()) return;
  for (const auto& p : points)
    contacts_ << time << ',' << contact_sets_ << ',' << p.x() << ',' << p.y() << ',' << p.z()
              << '\n';
  contacts_.flush();
  ++contact_sets_;
}

}  // namespace vtloc::localizer
