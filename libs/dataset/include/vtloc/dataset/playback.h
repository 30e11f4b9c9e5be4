#pragma once
// The replay schedule of a set of datasets, without ports or threads: what is due when, under
// play / pause / stop / seek / speed / loop. Times are seconds on the caller's monotonic clock
// (`now`); the recording's times are the first stamp of each line, as yarpdataplayer's.
//
// The datasets are merged into one timeline by time; within a dataset the file order is kept
// (a stamp earlier than its predecessor's is due with it, as yarpdataplayer sends a part's
// frames in order). The recording's position runs at `speed` times the caller's clock while
// playing. At the end the playback stops and rewinds (yarpdataplayer's stopAtEnd), or with
// loop on starts again at once from the first message (after 1 s / speed if the whole
// recording has a single instant, so that a loop cannot spin).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "vtloc/dataset/dataset_reader.h"

namespace vtloc::dataset {

struct TimelineEntry {
  std::size_t dataset = 0;  // index into the datasets given to make_timeline
  std::size_t record = 0;   // index into that dataset's records
  double offset = 0;        // s after the recording's first message
};

std::vector<TimelineEntry> make_timeline(const std::vector<Dataset>& datasets);

class Playback {
 public:
  enum class State { stopped, playing, paused };

  explicit Playback(std::vector<TimelineEntry> timeline);

  /// From stopped: from the current position (the start, or where seek put it); from paused:
  /// resumes. Playing: nothing.
  void play(double now);
  void pause(double now);
  /// Stops and rewinds to the start.
  void stop();
  /// Moves to `offset` s after the first message (clamped to [0, duration]); the next message is
  /// the first at or after it. Keeps the state.
  void seek(double offset, double now);
  /// `factor` > 0; the position is kept.
  void set_speed(double factor, double now);
  void set_loop(bool on) { loop_ = on; }

  /// The timeline indices due at `now`, in order (the cursor moves past them). At the end:
  /// stops and rewinds, or wraps once with loop on.
  std::vector<std::size_t> take_due(double now);
  /// The caller's time at which the next message is due; nullopt unless playing.
  std::optional<double> next_due() const;

  State state() const { return state_; }
  double position(double now) const;  // s after the first message
  double duration() const { return timeline_.empty() ? 0.0 : timeline_.back().offset; }
  double speed() const { return speed_; }
  bool loop() const { return loop_; }
  std::size_t cursor() const { return cursor_; }
  std::size_t size() const { return timeline_.size(); }
  std::uint64_t loops() const { return loops_; }        // wraps so far
  std::uint64_t finished() const { return finished_; }  // ends reached without loop
  const std::vector<TimelineEntry>& timeline() const { return timeline_; }

 private:
  void rebase(double now);  // base_position_ = position(now), base_time_ = now
  std::size_t first_at_or_after(double offset) const;

  std::vector<TimelineEntry> timeline_;
  State state_ = State::stopped;
  double speed_ = 1.0;
  bool loop_ = false;
  std::size_t cursor_ = 0;
  double base_position_ = 0;  // the position at base_time_
  double base_time_ = 0;
  std::uint64_t loops_ = 0;
  std::uint64_t finished_ = 0;
};

}  // namespace vtloc::dataset
