// The RPC commands of vtloc-localizer. Replies start with the vocab [ok] or [fail]; a [fail] is
// followed by one string saying why.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <thread>

#include "estimate_message.h"
#include "localizer_module.h"
#include "vtloc/mupf/localization_setup.h"
#include "vtloc/ports/rpc_commands.h"
#include "vtloc/ports/rpc_reply.h"

namespace vtloc::localizer {

namespace {

using ports::rpc::add_pair;
using ports::rpc::fail;
using ports::rpc::ok;

}  // namespace

// One row per command: the help list and the dispatch come from the same table.
ports::rpc::CommandTable LocalizerModule::make_commands() {
  using ports::Bottle;
  return ports::rpc::CommandTable({
      {"localize",
       "localize [fast|thorough]: visual localisation on the latest cloud; replies with the pose "
       "(with a preset: its schedule and particles instead of the configured ones)",
       [this](const Bottle& command, Bottle& reply) { rpc_localize(command, reply); }},
      {"stop", "stop: cancel a running localisation (the previous estimate is kept)",
       [this](const Bottle&, Bottle& reply) { rpc_stop(reply); }},
      {"tactile-on",
       "tactile-on [corrected]: track with contacts:i and velocity:i from the current estimate "
       "(corrected: with the visuo-tactile mismatch correction, see match)",
       [this](const Bottle& command, Bottle& reply) { rpc_tactile_on(command, reply); }},
      {"match",
       "match [SECONDS]: with the hand still and touching, estimate the visuo-tactile mismatch "
       "from the contacts for SECONDS (default [matching] duration); publishes estimate/aux:o",
       [this](const Bottle& command, Bottle& reply) { rpc_match(command, reply); }},
      {"tactile-off", "tactile-off: stop tactile tracking (the estimate is kept)",
       [this](const Bottle&, Bottle& reply) { rpc_tactile_off(reply); }},
      {"reset", "reset: cancel a localisation, stop tracking and forget the estimate",
       [this](const Bottle&, Bottle& reply) { rpc_reset(reply); }},
      {"get-estimate", "get-estimate: x y z qx qy qz qw phi theta psi steps",
       [this](const Bottle&, Bottle& reply) { rpc_get_estimate(reply); }},
      {"set-particles", "set-particles N: particles of the next localisation and tracking",
       [this](const Bottle& command, Bottle& reply) { rpc_set_particles(command, reply); }},
      {"status", "status: mode, estimate, inputs and counters",
       [this](const Bottle&, Bottle& reply) { rpc_status(reply); }},
      {"record-start",
       "record-start NAME: record every step, cloud and contact set into output_dir/NAME",
       [this](const Bottle& command, Bottle& reply) { rpc_record_start(command, reply); }},
      {"record-stop", "record-stop: close the recording; replies with the rows written",
       [this](const Bottle&, Bottle& reply) { rpc_record_stop(reply); }},
  });
}

bool LocalizerModule::respond(const ports::Bottle& command, ports::Bottle& reply) {
  return commands_.dispatch(command, reply);  // false for a stop word: basicRespond says [bye]
}

void LocalizerModule::rpc_localize(const ports::Bottle& command, ports::Bottle& reply) {
  std::optional<mupf::Preset> preset;
  if (command.size() > 2 || (command.size() == 2 && !command.get(1).isString())) {
    fail(reply, "usage: localize [fast|thorough]");
    return;
  }
  if (command.size() == 2) {
    try {
      preset = mupf::preset_from_string(command.get(1).asString());
    } catch (const std::invalid_argument& e) {
      fail(reply, std::string("localize: ") + e.what());
      return;
    }
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (localizing_.load()) {
      fail(reply, "busy: a localisation is already running");
      return;
    }
    localizing_ = true;
    localize_step_ = 0;
    // A fresh source per run, made under the same lock as the flag so that no cancel is lost;
    // a stop that came before it existed (quit while this request was on its way) still counts.
    localize_stop_ = std::stop_source();
    cancel_reason_.clear();
    if (isStopping()) {
      cancel_reason_ = "the module is stopping";
      localize_stop_.request_stop();
    }
  }
  struct Clear {
    std::atomic<bool>& flag;
    ~Clear() { flag = false; }
  } clear{localizing_};

  Points cloud;
  int particles = 0;
  double cloud_age = 0.0;  // s since the newest cloud used arrived
  std::stop_token stop;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop = localize_stop_.get_token();
    if (clouds_received_ == 0) {
      fail(reply, "no cloud received on " + cloud_in_.name() + " yet");
      return;
    }
    if (!last_cloud_refusal_.empty()) {
      fail(reply, "the newest cloud was refused (" + last_cloud_refusal_ +
                      "); send a valid cloud (an older one is not used)");
      return;
    }
    if (tracker_) {
      tracker_.reset();
      localizer_log().info("tactile tracking stopped for the visual localisation");
    }
    for (const Points& c : clouds_) cloud.insert(cloud.end(), c.begin(), c.end());
    cloud_age = std::chrono::duration<double>(Clock::now() - cloud_time_).count();
    particles = particles_;
    ++localizations_;
  }
  const std::size_t received = cloud.size();
  mupf::LocalizationSetup setup = settings_.localization;
  setup.filter.particles = particles;
  if (preset) mupf::apply_preset(*preset, setup);
  const auto t0 = Clock::now();
  const mupf::ProgressFn progress = [this](int k, int n) {
    localize_step_ = k;
    if (k == n || k % 10 == 0)
      localizer_log().info("localize: step " + std::to_string(k) + "/" + std::to_string(n));
  };
  mupf::LocalizationRun run;
  try {
    run = mupf::run_localization(model_, setup, std::move(cloud), {}, progress, stop);
  } catch (const std::exception& e) {
    localizer_log().warn(std::string("localize failed: ") + e.what());
    fail(reply, std::string("localisation failed: ") + e.what());
    return;
  }
  const mupf::LocalizationResult& result = run.result;
  const mupf::LocalizerOptions& options = setup.schedule;
  localizer_log().info("localize: " + std::to_string(run.cloud_points) + " of " +
                       std::to_string(received) + " points, " + std::to_string(particles) +
                       " particles, " + std::to_string(options.steps) + " steps");
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (result.cancelled) {
    std::string why;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      why = cancel_reason_;
    }
    const std::string text = "cancelled (" + why + ") after " + std::to_string(result.steps_done) +
                             " of " + std::to_string(options.steps) + " steps";
    localizer_log().info("localize: " + text);
    fail(reply, text);
    return;
  }
  Estimate estimate;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    estimate.pose = result.map;
    estimate.steps = (estimate_ ? estimate_->steps : 0) + static_cast<std::uint64_t>(result.steps);
    estimate.performance_index = result.performance_index;
    estimate_ = estimate;
    lost_.clear();
  }
  publish(estimate);
  const auto& p = result.map.position;
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "localize: done in %.2f s, position %.4f %.4f %.4f, performance index %.4f m",
                seconds, p.x(), p.y(), p.z(), result.performance_index);
  localizer_log().info(buf);
  record_step("localize", estimate.pose, result.final_effective_sample_size, run.cloud_points, 0,
              std::nullopt);
  ok(reply);
  append_estimate(reply, estimate.pose, estimate.steps);
  add_pair(reply, "performance_index", result.performance_index);
  add_pair(reply, "points", run.cloud_points);
  add_pair(reply, "cloud_age", cloud_age);
  add_pair(reply, "particles", particles);
  add_pair(reply, "time_s", seconds);
}

