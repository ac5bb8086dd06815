// A loop over indices on a fixed number of threads: TBB's, in an arena of its own (so a
// caller's thread count holds whatever else the process runs), when the package is
// built with TBB (CGAL's convention: CGAL_LINKED_WITH_TBB); a plain loop otherwise. The
// body gets the index and a slot in [0, slots()) that no other iteration running at the
// same time has, for scratch memory per thread. A loop can also run beside a job of the
// calling thread, or a job on a thread of its own while the calling thread goes on with
// its loops (Side_job).
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_PARALLEL_LOOP_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_PARALLEL_LOOP_H

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_group.h>
#include <tbb/task_arena.h>
#endif

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

class Parallel_loop
{
public:
  /// `threads` threads at most; 0: as many as TBB gives the process (all the cores).
  explicit Parallel_loop(int threads = 0)
  {
#ifdef CGAL_LINKED_WITH_TBB
    if(threads != 1)
    {
      m_arena.reset(threads > 0 ? new tbb::task_arena(threads) : new tbb::task_arena());
      m_arena->initialize();
      m_slots = m_arena->max_concurrency();
    }
#else
    (void)threads;
#endif
  }

  /// how many threads run the loops, at most
  int slots() const { return m_slots; }

  /// `body(i, slot)` for every `i` in `[0, n)`, in chunks of `grain / 4` (at least 1); on
  /// one thread when `n < grain`.
  template <class Body>
  void run(std::size_t n, const Body& body, std::size_t grain = 256) const
  {
#ifdef CGAL_LINKED_WITH_TBB
    if(m_arena && n >= grain)
    {
      isolated([&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, std::max<std::size_t>(1, grain / 4)),
                          [&](const tbb::blocked_range<std::size_t>& range) {
                            const int slot = tbb::this_task_arena::current_thread_index();
                            for(std::size_t i = range.begin(); i != range.end(); ++i)
                              body(i, slot);
                          });
      });
      return;
    }
#endif
    for(std::size_t i = 0; i < n; ++i)
      body(i, 0);
  }

  /// `body(i, slot)` for every `i` in `[0, n)`, in index order: each thread takes the next
  /// index when it is free. For a few long iterations (the longest first), where chunks
  /// could leave the last one to a thread that started late while the others wait.
  template <class Body>
  void run_in_order(std::size_t n, const Body& body) const
  {
#ifdef CGAL_LINKED_WITH_TBB
    if(m_arena && n > 1)
    {
      std::atomic<std::size_t> next{0};
      isolated([&] {
        tbb::parallel_for(
          tbb::blocked_range<int>(0, m_slots, 1),
          [&](const tbb::blocked_range<int>&) {
            const int slot = tbb::this_task_arena::current_thread_index();
            for(std::size_t i = next++; i < n; i = next++)
              body(i, slot);
          },
          tbb::simple_partitioner());
      });
      return;
    }
#endif
    for(std::size_t i = 0; i < n; ++i)
      body(i, 0);
  }

  /// The number of blocks of `size` indices that cover `[0, n)`.
  static std::size_t blocks(std::size_t n, std::size_t size) { return (n + size - 1) / size; }

  /// `body(block, begin, end, slot)` for each block `[begin, end)` of `size` indices of
  /// `[0, n)` (the last one shorter). The blocks do not depend on the number of threads,
  /// so results kept per block and merged in block order are the same for any number.
  template <class Body>
  void run_blocks(std::size_t n, std::size_t size, const Body& body) const
  {
    run(blocks(n, size), [&](std::size_t b, int slot) { body(b, b * size, (std::min)(n, (b + 1) * size), slot); }, 2);
  }

  /// A sum over `[0, n)` that is the same for any number of threads: `body(begin, end,
  /// partial)` adds the indices of a block of `size` to `partial` (a copy of `zero`),
  /// then `add(total, partial)` merges the blocks into `zero` in block order.
  template <class T, class Body, class Add>
  T sum_blocks(std::size_t n, std::size_t size, const T& zero, const Body& body, const Add& add) const
  {
    std::vector<T> partial(blocks(n, size), zero);
    run_blocks(n, size, [&](std::size_t b, std::size_t begin, std::size_t end, int) { body(begin, end, partial[b]); });
    T total = zero;
    for(const T& block : partial)
      add(total, block);
    return total;
  }

  /// `body(i, slot)` for every `i` in `[0, n)`, in parallel, while the calling thread
  /// runs `side()`, then joins the loop: a job that only reads what the loop reads.
  template <class Body, class Side>
  void run_beside(std::size_t n, const Body& body, const Side& side) const
  {
#ifdef CGAL_LINKED_WITH_TBB
    if(m_arena && m_slots > 1)
    {
      isolated([&] {
        tbb::task_group group;
        group.run([&] {
          tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1), [&](const tbb::blocked_range<std::size_t>& range) {
            const int slot = tbb::this_task_arena::current_thread_index();
            for(std::size_t i = range.begin(); i != range.end(); ++i)
              body(i, slot);
          });
        });
        side();
        group.wait();
      });
      return;
    }
#endif
    for(std::size_t i = 0; i < n; ++i)
      body(i, 0);
    side();
  }

  /// Starts `job()` on a thread of the arena, if there is another one; else does nothing.
  void start_on_another_thread(std::function<void()> job) const
  {
#ifdef CGAL_LINKED_WITH_TBB
    if(m_arena && m_slots > 1)
      m_arena->enqueue(std::move(job));
#endif
    (void)job;
  }

private:
#ifdef CGAL_LINKED_WITH_TBB
  /// `work()` in the arena, its waits isolated: a thread that waits there for the others
  /// only takes up the tasks of `work`, never a side job (which would hold it up).
  template <class Work>
  void isolated(const Work& work) const
  {
    m_arena->execute([&] { tbb::this_task_arena::isolate(work); });
  }
#endif

  int m_slots = 1;
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::task_arena> m_arena;
#endif
};

/// A job that runs on another thread of a loop's arena while the calling thread goes on
/// with its loops, which then have one thread less until the job ends. `join()` waits for
/// it to end, or runs it on the calling thread if no thread has taken it up yet (always,
/// with one thread), and rethrows what it threw. The job runs once, whoever runs it; if
/// it is not joined, it is waited for if it has started and dropped if it has not.
class Side_job
{
public:
  Side_job(const Parallel_loop& loop, std::function<void()> job) : m_state(std::make_shared<State>())
  {
    m_state->job = std::move(job);
    std::shared_ptr<State> state = m_state; // the task may outlive this object
    loop.start_on_another_thread([state] { state->run_unless_taken(); });
  }
  Side_job(const Side_job&) = delete;
  Side_job& operator=(const Side_job&) = delete;
  ~Side_job()
  {
    if(m_state->taken.exchange(true))
      m_state->wait();
  }

  void join()
  {
    m_state->run_unless_taken();
    m_state->wait();
    if(m_state->error)
      std::rethrow_exception(std::exchange(m_state->error, nullptr));
  }

private:
  struct State
  {
    std::function<void()> job;
    std::atomic<bool> taken{false};
    std::mutex mutex;
    std::condition_variable ended_signal;
    bool ended = false;
    std::exception_ptr error;

    void run_unless_taken()
    {
      if(taken.exchange(true))
        return;
      try
      {
        job();
      }
      catch(...)
      {
        error = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mutex);
      ended = true;
      ended_signal.notify_all();
    }
    void wait()
    {
      std::unique_lock<std::mutex> lock(mutex);
      ended_signal.wait(lock, [this] { return ended; });
    }
  };
  std::shared_ptr<State> m_state;
};

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_PARALLEL_LOOP_H
