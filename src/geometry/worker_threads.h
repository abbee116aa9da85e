#pragma once

// The threads geometry's parallel work runs on (tessellation over patches, the OBJ and PLY
// readers' chunks, the mesh checks): TBB underneath, hidden here, so that a command's
// --threads bounds all of it, and so that the threads can be started before anything else
// needs them (glibc lets no thread start while a dlopen runs: a thread asked for during the
// OpenImageIO module's 0.3 s load would wait for it).

#include <cstddef>
#include <functional>
#include <memory>

namespace flypath::geometry {

class WorkerThreads {
 public:
  // At most `threads` threads (the caller's included); 0: one per hardware thread.
  explicit WorkerThreads(int threads = 0);
  ~WorkerThreads();
  WorkerThreads(const WorkerThreads&) = delete;
  WorkerThreads& operator=(const WorkerThreads&) = delete;

  // How many threads run() uses at most.
  int count() const;

  // Starts the pool's threads now and waits (at most 50 ms) until each has run a task, so
  // that later parallel work finds them running instead of creating them.
  void start();

  // Runs `work` on the calling thread with its parallel parts (tbb::parallel_for inside
  // geometry, Embree's BVH build) on at most count() threads.
  void run(const std::function<void()>& work);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The number of threads the parallel work of the calling context may use: the count of the
// WorkerThreads whose run() it is in, else one per hardware thread.
int currentConcurrency();

// Runs body(begin, end) over [0, count) cut into ranges of about `grain` items, in parallel on
// the threads of the calling context; returns when all are done. Each item's result must
// depend on the item alone (so that it does not depend on the thread count).
void parallelRanges(std::size_t count, std::size_t grain,
                    const std::function<void(std::size_t begin, std::size_t end)>& body);

// The first item of [0, count) that `search` finds, or `count`: search(begin, end) returns the
// first match in [begin, end), or `end`. The smallest such index whatever the thread count
// (ranges beyond a match already found are skipped).
std::size_t parallelFindFirst(
    std::size_t count, std::size_t grain,
    const std::function<std::size_t(std::size_t begin, std::size_t end)>& search);

}  // namespace flypath::geometry
