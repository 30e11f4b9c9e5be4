#include "vtloc/dataset/playback.h"

#include <algorithm>
#include <limits>

namespace vtloc::dataset {

std::vector<TimelineEntry> make_timeline(const std::vector<Dataset>& datasets) {
  struct Item {
    double time;
    std::size_t dataset, record;
  };
  std::vector<Item> items;
  for (std::size_t d = 0; d < datasets.size(); ++d) {
    double latest = -std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < datasets[d].records.size(); ++r) {
      latest = std::max(latest, datasets[d].records[r].stamps.front());
      items.push_back({latest, d, r});
    }
  }
  // By time; equal times in dataset order, then file order (stable: items are in that order).
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& a, const Item& b) { return a.time < b.time; });
  std::vector<TimelineEntry> out;
  out.reserve(items.size());
  for (const Item& i : items)
    out.push_back({i.dataset, i.record, items.empty() ? 0.0 : i.time - items.front().time});
  return out;
}

Playback::Playback(std::vector<TimelineEntry> timeline) : timeline_(std::move(timeline)) {}

double Playback::position(double now) const {
  if (state_ != State::playing) return base_position_;
  return base_position_ + (now - base_time_) * speed_;
}

void Playback::rebase(double now) {
  base_position_ = position(now);
  base_time_ = now;
}

void Playback::play(double now) {
  if (state_ == State::playing) return;
  base_time_ = now;  // the position stays where stop, pause or seek left it
  state_ = State::playing;
}

void Playback::pause(double now) {
  if (state_ != State::playing) return;
  rebase(now);
  state_ = State::paused;
}

void Playback::stop() {
  state_ = State::stopped;
  cursor_ = 0;
  base_position_ = 0;
}

std::size_t Playback::first_at_or_after(double offset) const {
  const auto it = std::lower_bound(timeline_.begin(), timeline_.end(), offset,
                                   [](const TimelineEntry& e, double t) { return e.offset < t; });
  return static_cast<std::size_t>(it - timeline_.begin());
}

void Playback::seek(double offset, double now) {
  offset = std::clamp(offset, 0.0, duration());
  cursor_ = first_at_or_after(offset);
  base_position_ = offset;
  base_time_ = now;
}

void Playback::set_speed(double factor, double now) {
  rebase(now);
  speed_ = factor;
}

std::vector<std::size_t> Playback::take_due(double now) {
  std::vector<std::size_t> due;
  if (state_ != State::playing) return due;
  const double pos = position(now);
  while (cursor_ < timeline_.size() && timeline_[cursor_].offset <= pos) due.push_back(cursor_++);
  if (cursor_ < timeline_.size()) return due;
  // The end: the last message went out when the position reached the duration.
  if (!loop_ || timeline_.empty()) {
    stop();
    ++finished_;
    return due;
  }
  const double end_time = base_time_ + (duration() - base_position_) / speed_;
  const double gap = duration() > 0 ? 0.0 : 1.0 / speed_;
  cursor_ = 0;
  base_position_ = 0;
  base_time_ = end_time + gap;
  ++loops_;
  return due;
}

std::optional<double> Playback::next_due() const {
  if (state_ != State::playing || cursor_ >= timeline_.size()) return std::nullopt;
  return base_time_ + (timeline_[cursor_].offset - base_position_) / speed_;
}

}  // namespace vtloc::dataset
