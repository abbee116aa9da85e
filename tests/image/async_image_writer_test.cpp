#include "image/async_image_writer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "image/image_reader.h"
#include "image_test_support.h"

namespace flypath::image {
namespace {

using testing::TemporaryFolder;
using testing::testFilm;

ImageWriteJob job(const std::string& path, int frame, int width = 16, int height = 12) {
  ImageWriteJob j;
  j.path = path;
  j.film = testFilm(width, height);
  j.metadata.frame = frame;
  j.metadata.version = "test";
  return j;
}

// A gate the test opens; the fake writer counts jobs started and waits at the gate.
class Gate {
 public:
  void open() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      open_ = true;
    }
    changed_.notify_all();
  }
  void pass() {
    std::unique_lock<std::mutex> lock(mutex_);
    ++started_;
    changed_.notify_all();
    changed_.wait(lock, [&] { return open_; });
  }
  void waitForStarted(int count) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return started_ >= count; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  bool open_ = false;
  int started_ = 0;
};

TEST(AsyncImageWriter, WritesManyFramesCompletely) {
  TemporaryFolder folder;
  constexpr int kFrames = 24;
  {
    AsyncImageWriter writer;
    for (int f = 0; f < kFrames; ++f) {
      const char* extension = f % 3 == 0 ? ".exr" : (f % 3 == 1 ? ".png" : ".tif");
      writer.submit(job(folder.file("frame_" + std::to_string(f) + extension), f));
    }
    writer.finish();
    EXPECT_EQ(writer.framesWritten(), static_cast<size_t>(kFrames));
  }
  ASSERT_EQ(folder.entries().size(), static_cast<size_t>(kFrames));  // and no temporaries
  for (int f = 0; f < kFrames; ++f) {
    const char* extension = f % 3 == 0 ? ".exr" : (f % 3 == 1 ? ".png" : ".tif");
    const std::string path = folder.file("frame_" + std::to_string(f) + extension);
    EXPECT_TRUE(isCompleteImage(path, 16, 12, 4)) << path;
    if (f % 3 == 0) {
      EXPECT_EQ(testing::readBack(path, OIIO::TypeDesc::FLOAT)
                    .spec.get_int_attribute("flypath:frame", -1),
                f);
    }
  }
}

// The same bytes as writing in the calling thread (EXR headers carry a capture date, so the
// comparison is of PNGs).
TEST(AsyncImageWriter, WritesWhatWriteImageWrites) {
  TemporaryFolder folder;
  {
    AsyncImageWriter writer;
    for (int f = 0; f < 5; ++f)
      writer.submit(job(folder.file("async_" + std::to_string(f) + ".png"), f));
    writer.finish();
  }
  for (int f = 0; f < 5; ++f) {
    const ImageWriteJob j = job(folder.file("direct_" + std::to_string(f) + ".png"), f);
    writeImage(j.path, j.film, j.options, j.metadata);
    EXPECT_EQ(testing::fileContents(folder.file("async_" + std::to_string(f) + ".png")),
              testing::fileContents(j.path))
        << "frame=" << f;
  }
}

TEST(AsyncImageWriter, WritesInSubmissionOrderOnOneThread) {
  std::vector<int> order;
  std::vector<std::thread::id> threads;
  {
    AsyncImageWriter writer(2, [&](const ImageWriteJob& j) {
      order.push_back(j.metadata.frame);  // only the worker touches these
      threads.push_back(std::this_thread::get_id());
    });
    for (int f = 0; f < 50; ++f) writer.submit(job("unused.png", f, 1, 1));
    writer.finish();
  }
  std::vector<int> expected(50);
  for (int f = 0; f < 50; ++f) expected[static_cast<size_t>(f)] = f;
  EXPECT_EQ(order, expected);
  for (const std::thread::id& id : threads) {
    EXPECT_EQ(id, threads.front());
    EXPECT_NE(id, std::this_thread::get_id());
  }
}

TEST(AsyncImageWriter, AWorkerErrorSurfacesInFinish) {
  TemporaryFolder folder;
  AsyncImageWriter writer;
  writer.submit(job(folder.file("frame_0.png"), 0));
  const std::string bad = folder.file("missing/frame_1.png");
  writer.submit(job(bad, 1));
  try {
    writer.finish();
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), bad + ": error: cannot write the file: the folder " +
                                         folder.file("missing") + " does not exist");
  }
  EXPECT_THROW(writer.finish(), IoError);  // and again: the error stays
  EXPECT_EQ(writer.framesWritten(), 1u);
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"frame_0.png"});  // intact
}

