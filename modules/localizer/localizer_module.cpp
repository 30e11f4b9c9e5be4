#include "localizer_module.h"

#include <algorithm>
#include <cstdio>
#include <thread>
#include <utility>

#include "estimate_message.h"
#include "vtloc/geometry/object_library.h"
#include "vtloc/mupf/free_space.h"

namespace vtloc::localizer {

const ports::LogComponent& localizer_log() {
  static const ports::LogComponent log("vtloc-localizer");
  return log;
}

LocalizerModule::LocalizerModule() { setName(settings_.name); }

LocalizerModule::~LocalizerModule() { close(); }

bool LocalizerModule::configure(ports::ResourceFinder& rf) {
  settings_ = read_settings(rf);  // throws with the file, group and key
  setName(settings_.name);
  particles_ = settings_.localization.filter.particles;
  tracking_particles_ = settings_.tracking.setup.particles;
  recorder_ = std::make_unique<Recorder>(settings_.output_dir, settings_.max_record_clouds);
  build_backend();
  open_ports();
  localizer_log().info("ready: " + rpc_.name() +
                       " (and cloud:i, contacts:i, velocity:i, estimate:o), mesh " +
                       settings_.mesh + ", " + std::to_string(particles_) + " particles, " +
                       model_.backend->name() + " backend");
  return true;
}

void LocalizerModule::build_backend() {
  const auto t0 = Clock::now();
  model_ = mupf::build_object_model(geometry::resolve_object(settings_.mesh, settings_.mesh_size),
                                    settings_.backend, settings_.localization.viewpoint);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f s",
                std::chrono::duration<double>(Clock::now() - t0).count());
  localizer_log().info(
      "mesh " + settings_.mesh + " and " + model_.backend->name() + " backend ready in " + buf +
      (model_.grid
           ? std::string(" (grid cache: ") + geometry::to_string(model_.grid_cache.status) + ")"
           : std::string()));
  if (!model_.grid_cache.warning.empty()) localizer_log().warn(model_.grid_cache.warning);
}

void LocalizerModule::open_ports() {
  // Message-size bounds: the port refuses larger messages before allocating. A point as a
  // nested Bottle list takes at most 44 bytes (tags, count, three float64), as a cloud point 16.
  ports::PortOptions cloud_opts, contacts_opts, velocity_opts, rpc_opts, out_opts;
  cloud_opts.max_message_bytes = settings_.max_cloud_points * 48 + 4096;
  contacts_opts.max_message_bytes = settings_.max_contacts * 48 + 4096;
  velocity_opts.max_message_bytes = 4096;
  rpc_opts.max_message_bytes = 64 * 1024;
  estimate_out_.setAutoStamp(true);
  estimate_out_.open(getName("estimate:o"), out_opts);
  aux_out_.setAutoStamp(true);
  aux_out_.open(getName("estimate/aux:o"), out_opts);
  cloud_in_.open(getName("cloud:i"), cloud_opts);
  cloud_in_.useCallback([this](CloudMessage& m) { on_cloud(m); });
  contacts_in_.open(getName("contacts:i"), contacts_opts);
  contacts_in_.useCallback([this](ports::Bottle& b) { on_contacts(b); });
  velocity_in_.open(getName("velocity:i"), velocity_opts);
  // Strict: every velocity message is integrated, in order (queued up to max_pending, a few
  // MB). Latest-only would drop the messages that arrive while a tracking step holds the state,
  // and the first one read after a pause would then start the motion late (seen under ASan).
  velocity_in_.setStrict();
  velocity_in_.useCallback([this](ports::Vector& v) { on_velocity(v); });
  attach(rpc_);
  rpc_.open(getName("rpc"), rpc_opts);  // last: once it exists, everything is ready
}

void LocalizerModule::on_cloud(CloudMessage& m) {
  ScreenedPoints s =
      screen_cloud(std::move(m.points), settings_.max_cloud_points, settings_.max_coordinate);
  std::string refusal = s.refused;
  if (refusal.empty() && s.points.empty())
    refusal =
        s.received == 0 ? "empty cloud" : "no finite point within max_coordinate of the origin";
  if (!refusal.empty()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      last_cloud_refusal_ = refusal;
    }
    // Counted (status `ignored`) only once recorded: a client that sees the count and then asks
    // to localise must find the refusal (ModuleEnv.LocalizeRefusesStaleAndDegenerateClouds
    // failed under ASan when the count came first).
    cloud_log_.ignored(refusal);
    return;
  }
  if (s.dropped > 0) cloud_log_.ignored(s.dropped_note() + " (the others are kept)");
  record_input(s.points, true);
  std::lock_guard<std::mutex> lock(mutex_);
  last_cloud_refusal_.clear();
  cloud_ = s.points;
  clouds_.push_back(std::move(s.points));
  while (clouds_.size() > settings_.localize_clouds) clouds_.pop_front();
  cloud_from_point_cloud_ = m.from_point_cloud;
  cloud_time_ = Clock::now();
  ++clouds_received_;
}

