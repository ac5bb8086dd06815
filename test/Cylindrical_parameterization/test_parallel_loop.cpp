// Tests of the loops on threads (internal/Cylindrical/Parallel_loop.h): sums by blocks
// are the same for any number of threads, a loop in order runs each index once and gives
// the next to a thread that is free, and a side job runs exactly once, on another
// thread when there is one, whoever joins it and whenever; what it throws comes out of
// `join()`, and one that is never joined neither hangs nor runs after its owner is gone.
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Parallel_loop.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace {

namespace Cyl = CGAL::Surface_mesh_parameterization::internal::Cylindrical;

TEST(ParallelLoop, SumsByBlocksAreTheSameForAnyNumberOfThreads)
{
  // terms of very different sizes: a sum in another order rounds differently
  std::vector<double> terms(100000);
  for(std::size_t i = 0; i < terms.size(); ++i)
    terms[i] = (i % 7 == 0 ? 1e12 : 1.0) / static_cast<double>(i + 3);
  std::vector<double> sums;
  for(int threads : {1, 2})
  {
    const Cyl::Parallel_loop loop(threads);
    sums.push_back(loop.sum_blocks(
      terms.size(), 1000, 0.0,
      [&](std::size_t begin, std::size_t end, double& partial) {
        for(std::size_t i = begin; i < end; ++i)
          partial += terms[i];
      },
      [](double& total, double block) { total += block; }));
  }
  ASSERT_EQ(sums.size(), 2u);
  EXPECT_EQ(sums[0], sums[1]);
  double in_order = 0;
  for(std::size_t b = 0; b < terms.size(); b += 1000)
  {
    double block = 0;
    for(std::size_t i = b; i < b + 1000; ++i)
      block += terms[i];
    in_order += block;
  }
  EXPECT_EQ(sums[0], in_order);
}

TEST(ParallelLoop, LoopInOrderHandsTheNextIndexToTheThreadThatIsFree)
{
  for(int threads : {1, 2})
  {
    const Cyl::Parallel_loop loop(threads);
    const std::size_t n = 6;
    std::vector<std::atomic<int>> runs(n);
    std::vector<std::size_t> taken; // the indices in the order they started, one thread
    std::mutex mutex;
    std::atomic<bool> second_started{false}, failed{false};
    loop.run_in_order(n, [&](std::size_t i, int slot) {
      if(slot < 0 || slot >= loop.slots())
        failed = true;
      ++runs[i];
      {
        std::lock_guard<std::mutex> lock(mutex);
        taken.push_back(i);
      }
      if(threads == 1)
        return;
      // index 0 waits until another thread has taken up index 1: a loop that handed
      // both to the same thread, or one whole chunk to each, would wait in vain
      if(i == 1)
        second_started = true;
      const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
      while(i == 0 && !second_started && std::chrono::steady_clock::now() < give_up)
        std::this_thread::yield();
      if(i == 0 && !second_started)
        failed = true;
    });
    EXPECT_FALSE(failed) << threads << " threads";
    for(std::size_t i = 0; i < n; ++i)
      EXPECT_EQ(runs[i], 1) << "index " << i << ", " << threads << " threads";
    if(threads == 1)
      EXPECT_EQ(taken, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5}));
  }
}

TEST(ParallelLoop, SideJobRunsOnAnotherThreadWhileTheCallerLoops)
{
  for(int threads : {1, 2})
  {
    const Cyl::Parallel_loop loop(threads);
    std::atomic<int> runs{0};
    std::atomic<bool> release{false};
    std::thread::id job_thread;
    Cyl::Side_job job(loop, [&] {
      job_thread = std::this_thread::get_id();
      ++runs;
      while(threads > 1 && !release) // held until the caller's loops have run
        std::this_thread::yield();
    });
    // the caller's loop goes on meanwhile (on the threads the job leaves)
    std::vector<int> squares(5000);
    loop.run(squares.size(), [&](std::size_t i, int) { squares[i] = static_cast<int>(i * i); });
    for(std::size_t i = 0; i < squares.size(); ++i)
      ASSERT_EQ(squares[i], static_cast<int>(i * i));
    if(threads > 1)
    {
      const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
      while(runs == 0 && std::chrono::steady_clock::now() < give_up)
        std::this_thread::yield();
      ASSERT_EQ(runs, 1) << "no other thread took the job up";
      EXPECT_NE(job_thread, std::this_thread::get_id());
      release = true;
    }
    job.join();
    EXPECT_EQ(runs, 1) << threads << " threads";
    if(threads == 1)
      EXPECT_EQ(job_thread, std::this_thread::get_id()) << "one thread: the job runs when joined";
    job.join(); // a second join neither runs it again nor waits
    EXPECT_EQ(runs, 1);
  }
}

TEST(ParallelLoop, SideJobsErrorComesOutOfJoin)
{
  for(int threads : {1, 2})
  {
    const Cyl::Parallel_loop loop(threads);
    Cyl::Side_job job(loop, [] { throw std::runtime_error("no modulus"); });
    try
    {
      job.join();
      ADD_FAILURE() << "join() did not rethrow, " << threads << " threads";
    }
    catch(const std::runtime_error& e)
    {
      EXPECT_STREQ(e.what(), "no modulus");
    }
  }
}

TEST(ParallelLoop, SideJobNeverJoinedIsDroppedOrWaitedFor)
{
  // one thread: nobody takes it up, so it never runs; two: it runs to its end before the
  // owner is gone, never after
  for(int threads : {1, 2})
  {
    std::atomic<int> started{0}, ended{0};
    {
      const Cyl::Parallel_loop loop(threads);
      Cyl::Side_job job(loop, [&] {
        ++started;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        ++ended;
      });
      if(threads > 1)
      {
        const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        while(started == 0 && std::chrono::steady_clock::now() < give_up)
          std::this_thread::yield();
      }
    }
    EXPECT_EQ(started, threads > 1 ? 1 : 0) << threads << " threads";
    EXPECT_EQ(ended.load(), started.load()) << threads << " threads";
  }
}

} // namespace
