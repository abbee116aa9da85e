// geometry::WorkerThreads bounds every parallel part of building a scene (a render's
// --threads): the tessellation's patches, the mesh readers' chunks, the mesh checks. These
// tests prove the bound holds where the work runs (the threads seen inside it), that the
// results do not depend on it, and that the parallel search finds the first match.

#include "geometry/worker_threads.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <random>
#include <set>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "geometry/mesh_file_text.h"
#include "geometry/surface_tessellator.h"
#include "geometry_test_support.h"

namespace flypath::geometry {
namespace {

TEST(WorkerThreads, CountIsTheBoundAndZeroIsEveryCore) {
  EXPECT_EQ(WorkerThreads(1).count(), 1);
  EXPECT_EQ(WorkerThreads(3).count(), 3);
  EXPECT_EQ(WorkerThreads(0).count(), int(std::max(1u, std::thread::hardware_concurrency())));
  int inside = 0;
  WorkerThreads(3).run([&] { inside = currentConcurrency(); });
  EXPECT_EQ(inside, 3);
}

// 64 patches: unbounded, they spread over the machine's threads; with one thread all of them
// run on the caller's, and the mesh is the same bit for bit.
TEST(WorkerThreads, OneThreadTessellatesEveryPatchOnOneThread) {
  const std::vector<spline::NurbsSurface> patches = test::randomQuilt(8, 8, 42, 0.2, false, false);
  TessellationOptions options;
  options.tolerance = 1e-3;
  Tessellation one, bounded3, all;
  WorkerThreads single(1);
  single.start();
  single.run([&] { one = tessellate(patches, options, "quilt"); });
  EXPECT_EQ(one.threads, 1);
  WorkerThreads three(3);
  three.run([&] { bounded3 = tessellate(patches, options, "quilt"); });
  EXPECT_GE(bounded3.threads, 1);
  EXPECT_LE(bounded3.threads, 3);
  all = tessellate(patches, options, "quilt");
  EXPECT_GE(all.threads, 1);
  EXPECT_LE(all.threads, int(std::max(1u, std::thread::hardware_concurrency())));
  for (const Tessellation* other : {&bounded3, &all}) {
    EXPECT_EQ(other->mesh.positions, one.mesh.positions);
    EXPECT_EQ(other->mesh.triangles, one.mesh.triangles);
    EXPECT_EQ(other->mesh.normals, one.mesh.normals);
  }
}

// The OBJ and PLY readers' chunks (mesh_text::parallelFor) run on the bounded threads too, and
// are cut by the bound (four per thread).
TEST(WorkerThreads, TheReadersChunksRunOnTheBoundedThreads) {
  for (int threads : {1, 2}) {
    std::mutex lock;
    std::set<std::thread::id> seen;
    std::size_t chunks = 0;
    WorkerThreads workers(threads);
    workers.start();
    workers.run([&] {
      chunks = mesh_text::chunkCountFor(std::size_t(64) << 20);
      mesh_text::parallelFor(256, [&](std::size_t) {
        // Long enough that an unbounded pool would spread the pieces.
        const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(200);
        while (std::chrono::steady_clock::now() < until) {
        }
        std::lock_guard<std::mutex> guard(lock);
        seen.insert(std::this_thread::get_id());
      });
    });
    EXPECT_LE(int(seen.size()), threads) << threads << " threads";
    EXPECT_EQ(chunks, std::size_t(4 * threads));
  }
}

TEST(WorkerThreads, ParallelFindFirstFindsTheSmallestIndex) {
  std::mt19937 random(7);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t count = std::uniform_int_distribution<std::size_t>(0, 100000)(random);
    std::vector<unsigned char> marked(count, 0);
    const int marks = std::uniform_int_distribution<int>(0, 5)(random);
    for (int m = 0; m < marks && count > 0; ++m)
      marked[std::uniform_int_distribution<std::size_t>(0, count - 1)(random)] = 1;
    const std::size_t expected =
        std::size_t(std::find(marked.begin(), marked.end(), 1) - marked.begin());
    const auto search = [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
        if (marked[i]) return i;
      return end;
    };
    for (int threads : {1, 2, 4}) {
      std::size_t found = 0;
      WorkerThreads(threads).run([&] { found = parallelFindFirst(count, 97, search); });
      EXPECT_EQ(found, expected) << "count " << count << ", " << threads << " threads";
    }
  }
}

TEST(WorkerThreads, ParallelRangesCoverEveryItemOnce) {
  for (std::size_t count :
       {std::size_t(0), std::size_t(1), std::size_t(1000), std::size_t(123457)}) {
    std::vector<std::atomic<int>> hits(count);
    WorkerThreads(2).run([&] {
      parallelRanges(count, 100, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) hits[i].fetch_add(1);
      });
    });
    for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(hits[i].load(), 1) << i << " of " << count;
  }
}

}  // namespace
}  // namespace flypath::geometry
