// Cancelling a static localisation through its std::stop_token: the call must end at the next
// step after the stop is requested (counted in steps, never in seconds), say so in the result,
// and leave an uncancelled call bit-identical to one without a token.
#include <gtest/gtest.h>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <stop_token>
#include <string>
#include <thread>

#include "vtloc/geometry/exact_backend.h"
#include "vtloc/geometry/primitives.h"
#include "vtloc/geometry/sampling.h"
#include "vtloc/mupf/localizer.h"

using namespace vtloc;

namespace {

// Counts the backend queries (every query of the default batch and distance calls lands here).
class CountingBackend : public geometry::NearestPointBackend {
 public:
  explicit CountingBackend(const geometry::TriangleMesh& mesh) : exact_(mesh) {}
  geometry::ClosestPoint closest(const geometry::Vector3& q) const override {
    ++queries;
    return exact_.closest(q);
  }
  std::string name() const override { return "counting exact"; }
  mutable std::atomic<long> queries{0};

 private:
  geometry::ExactBackend exact_;
};

struct Problem {
  std::shared_ptr<CountingBackend> backend;
  std::vector<geometry::Vector3> cloud;
  mupf::FilterConfig config;
};

Problem make_problem() {
  const auto mesh = geometry::make_box(0.24, 0.17, 0.055);
  Problem p;
  p.backend = std::make_shared<CountingBackend>(mesh);
  const geometry::Pose truth = geometry::Pose::from_euler_zyx({-0.4, 0.05, -0.08}, 0.4, 0, 0);
  for (const auto& s : geometry::sample_surface(mesh, 60, 3))
    p.cloud.push_back(truth.transform(s.point));
  p.config.particles = 20;
  p.config.seed = 5;
  p.config.prior.center = truth.position;
  return p;
}

}  // namespace

TEST(LocalizerCancel, StopRequestedDuringAStepEndsBeforeTheNext) {
  const Problem p = make_problem();
  mupf::LocalizerOptions opt;
  opt.steps = 50;
  std::stop_source source;
  int calls = 0;
  const auto r = mupf::localize(
      p.config, p.backend, p.cloud, {}, opt,
      [&](int k, int) {
        ++calls;
        if (k == 3) source.request_stop();
      },
      source.get_token());
  EXPECT_TRUE(r.cancelled);
  EXPECT_EQ(r.steps_done, 3);
  EXPECT_EQ(calls, 3);  // no step after the one that requested the stop
}

TEST(LocalizerCancel, StopDuringTheRefinementSkipsTheRest) {
  const Problem p = make_problem();
  mupf::LocalizerOptions opt;
  opt.steps = 2;
  std::stop_source source;
  // Stopped after the last step: every filter step ran, the refinement did not (not one backend
  // query after the stop; a full refinement makes thousands).
  long at_stop = -1;
  const auto r = mupf::localize(
      p.config, p.backend, p.cloud, {}, opt,
      [&](int k, int n) {
        if (k != n) return;
        at_stop = p.backend->queries.load();
        source.request_stop();
      },
      source.get_token());
  EXPECT_GT(at_stop, 0);
  EXPECT_EQ(p.backend->queries.load(), at_stop);
  EXPECT_TRUE(r.cancelled);
  EXPECT_EQ(r.steps_done, 2);
  EXPECT_TRUE(r.map.position.isApprox(r.unrefined_map.position));
  EXPECT_EQ(r.performance_index, 0.0);  // never computed
}

TEST(LocalizerCancel, UncancelledTokenChangesNothing) {
  const Problem p = make_problem();
  mupf::LocalizerOptions opt;
  opt.steps = 4;
  std::stop_source source;  // never requested
  const auto with = mupf::localize(p.config, p.backend, p.cloud, {}, opt, {}, source.get_token());
  const auto without = mupf::localize(p.config, p.backend, p.cloud, {}, opt);
  EXPECT_FALSE(with.cancelled);
  EXPECT_EQ(with.steps_done, 4);
  EXPECT_EQ(with.map.position, without.map.position);
  EXPECT_EQ(with.map.orientation.coeffs(), without.map.orientation.coeffs());
  EXPECT_EQ(with.performance_index, without.performance_index);
}

// A long localisation on its own std::jthread, cancelled from this thread once it has made
// progress: it must end after a handful of its 100000 steps.
TEST(LocalizerCancel, JthreadStopEndsALongLocalisationPromptly) {
  const Problem p = make_problem();
  mupf::LocalizerOptions opt;
  opt.steps = 100000;
  std::mutex m;
  std::condition_variable cv;
  int progressed = 0;
  int after_stop = 0;  // steps that finished with the stop already requested
  mupf::LocalizationResult result;
  {
    std::jthread worker([&](std::stop_token stop) {
      result = mupf::localize(
          p.config, p.backend, p.cloud, {}, opt,
          [&](int k, int) {
            if (stop.stop_requested()) ++after_stop;
            const std::lock_guard<std::mutex> lock(m);
            progressed = k;
            cv.notify_all();
          },
          stop);
    });
    std::unique_lock<std::mutex> lock(m);
    cv.wait(lock, [&] { return progressed >= 2; });
    lock.unlock();
    worker.request_stop();
  }  // joins
  EXPECT_TRUE(result.cancelled);
  EXPECT_GE(result.steps_done, 2);
  // The step running when the stop arrived may finish; no further one may start.
  EXPECT_LE(after_stop, 1);
  EXPECT_LT(result.steps_done, opt.steps);
}