void LocalizerModule::on_contacts(ports::Bottle& b) {
  ScreenedPoints s = screen_contacts(b, settings_.max_contacts, settings_.max_coordinate);
  if (!s.refused.empty()) {
    contacts_log_.ignored(s.refused);
    return;
  }
  if (s.dropped > 0) {
    contacts_log_.ignored(s.dropped_note() + " (the whole set is ignored)");
    return;  // one bad contact makes the whole set suspect
  }
  record_input(s.points, false);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (tracker_) {
      const geometry::Vector3 at = tracker_->estimate().position;
      for (const auto& p : s.points) {
        if ((p - at).norm() > settings_.tracking.contact_gate) {
          contacts_log_.ignored("a contact " + std::to_string((p - at).norm()) +
                                " m from the estimate (contact_gate " +
                                std::to_string(settings_.tracking.contact_gate) +
                                " m): the whole set is ignored");
          return;
        }
      }
    }
    contacts_ = std::move(s.points);
    ++contacts_seq_;
    ++input_seq_;
  }
  input_arrived_.notify_one();
}

void LocalizerModule::on_velocity(ports::Vector& v) {
  HandVelocity h;
  try {
    h = velocity_from_numbers(v.values);
  } catch (const std::exception& e) {
    velocity_log_.ignored(e.what());
    return;
  }
  if (h.linear.norm() > settings_.tracking.max_speed ||
      h.angular.norm() > settings_.tracking.max_angular_speed) {
    velocity_log_.ignored("implausible hand velocity (" + std::to_string(h.linear.norm()) +
                          " m/s, " + std::to_string(h.angular.norm()) + " rad/s; max_speed " +
                          std::to_string(settings_.tracking.max_speed) + ", max_angular_speed " +
                          std::to_string(settings_.tracking.max_angular_speed) + ")");
    return;
  }
  // The message's time: its Stamp (the robot's clock, simulated time in simulation), so that the
  // motion does not depend on when it arrived; a peer without stamps gets its arrival time.
  const auto now = Clock::now();
  ports::Stamp stamp;
  const double time = velocity_in_.getEnvelope(stamp)
                          ? stamp.time
                          : std::chrono::duration<double>(now.time_since_epoch()).count();
  std::unique_lock<std::mutex> lock(mutex_);
  ++input_seq_;
  velocity_ = h;
  velocity_time_ = now;
  const std::optional<double> previous = std::exchange(motion_time_, time);
  if (!tracker_ || !previous) return;  // motion counts from the first message while tracking
  // Each message's velocity over the interval it ends (the robot measured it at its time). A
  // gap longer than velocity_timeout is not integrated: the hand's motion in it is unknown, and
  // a robot that publishes its state does not fall silent while it moves.
  const double dt = time - *previous;
  if (!(dt > 0) || dt > settings_.tracking.velocity_timeout) return;  // or time went back
  motion_.set_velocity(h.linear, h.angular,
                       h.has_pivot ? h.pivot : (estimate_ ? estimate_->pose.position : h.pivot));
  motion_.advance(std::min(dt, settings_.tracking.max_dt));
  lock.unlock();
  input_arrived_.notify_one();
}

