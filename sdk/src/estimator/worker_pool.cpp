#include "estimator/worker_pool.hpp"

namespace sextant::estimator {

WorkerPool::WorkerPool(std::size_t threads) {
  const std::size_t workers = threads > 1 ? threads - 1 : 0;
  errors_.resize(workers + 1);
  workers_.reserve(workers);
  for (std::size_t i = 0; i < workers; ++i) workers_.emplace_back([this] { WorkerLoop(); });
}

WorkerPool::~WorkerPool() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void WorkerPool::Run(std::size_t tasks, const std::function<void(std::size_t)>& task) {
  if (tasks == 0) return;
  if (tasks > size()) tasks = size();
  for (std::exception_ptr& e : errors_) e = nullptr;
  std::unique_lock<std::mutex> lock(mutex_);
  task_ = &task;
  tasks_ = tasks;
  next_ = 0;
  ++generation_;
  if (!workers_.empty() && tasks > 1) {
    lock.unlock();
    wake_.notify_all();
    lock.lock();
  }
  RunClaimed(lock);
  // Every task is claimed; wait only for those a worker is still running.
  done_.wait(lock, [this] { return running_ == 0; });
  task_ = nullptr;
  lock.unlock();
  for (const std::exception_ptr& e : errors_) {
    if (e) std::rethrow_exception(e);
  }
}

void WorkerPool::RunClaimed(std::unique_lock<std::mutex>& lock) {
  while (next_ < tasks_) {
    const std::size_t t = next_++;
    ++running_;
    const std::function<void(std::size_t)>& task = *task_;
    lock.unlock();
    try {
      task(t);
    } catch (...) {
      errors_[t] = std::current_exception();  // its own slot: no lock needed
    }
    lock.lock();
    --running_;
  }
}

void WorkerPool::WorkerLoop() {
  std::size_t seen = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
    if (stop_) return;
    seen = generation_;  // a job already over has next_ == tasks_: nothing is claimed
    RunClaimed(lock);
    if (running_ == 0) done_.notify_one();  // under the lock: the caller cannot miss it
  }
}

}  // namespace sextant::estimator
