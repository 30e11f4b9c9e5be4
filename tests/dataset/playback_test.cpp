// The replay schedule: merge order, timing at speed 1 and 2, pause, seek, stop at the end, loop.
#include "vtloc/dataset/playback.h"

#include <gtest/gtest.h>

namespace vd = vtloc::dataset;

namespace {

vd::Dataset dataset_at(std::vector<double> times) {
  vd::Dataset d;
  for (std::size_t i = 0; i < times.size(); ++i) {
    vd::DataRecord r;
    r.seq = static_cast<std::int32_t>(i);
    r.stamps = {times[i]};
    d.records.push_back(r);
  }
  return d;
}

// Everything due at each of `times`, as (dataset, record) pairs per call.
std::vector<std::size_t> due_at(vd::Playback& p, double now) { return p.take_due(now); }

}  // namespace

TEST(Playback, MergesByTimeAndKeepsFileOrder) {
  // Dataset 1's third stamp goes back in time: it is due with its predecessor.
  const auto t =
      vd::make_timeline({dataset_at({100.0, 100.2}), dataset_at({100.1, 100.3, 100.25})});
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t[0].dataset, 0u);
  EXPECT_EQ(t[1].dataset, 1u);
  EXPECT_EQ(t[2].dataset, 0u);
  EXPECT_EQ(t[3].record, 1u);
  EXPECT_EQ(t[4].record, 2u);
  EXPECT_NEAR(t[4].offset, 0.3, 1e-9);
  EXPECT_DOUBLE_EQ(t[0].offset, 0.0);
}

TEST(Playback, RecordedTimingAtSpeedOneAndTwo) {
  vd::Playback p(vd::make_timeline({dataset_at({10.0, 10.5, 11.0})}));
  EXPECT_FALSE(p.next_due());  // stopped
  p.play(1000.0);
  EXPECT_EQ(due_at(p, 1000.0), (std::vector<std::size_t>{0}));
  EXPECT_DOUBLE_EQ(*p.next_due(), 1000.5);
  EXPECT_TRUE(due_at(p, 1000.49).empty());
  p.set_speed(2.0, 1000.25);  // position 0.25; the next message 0.25 s of recording later
  EXPECT_DOUBLE_EQ(*p.next_due(), 1000.375);
  EXPECT_EQ(due_at(p, 1000.375), (std::vector<std::size_t>{1}));
  EXPECT_DOUBLE_EQ(*p.next_due(), 1000.625);
  EXPECT_EQ(due_at(p, 1000.7), (std::vector<std::size_t>{2}));
  EXPECT_EQ(p.state(), vd::Playback::State::stopped);  // the end: stopped and rewound
  EXPECT_EQ(p.finished(), 1u);
  EXPECT_EQ(p.cursor(), 0u);
}

TEST(Playback, PauseFreezesThePosition) {
  vd::Playback p(vd::make_timeline({dataset_at({0.0, 1.0, 2.0})}));
  p.play(0.0);
  due_at(p, 0.0);
  p.pause(0.4);
  EXPECT_DOUBLE_EQ(p.position(5.0), 0.4);
  EXPECT_TRUE(due_at(p, 5.0).empty());
  EXPECT_FALSE(p.next_due());
  p.play(10.0);
  EXPECT_DOUBLE_EQ(*p.next_due(), 10.6);
}

TEST(Playback, SeekMovesToTheFirstMessageAtOrAfter) {
  vd::Playback p(vd::make_timeline({dataset_at({0.0, 1.0, 2.0, 3.0})}));
  p.seek(1.5, 0.0);  // while stopped: play starts there
  p.play(100.0);
  EXPECT_TRUE(due_at(p, 100.0).empty());
  EXPECT_DOUBLE_EQ(*p.next_due(), 100.5);
  EXPECT_EQ(due_at(p, 100.5), (std::vector<std::size_t>{2}));
  p.seek(0.0, 101.0);  // while playing: at once from the start
  EXPECT_EQ(due_at(p, 101.0), (std::vector<std::size_t>{0}));
  p.seek(99.0, 102.0);  // clamped to the duration: the last message
  EXPECT_EQ(due_at(p, 102.0), (std::vector<std::size_t>{3}));
}

TEST(Playback, LoopStartsAgainAfterTheLastMessage) {
  vd::Playback p(vd::make_timeline({dataset_at({5.0, 5.5})}));
  p.set_loop(true);
  p.play(0.0);
  EXPECT_EQ(due_at(p, 0.0), (std::vector<std::size_t>{0}));
  EXPECT_EQ(due_at(p, 0.6), (std::vector<std::size_t>{1}));
  EXPECT_EQ(p.loops(), 1u);
  EXPECT_EQ(p.state(), vd::Playback::State::playing);
  EXPECT_DOUBLE_EQ(*p.next_due(), 0.5);  // the first again, when the last was due
  EXPECT_EQ(due_at(p, 0.6), (std::vector<std::size_t>{0}));
  EXPECT_DOUBLE_EQ(*p.next_due(), 1.0);
}

TEST(Playback, ASingleInstantLoopsOncePerSecond) {
  vd::Playback p(vd::make_timeline({dataset_at({5.0})}));
  p.set_loop(true);
  p.play(0.0);
  EXPECT_EQ(due_at(p, 0.0).size(), 1u);
  EXPECT_DOUBLE_EQ(*p.next_due(), 1.0);
}