bool LocalizerModule::cancel_localization(const std::string& why) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!localizing_.load() || localize_stop_.stop_requested()) return false;
  cancel_reason_ = why;
  localize_stop_.request_stop();
  return true;
}

void LocalizerModule::rpc_stop(ports::Bottle& reply) {
  const bool was_running = cancel_localization("stop");
  ok(reply);
  reply.addString(was_running ? "localisation cancelled" : "no localisation was running");
}

void LocalizerModule::rpc_tactile_on(const ports::Bottle& command, ports::Bottle& reply) {
  const bool corrected = command.size() == 2 && command.get(1).asString() == "corrected";
  if (command.size() > 2 || (command.size() == 2 && !corrected)) {
    fail(reply, "usage: tactile-on [corrected]");
    return;
  }
  if (localizing_.load()) {
    fail(reply, "busy: a localisation is running");
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (!estimate_) {
    fail(reply, "no estimate yet: send localize first");
    return;
  }
  mupf::FilterConfig model = settings_.localization.filter;
  model.seed = settings_.localization.filter.seed +
               1000003ull * ++tracking_starts_;  // distinct, reproducible
  mupf::TrackingSetup tracking = settings_.tracking.setup;
  tracking.particles = tracking_particles_;
  try {
    tracker_ = std::make_unique<TactileTracker>(model, tracking, settings_.matching, model_.backend,
                                                estimate_->pose, corrected);
  } catch (const std::exception& e) {
    fail(reply, std::string("cannot start tracking: ") + e.what());
    return;
  }
  steps_offset_ = estimate_->steps;
  contacts_used_seq_ = contacts_seq_;  // only contacts that arrive from now on
  last_cycle_ = Clock::time_point{};
  matching_until_.reset();
  match_steps_ = 0;
  localizer_log().info(std::string("tactile tracking on (") + (corrected ? "corrected, " : "") +
                       std::to_string(tracker_->particles()) + " particles)");
  ok(reply);
  reply.addString(corrected ? "tactile tracking on (corrected)" : "tactile tracking on");
  add_pair(reply, "particles", tracker_->particles());
}

void LocalizerModule::rpc_match(const ports::Bottle& command, ports::Bottle& reply) {
  double seconds = settings_.matching.duration;
  if (command.size() > 2 || (command.size() == 2 && !command.get(1).isNumber())) {
    fail(reply, "usage: match [SECONDS]");
    return;
  }
  if (command.size() == 2) seconds = command.get(1).asFloat64();
  if (!(seconds > 0.0 && seconds <= 60.0)) {
    fail(reply, "match: SECONDS must be in (0, 60]");
    return;
  }
  std::uint64_t steps_before = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!tracker_ || !tracker_->corrected()) {
      fail(reply, "match needs corrected tracking: send tactile-on corrected first");
      return;
    }
    if (matching_until_) {
      fail(reply, "busy: already matching");
      return;
    }
    steps_before = match_steps_;
    contacts_used_seq_ = contacts_seq_;  // contacts from now on, with the hand still
    matching_until_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                         std::chrono::duration<double>(seconds));
  }
  // The cycles match until the window ends (updateModule); this RPC thread waits for it.
  for (;;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::lock_guard<std::mutex> lock(mutex_);
    if (!tracker_) {
      fail(reply, "match: tracking stopped during matching");
      return;
    }
    if (!matching_until_) break;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  const std::uint64_t steps = match_steps_ - steps_before;
  if (steps == 0 || !tracker_->correction().known()) {
    fail(reply, "match: no contact set of two or more points arrived during " +
                    std::to_string(seconds) + " s");
    return;
  }
  const geometry::Pose c = tracker_->correction().matched();
  const geometry::Vector3 axis = geometry::log_so3(c.orientation);
  localizer_log().info("match: " + std::to_string(steps) + " steps, correction " +
                       std::to_string(1000 * c.position.norm()) + " mm, " +
                       std::to_string(axis.norm() * 180.0 / std::numbers::pi) + " deg");
  ok(reply);
  add_pair(reply, "steps", steps);
  ports::Bottle& t = reply.addList();
  t.addString("correction");
  for (int k = 0; k < 3; ++k) t.addFloat64(c.position[k]);
  for (int k = 0; k < 3; ++k) t.addFloat64(axis[k]);
}

