#include "harness/run/parallel.h"

#include <algorithm>
#include <atomic>

namespace hallway::harness {

int default_jobs() { return std::max(1, int(std::thread::hardware_concurrency())); }

WorkQueue::WorkQueue(int jobs) {
  for (int i = 1; i < jobs; ++i) threads_.emplace_back([this] { work(false); });
}

WorkQueue::~WorkQueue() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (auto& t : threads_) t.join();
}

void WorkQueue::push(std::function<void()> task, bool urgent) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (urgent)
      tasks_.push_front(std::move(task));
    else
      tasks_.push_back(std::move(task));
  }
  changed_.notify_all();
}

void WorkQueue::wait() { work(true); }

void WorkQueue::work(bool until_idle) {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [&] { return stopping_ || !tasks_.empty() || (until_idle && running_ == 0); });
    if (tasks_.empty()) {
      if (stopping_ || (until_idle && running_ == 0)) return;
      continue;
    }
    std::function<void()> task = std::move(tasks_.front());
    tasks_.pop_front();
    ++running_;
    lock.unlock();
    task();
    lock.lock();
    --running_;
    changed_.notify_all();
  }
}

void FirstError::record(std::size_t index, std::exception_ptr error) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!error_ || index < index_) {
    index_ = index;
    error_ = std::move(error);
  }
}

bool FirstError::any() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return bool(error_);
}

void FirstError::rethrow() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (error_) std::rethrow_exception(error_);
}

void run_indexed(std::size_t n, int jobs, const std::function<void(std::size_t)>& task) {
  FirstError error;
  {
    WorkQueue queue(std::max(1, std::min(jobs, int(n))));
    for (std::size_t i = 0; i < n; ++i)
      queue.push([&, i] {
        if (error.any()) return;
        try {
          task(i);
        } catch (...) {
          error.record(i, std::current_exception());
        }
      });
    queue.wait();
  }
  error.rethrow();
}

}  // namespace hallway::harness
