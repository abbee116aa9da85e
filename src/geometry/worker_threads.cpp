#include "geometry/worker_threads.h"

#include <atomic>
#include <chrono>
#include <thread>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace flypath::geometry {

struct WorkerThreads::Impl {
  explicit Impl(int threads) : arena(threads > 0 ? threads : tbb::task_arena::automatic) {}
  tbb::task_arena arena;
};

WorkerThreads::WorkerThreads(int threads) : impl_(std::make_unique<Impl>(threads)) {}

WorkerThreads::~WorkerThreads() = default;

int WorkerThreads::count() const {
  return impl_->arena.max_concurrency();
}

void WorkerThreads::start() {
  const int wanted = count();
  if (wanted <= 1) return;
  // One task per thread, each waiting until all have begun (or the deadline passed: on a
  // busy machine a worker may not be scheduled soon, and then it starts when it is).
  std::atomic<int> begun{0};
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(50);
  impl_->arena.execute([&] {
    tbb::parallel_for(0, wanted, 1, [&](int) {
      begun.fetch_add(1);
      while (begun.load() < wanted && std::chrono::steady_clock::now() < deadline)
        std::this_thread::yield();
    });
  });
}

void WorkerThreads::run(const std::function<void()>& work) {
  impl_->arena.execute(work);
}

int currentConcurrency() {
  return tbb::this_task_arena::max_concurrency();
}

void parallelRanges(std::size_t count, std::size_t grain,
                    const std::function<void(std::size_t begin, std::size_t end)>& body) {
  if (count == 0) return;
  if (count <= grain) {
    body(0, count);
    return;
  }
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, count, grain),
      [&](const tbb::blocked_range<std::size_t>& range) { body(range.begin(), range.end()); });
}

std::size_t parallelFindFirst(
    std::size_t count, std::size_t grain,
    const std::function<std::size_t(std::size_t begin, std::size_t end)>& search) {
  if (count <= grain) return search(0, count);
  std::atomic<std::size_t> first{count};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, grain),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      if (range.begin() >= first.load(std::memory_order_relaxed)) return;
                      const std::size_t found = search(range.begin(), range.end());
                      if (found >= range.end()) return;
                      std::size_t seen = first.load();
                      while (found < seen && !first.compare_exchange_weak(seen, found)) {
                      }
                    });
  return first.load();
}

}  // namespace flypath::geometry