bool LocalizerModule::updateModule() {
  {
    // A cycle when contacts or velocity arrive, else every `period` (repeated publication).
    std::unique_lock<std::mutex> lock(mutex_);
    input_arrived_.wait_for(lock, std::chrono::duration<double>(settings_.period),
                            [this] { return input_seq_ != input_seen_ || stopping_; });
    input_seen_ = input_seq_;
    if (stopping_) return true;
  }
  const auto now = Clock::now();
  std::optional<Estimate> changed, current;
  std::optional<geometry::Pose> aux;
  std::uint64_t aux_steps = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const double cycle_dt = last_cycle_ == Clock::time_point{}
                                ? 0.0
                                : std::chrono::duration<double>(now - last_cycle_).count();
    last_cycle_ = now;
    // Process time is the robot's while its velocity messages flow (their stamps, integrated in
    // on_velocity): a cycle that no message has reached since the last one carries no time, and
    // its contacts wait for the next message (one robot period at most). Without a stream the
    // hand is still for the cycle's wall time, the process time of contacts arriving meanwhile.
    const bool velocity_stream = velocity_time_ != Clock::time_point{} &&
                                 std::chrono::duration<double>(now - velocity_time_).count() <
                                     settings_.tracking.velocity_timeout;
    const bool no_time_yet = velocity_stream && motion_.pending().dt == 0.0;
    mupf::MotionInput motion = no_time_yet ? mupf::MotionInput{} : motion_.take();
    if (motion.dt == 0.0 && !velocity_stream)
      motion.dt = std::min(cycle_dt, settings_.tracking.max_dt);
    if (matching_until_ && now >= *matching_until_) matching_until_.reset();
    if (no_time_yet && !matching_until_) {
      // nothing to do until the robot's time advances
    } else if (tracker_ && matching_until_) {
      // Matching (RPC match): the hand holds still; fresh contacts step the auxiliary filter.
      const bool fresh = contacts_seq_ != contacts_used_seq_ &&
                         contacts_.size() >= settings_.matching.min_contacts;
      contacts_used_seq_ = contacts_seq_;
      if (fresh) {
        try {
          tracker_->match_cycle(contacts_, std::max(motion.dt, 1e-3));
          ++match_steps_;
          aux = tracker_->auxiliary_estimate();
          aux_steps = match_steps_;
          record_step("matching", *aux, tracker_->last_effective_sample_size(), 0, contacts_.size(),
                      motion_time_);
        } catch (const std::exception& e) {
          localizer_log().warn(std::string("matching stopped: ") + e.what());
          matching_until_.reset();
        }
      }
    } else if (tracker_) {
      const Points* contacts = contacts_seq_ != contacts_used_seq_ ? &contacts_ : nullptr;
      contacts_used_seq_ = contacts_seq_;
      try {
        const TactileTracker::Step step = tracker_->cycle(motion, contacts);
        const geometry::Vector3& at = tracker_->estimate().position;
        if (!at.allFinite() || at.norm() > settings_.max_coordinate) {
          // An estimate outside the workspace is not published; localize again to recover.
          lost_ = "the tracked estimate left the workspace (max_coordinate " +
                  std::to_string(settings_.max_coordinate) + " m); send localize";
          localizer_log().warn("tactile tracking stopped: " + lost_);
          tracker_.reset();
          estimate_.reset();
        } else if (step != TactileTracker::Step::none) {
          estimate_ = Estimate{tracker_->estimate(), steps_offset_ + tracker_->steps(),
                               estimate_ ? estimate_->performance_index : -1.0};
          changed = estimate_;
          const bool touched = step == TactileTracker::Step::contacts;
          record_step(touched ? "contacts" : "prediction", estimate_->pose,
                      tracker_->last_effective_sample_size(), 0, touched ? contacts->size() : 0,
                      motion_time_);
        }
      } catch (const std::exception& e) {
        localizer_log().warn(std::string("tactile tracking stopped: ") + e.what());
        tracker_.reset();
      }
    }
    current = estimate_;
  }
  if (aux) {
    std::lock_guard<std::mutex> lock(publish_mutex_);
    ports::Bottle& b = aux_out_.prepare();
    b.clear();
    append_estimate(b, *aux, aux_steps);
    aux_out_.write();
  }
  if (changed) {
    publish(*changed);
  } else if (current && settings_.publish_period > 0) {
    bool due = false;
    {
      std::lock_guard<std::mutex> lock(publish_mutex_);
      due = std::chrono::duration<double>(now - last_publish_).count() >= settings_.publish_period;
    }
    if (due) publish(*current);
  }
  return true;
}

void LocalizerModule::record_input(const Points& points, bool cloud) {
  std::lock_guard<std::mutex> lock(record_mutex_);
  if (!recorder_ || !recorder_->active()) return;
  const double t = std::chrono::duration<double>(Clock::now() - record_start_).count();
  try {
    if (cloud)
      recorder_->cloud(t, points);
    else
      recorder_->contacts(t, points);
  } catch (const std::exception& e) {
    localizer_log().warn(std::string("recording stopped: ") + e.what());
    recorder_->stop();
  }
}

void LocalizerModule::record_step(const std::string& mode, const geometry::Pose& estimate,
                                  double n_eff, std::size_t points, std::size_t contacts,
                                  std::optional<double> robot_time) {
  std::lock_guard<std::mutex> lock(record_mutex_);
  if (!recorder_ || !recorder_->active()) return;
  RecordedStep r;
  r.time = std::chrono::duration<double>(Clock::now() - record_start_).count();
  r.robot_time = robot_time;
  r.mode = mode;
  r.estimate = estimate;
  r.effective_sample_size = n_eff;
  r.points = points;
  r.contacts = contacts;
  recorder_->step(r);
}

void LocalizerModule::publish(const Estimate& e) {
  std::lock_guard<std::mutex> lock(publish_mutex_);
  ports::Bottle& b = estimate_out_.prepare();
  b.clear();
  append_estimate(b, e.pose, e.steps);
  estimate_out_.write();
  last_publish_ = Clock::now();
}

bool LocalizerModule::interruptModule() {
  cancel_localization("the module is stopping");
  {
    std::lock_guard<std::mutex> lock(mutex_);
    matching_until_.reset();  // a waiting match replies at once
    stopping_ = true;
  }
  input_arrived_.notify_all();
  cloud_in_.interrupt();
  contacts_in_.interrupt();
  velocity_in_.interrupt();
  rpc_.interrupt();
  return true;
}

bool LocalizerModule::close() {
  {
    std::lock_guard<std::mutex> lock(record_mutex_);
    if (recorder_) recorder_->stop();
  }
  cloud_in_.close();
  contacts_in_.close();
  velocity_in_.close();
  estimate_out_.close();
  aux_out_.close();
  rpc_.close();
  return true;
}

}  // namespace vtloc::localizer
