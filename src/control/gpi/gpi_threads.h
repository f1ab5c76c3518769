// The threads of the GPI solver: a fixed pool that runs one task on every
// thread at a time, and a barrier for the short phases inside a task. The
// solver gives every thread a fixed share of the work, so what each thread
// computes does not depend on scheduling.
#ifndef SAFETRACK_SRC_CONTROL_GPI_GPI_THREADS_H_
#define SAFETRACK_SRC_CONTROL_GPI_GPI_THREADS_H_

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace safetrack {

// Run(task) calls task(t) for t = 0 ... count - 1, t = 0 on the calling
// thread, and returns when all have finished.
class WorkerPool {
 public:
  explicit WorkerPool(int count);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int count() const { return count_; }
  void Run(const std::function<void(int)>& task);

 private:
  void Loop(int t);

  int count_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(int)>* task_ = nullptr;
  int pending_ = 0;
  std::uint64_t generation_ = 0;
  bool stop_ = false;
};

// Wait() returns once all `count` threads have called it; it spins briefly,
// then yields. The phases it separates (the backup and smoothing of one
// layer) take microseconds, less than a blocking wait would cost. What a
// thread wrote before Wait() is visible to every thread after it.
class SpinBarrier {
 public:
  explicit SpinBarrier(int count) : count_(count) {}
  void Wait();

 private:
  const int count_;
  std::atomic<int> arrived_{0};
  std::atomic<int> generation_{0};
};

}  // namespace safetrack

#endif  // SAFETRACK_SRC_CONTROL_GPI_GPI_THREADS_H_