TEST(AsyncImageWriter, AWorkerErrorSurfacesInTheNextSubmitAndDropsTheRest) {
  Gate gate;
  std::atomic<int> written{0};
  AsyncImageWriter writer(2, [&](const ImageWriteJob& j) {
    if (j.metadata.frame == 0) {
      gate.pass();
      throw IoError(SourceLoc{j.path, 0, 0}, "cannot write the file: disk full");
    }
    ++written;
  });
  writer.submit(job("frame_0.png", 0, 1, 1));
  gate.waitForStarted(1);
  writer.submit(job("frame_1.png", 1, 1, 1));  // both queued while frame 0 fails
  writer.submit(job("frame_2.png", 2, 1, 1));
  gate.open();
  // The worker records the error as soon as frame 0 returns; the submit after that throws.
  bool thrown = false;
  for (int attempt = 0; attempt < 1000 && !thrown; ++attempt) {
    try {
      writer.submit(job("frame_n.png", 100 + attempt, 1, 1));
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    } catch (const IoError& e) {
      EXPECT_STREQ(e.what(), "frame_0.png: error: cannot write the file: disk full");
      thrown = true;
    }
  }
  EXPECT_TRUE(thrown);
  EXPECT_THROW(writer.finish(), IoError);
  EXPECT_EQ(written.load(), 0);  // frames 1 and 2 were dropped
  EXPECT_EQ(writer.framesWritten(), 0u);
}

// With capacity 2 and the worker stuck on frame 0, frames 1 and 2 wait and frame 3 blocks.
TEST(AsyncImageWriter, SubmitBlocksWhileTheQueueIsFull) {
  Gate gate;
  AsyncImageWriter writer(2, [&](const ImageWriteJob&) { gate.pass(); });
  writer.submit(job("f.png", 0, 1, 1));
  gate.waitForStarted(1);
  writer.submit(job("f.png", 1, 1, 1));
  writer.submit(job("f.png", 2, 1, 1));
  std::atomic<bool> returned{false};
  std::thread producer([&] {
    writer.submit(job("f.png", 3, 1, 1));
    returned = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_FALSE(returned.load()) << "submit() returned with the queue full";
  gate.open();
  producer.join();
  EXPECT_TRUE(returned.load());
  writer.finish();
  EXPECT_EQ(writer.framesWritten(), 4u);
}

TEST(AsyncImageWriter, DestructorWritesWhatIsWaiting) {
  TemporaryFolder folder;
  {
    AsyncImageWriter writer;
    for (int f = 0; f < 6; ++f)
      writer.submit(job(folder.file("f" + std::to_string(f) + ".png"), f));
  }  // no finish()
  EXPECT_EQ(folder.entries().size(), 6u);
  for (int f = 0; f < 6; ++f)
    EXPECT_TRUE(isCompleteImage(folder.file("f" + std::to_string(f) + ".png"), 16, 12));
}

TEST(AsyncImageWriter, DestructorSwallowsAnError) {
  EXPECT_NO_THROW({
    AsyncImageWriter writer(1, [](const ImageWriteJob&) { throw std::runtime_error("boom"); });
    writer.submit(job("f.png", 0, 1, 1));
  });
}

TEST(AsyncImageWriter, HandsBackThePixelBuffersOfFramesWritten) {
  Gate gate;
  AsyncImageWriter writer(2, [&](const ImageWriteJob&) { gate.pass(); });
  std::vector<const float*> submitted;
  for (int f = 0; f < 3; ++f) {  // one being written, two waiting
    ImageWriteJob j = job("unused.exr", f, 4, 3);
    submitted.push_back(j.film.pixels.data());
    writer.submit(std::move(j));
    if (f == 0) gate.waitForStarted(1);
  }
  EXPECT_TRUE(writer.reusablePixels().empty());  // nothing written yet
  gate.open();
  for (int f = 3; f < 6; ++f) {
    ImageWriteJob j = job("unused.exr", f, 4, 3);
    submitted.push_back(j.film.pixels.data());
    writer.submit(std::move(j));
  }
  writer.finish();
  // At most capacity + 1 buffers are kept, each one of the frames' own (no copy), whole.
  std::vector<const float*> handedBack;
  for (std::vector<float> pixels = writer.reusablePixels(); !pixels.empty();
       pixels = writer.reusablePixels()) {
    EXPECT_EQ(pixels.size(), 4u * 3u * 4u);
    handedBack.push_back(pixels.data());
  }
  EXPECT_EQ(handedBack.size(), 3u);
  for (const float* p : handedBack)
    EXPECT_NE(std::find(submitted.begin(), submitted.end(), p), submitted.end());
}

TEST(AsyncImageWriter, KeepsNoBuffersOfFramesThatFailed) {
  AsyncImageWriter writer(1, [](const ImageWriteJob&) { throw std::runtime_error("boom"); });
  writer.submit(job("f.png", 0, 1, 1));
  EXPECT_THROW(writer.finish(), std::runtime_error);
  EXPECT_TRUE(writer.reusablePixels().empty());
}

TEST(AsyncImageWriter, MisuseIsALogicError) {
  EXPECT_THROW(AsyncImageWriter(0), std::invalid_argument);
  AsyncImageWriter writer(1, [](const ImageWriteJob&) {});
  writer.finish();
  writer.finish();  // idempotent
  EXPECT_THROW(writer.submit(job("f.png", 0, 1, 1)), std::logic_error);
}

}  // namespace
}  // namespace flypath::image
