// The thread pool: every task runs once on any number of workers, results do not depend on the
// worker count, and an exception in a task reaches the caller (the first in task order) only after
// every worker stopped; the tiles and the bifurcation diagrams run on it.
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/analysis/bifurcation.hpp"
#include "core/ensemble/thread_pool.hpp"
#include "core/ensemble/tiles.hpp"

namespace magpend {
namespace {

// The thread counts tried: one, a few, more than the tasks, and "every hardware thread".
const std::vector<int> kThreads = {1, 2, 3, 8, 0};

TEST(ThreadPool, RunsEveryTaskExactlyOnceOnAnyNumberOfWorkers) {
  for (const std::size_t count : {0u, 1u, 5u, 1000u}) {
    for (const int threads : kThreads) {
      std::vector<std::atomic<int>> runs(count);
      RunParallel(count, threads, [&](std::size_t i) { ++runs[i]; });
      for (std::size_t i = 0; i < count; ++i)
        ASSERT_EQ(runs[i].load(), 1) << "task " << i << " of " << count << ", threads " << threads;
    }
  }
}

TEST(ThreadPool, ResultsAreTheSameForEveryWorkerCount) {
  const auto compute = [](int threads) {
    std::vector<double> out(257);
    RunParallel(out.size(), threads, [&](std::size_t i) {
      double x = 0.1 * static_cast<double>(i);
      for (int k = 0; k < 200; ++k) x = std::sin(x) + 0.5 * std::cos(3 * x);
      out[i] = x;
    });
    return out;
  };
  const std::vector<double> one = compute(1);
  for (const int threads : kThreads) EXPECT_EQ(compute(threads), one) << "threads " << threads;
}

TEST(ThreadPool, AnExceptionReachesTheCallerAfterEveryWorkerStopped) {
  for (const int threads : kThreads) {
    std::atomic<int> running{0};
    try {
      RunParallel(64, threads, [&](std::size_t i) {
        ++running;
        std::this_thread::sleep_for(std::chrono::milliseconds(i == 5 ? 0 : 2));
        --running;
        if (i == 5) throw std::runtime_error("task 5");
      });
      ADD_FAILURE() << "no exception, threads " << threads;
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "task 5");
      EXPECT_EQ(running.load(), 0) << "a task was still running, threads " << threads;
    }
  }
}

TEST(ThreadPool, TheFirstExceptionInTaskOrderWinsWhicheverIsThrownFirst) {
  for (const int threads : kThreads) {
    try {
      // Task 7 throws at once, task 3 only after a while: on several workers 7 throws first.
      RunParallel(16, threads, [&](std::size_t i) {
        if (i == 3) {
          std::this_thread::sleep_for(std::chrono::milliseconds(30));
          throw std::runtime_error("task 3");
        }
        if (i == 7) throw std::runtime_error("task 7");
      });
      ADD_FAILURE() << "no exception, threads " << threads;
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "task 3") << "threads " << threads;
    }
  }
}

TEST(ThreadPool, NoTaskStartsAfterAnException) {
  std::vector<int> ran;
  EXPECT_THROW(RunParallel(10, 1,
                           [&](std::size_t i) {
                             ran.push_back(static_cast<int>(i));
                             if (i == 2) throw std::logic_error("stop");
                           }),
               std::logic_error);
  EXPECT_EQ(ran, (std::vector<int>{0, 1, 2}));
}

TEST(ThreadPool, ExceptionsOfAnyTypeAreCaptured) {
  for (const int threads : kThreads) {
    try {
      RunParallel(8, threads, [](std::size_t i) {
        if (i == 4) throw 42;
      });
      ADD_FAILURE() << "no exception, threads " << threads;
    } catch (int v) {
      EXPECT_EQ(v, 42);
    }
  }
}

TEST(ThreadPool, TilesRunOnThePool) {
  std::vector<std::atomic<int>> runs(100);
  RunTiles(runs.size(), 3, [&](std::size_t t) { ++runs[t]; });
  for (const auto& r : runs) EXPECT_EQ(r.load(), 1);
  EXPECT_THROW(RunTiles(10, 3,
                        [](std::size_t t) {
                          if (t == 9) throw std::runtime_error("tile 9");
                        }),
               std::runtime_error);
}

// A damped linear oscillator driven at ω: cheap and well behaved.
class Oscillator final : public OdeSystem {
 public:
  explicit Oscillator(double omega) : w_(omega) {}
  std::size_t Dimension() const override { return 2; }
  void Rhs(double t, const double* y, double* d) const override {
    d[0] = y[1];
    d[1] = std::cos(w_ * t) - 0.5 * y[1] - y[0];
  }

 private:
  double w_;
};

TEST(ThreadPool, ABifurcationValueThatThrowsReachesTheCaller) {
  BifurcationOptions o;
  o.from = 0.2, o.to = 0.4;
  o.count = 8;
  o.lyapunov = false;
  o.strobe.transient_periods = 2;
  o.strobe.sample_periods = 12;
  const std::vector<double> values = SweepValues(o);
  const SystemAt at = [&](double f) {
    if (f == values[5]) throw std::runtime_error("no system at this value");
    return SweptSystem{std::make_shared<Oscillator>(2 * std::numbers::pi * f), 1.0 / f};
  };
  for (const int threads : kThreads) {
    o.threads = threads;
    EXPECT_THROW(Bifurcation(at, o), std::runtime_error) << "threads " << threads;
  }
}

// The default worker count: --threads (SetDefaultThreads) over MAGPEND_THREADS over the hardware;
// a malformed MAGPEND_THREADS is reported (-1) and not used.
TEST(ThreadPool, DefaultThreadsFollowTheSettingThenTheEnvironment) {
  const char* saved = std::getenv("MAGPEND_THREADS");
  const std::string old = saved ? saved : "";
  setenv("MAGPEND_THREADS", "3", 1);
  EXPECT_EQ(ThreadsFromEnvironment(), 3);
  EXPECT_EQ(DefaultThreads(), 3);
  SetDefaultThreads(5);
  EXPECT_EQ(DefaultThreads(), 5);
  SetDefaultThreads(0);
  for (const char* bad : {"0", "-2", "two", "3x", "99999"}) {
    setenv("MAGPEND_THREADS", bad, 1);
    EXPECT_EQ(ThreadsFromEnvironment(), -1) << bad;
    EXPECT_EQ(DefaultThreads(), HardwareThreads()) << bad;
  }
  unsetenv("MAGPEND_THREADS");
  EXPECT_EQ(ThreadsFromEnvironment(), 0);
  EXPECT_EQ(DefaultThreads(), HardwareThreads());
  // RunParallel with threads 0 uses that many workers (distinct thread ids seen by the tasks).
  setenv("MAGPEND_THREADS", "1", 1);
  std::atomic<int> off_caller{0};
  const auto caller = std::this_thread::get_id();
  RunParallel(64, 0, [&](std::size_t) {
    if (std::this_thread::get_id() != caller) ++off_caller;
  });
  EXPECT_EQ(off_caller.load(), 0);
  if (saved)
    setenv("MAGPEND_THREADS", old.c_str(), 1);
  else
    unsetenv("MAGPEND_THREADS");
}

}  // namespace
}  // namespace magpend
