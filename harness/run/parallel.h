// Work spread over threads where it is independent: seeds and variants of a run, combinations of a
// sweep, variants of a replay. Every result goes to a slot chosen by the caller (its index), never
// to "whichever finished first", so the outputs do not depend on the number of threads; each
// localizer still runs on one thread at a time.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace hallway::harness {

// --jobs default: the machine's cores (at least 1).
int default_jobs();

// A pool of `jobs` workers (the calling thread is one of them, inside wait()). Tasks may push more
// tasks; urgent ones run before those already queued (a run's variant tasks before the next
// seed's simulation, so recorded readings are freed soon). Tasks must not throw: record the
// exception in the task's slot (see run_indexed).
class WorkQueue {
 public:
  explicit WorkQueue(int jobs);
  ~WorkQueue();
  WorkQueue(const WorkQueue&) = delete;
  WorkQueue& operator=(const WorkQueue&) = delete;

  void push(std::function<void()> task, bool urgent = false);
  // Runs tasks until every task pushed (also by tasks) has finished.
  void wait();

 private:
  void work(bool until_idle);

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> tasks_;
  std::size_t running_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

// task(i) for i in [0, n) on up to `jobs` threads. When tasks throw, the exception of the lowest
// index is rethrown once all have stopped (tasks not started yet are skipped).
void run_indexed(std::size_t n, int jobs, const std::function<void(std::size_t)>& task);

// Keeps the first failure by index among tasks that run concurrently.
class FirstError {
 public:
  void record(std::size_t index, std::exception_ptr error);
  bool any() const;
  void rethrow() const;  // when any

 private:
  mutable std::mutex mutex_;
  std::size_t index_ = 0;
  std::exception_ptr error_;
};

}  // namespace hallway::harness