void LocalizerModule::rpc_tactile_off(ports::Bottle& reply) {
  std::lock_guard<std::mutex> lock(mutex_);
  const bool was_on = tracker_ != nullptr;
  tracker_.reset();
  matching_until_.reset();
  if (was_on) localizer_log().info("tactile tracking off");
  ok(reply);
  reply.addString(was_on ? "tactile tracking off" : "tactile tracking was not on");
}

void LocalizerModule::rpc_reset(ports::Bottle& reply) {
  cancel_localization("reset");
  std::lock_guard<std::mutex> lock(mutex_);
  tracker_.reset();
  matching_until_.reset();
  estimate_.reset();
  steps_offset_ = 0;
  localizer_log().info("reset");
  ok(reply);
  reply.addString("filter reset");
}

void LocalizerModule::rpc_get_estimate(ports::Bottle& reply) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!estimate_) {
    fail(reply, "no estimate yet: send localize first");
    return;
  }
  ok(reply);
  append_estimate(reply, estimate_->pose, estimate_->steps);
}

void LocalizerModule::rpc_set_particles(const ports::Bottle& command, ports::Bottle& reply) {
  const ports::Value& v = command.get(1);
  const double d = v.asFloat64(std::nan(""));
  const bool integral = v.isNumber() && std::isfinite(d) && d == std::floor(d);
  if (command.size() != 2 || !integral || d < 1 || d > settings_.max_particles) {
    fail(reply, "usage: set-particles N with N an integer in [1, " +
                    std::to_string(settings_.max_particles) + "]");
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  particles_ = static_cast<int>(d);
  tracking_particles_ = particles_;
  ok(reply);
  reply.addInt32(particles_);
}

void LocalizerModule::rpc_status(ports::Bottle& reply) {
  const auto now = Clock::now();
  auto age = [&](Clock::time_point t) {
    return t == Clock::time_point{} ? -1.0 : std::chrono::duration<double>(now - t).count();
  };
  // A long tracking step holds the state's lock: after kStatusWait the reply is the last
  // status taken, with its age, rather than a wait behind the step.
  std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
  const auto give_up = now + kStatusWait;
  while (!lock.try_lock()) {
    if (Clock::now() >= give_up) {
      std::lock_guard<std::mutex> snapshot_lock(status_mutex_);
      reply = status_snapshot_;
      if (reply.size() == 0) ok(reply);
      add_pair(reply, "step_in_progress", 1);
      add_pair(reply, "snapshot_age", age(status_time_));
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ok(reply);
  add_pair(reply, "mode",
           std::string(localizing_.load() ? "localizing"
                       : tracker_         ? "tracking"
                       : !lost_.empty()   ? "lost"
                                          : "idle"));
  if (!lost_.empty()) add_pair(reply, "lost", lost_);
  add_pair(reply, "localize_step", localize_step_.load());
  add_pair(reply, "estimate", std::string(estimate_ ? "yes" : "no"));
  add_pair(reply, "steps", estimate_ ? estimate_->steps : 0);
  add_pair(reply, "particles", particles_);
  add_pair(reply, "tracking_particles", tracking_particles_);
  add_pair(reply, "clouds", clouds_received_);
  add_pair(reply, "cloud_points", cloud_.size());
  add_pair(reply, "cloud_format",
           std::string(clouds_received_ == 0     ? "none"
                       : cloud_from_point_cloud_ ? "pointcloud"
                                                 : "bottle"));
  add_pair(reply, "cloud_age", age(cloud_time_));
  add_pair(reply, "contacts", contacts_.size());
  add_pair(reply, "velocity_age", age(velocity_time_));
  // The robot's time of the last velocity message, and the motion integrated up to it that no
  // cycle has applied yet: a client knows when the estimate has caught up with its stream.
  add_pair(reply, "motion_time", motion_time_ ? *motion_time_ : -1.0);
  add_pair(reply, "motion_pending", motion_.pending().dt);
  add_pair(reply, "ignored", cloud_log_.total() + contacts_log_.total() + velocity_log_.total());
  add_pair(reply, "oversize_dropped", ports::oversize_messages_dropped());
  add_pair(reply, "localizations", localizations_);
  add_pair(reply, "mesh", settings_.mesh);
  std::lock_guard<std::mutex> record_lock(record_mutex_);
  const bool recording = recorder_ && recorder_->active();
  add_pair(reply, "recording",
           recording ? recorder_->folder().filename().string() : std::string("none"));
  add_pair(reply, "recorded_steps", recording ? recorder_->rows() : 0);
  std::lock_guard<std::mutex> snapshot_lock(status_mutex_);
  status_snapshot_ = reply;
  status_time_ = now;
}

void LocalizerModule::rpc_record_start(const ports::Bottle& command, ports::Bottle& reply) {
  if (command.size() != 2 || !command.get(1).isString()) {
    fail(reply,
         "usage: record-start NAME (a folder name inside " + settings_.output_dir.string() + ")");
    return;
  }
  std::lock_guard<std::mutex> lock(record_mutex_);
  try {
    recorder_->start(command.get(1).asString());
  } catch (const std::exception& e) {
    fail(reply, e.what());
    return;
  }
  record_start_ = Clock::now();
  localizer_log().info("recording into " + recorder_->folder().string());
  ok(reply);
  add_pair(reply, "folder", recorder_->folder().string());
}

void LocalizerModule::rpc_record_stop(ports::Bottle& reply) {
  std::lock_guard<std::mutex> lock(record_mutex_);
  if (!recorder_->active()) {
    fail(reply, "not recording: send record-start NAME first");
    return;
  }
  const std::size_t clouds = recorder_->clouds();
  const std::size_t rows = recorder_->stop();
  localizer_log().info("recording stopped: " + std::to_string(rows) + " steps in " +
                       recorder_->folder().string());
  ok(reply);
  add_pair(reply, "steps", rows);
  add_pair(reply, "clouds", clouds);
  add_pair(reply, "folder", recorder_->folder().string());
}

}  // namespace vtloc::localizer
