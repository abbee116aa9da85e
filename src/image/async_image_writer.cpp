#include "image/async_image_writer.h"

#include <stdexcept>
#include <utility>

namespace flypath::image {

namespace {

void writeJob(const ImageWriteJob& job) {
  writeImage(job.path, job.film, job.options, job.metadata);
}

}  // namespace

AsyncImageWriter::AsyncImageWriter(std::size_t capacity, WriteFunction write)
    : capacity_(capacity), write_(write ? std::move(write) : WriteFunction(writeJob)) {
  if (capacity_ == 0) throw std::invalid_argument("AsyncImageWriter: the capacity must be > 0");
  worker_ = std::thread([this] { run(); });
}

AsyncImageWriter::~AsyncImageWriter() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void AsyncImageWriter::submit(ImageWriteJob job) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (finished_ || closing_) throw std::logic_error("AsyncImageWriter: submit() after finish()");
  changed_.wait(lock, [&] { return error_ || queue_.size() < capacity_; });
  if (error_) std::rethrow_exception(error_);
  queue_.push_back(std::move(job));
  lock.unlock();
  changed_.notify_all();
}

void AsyncImageWriter::finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  finished_ = true;
  if (error_) std::rethrow_exception(error_);
}

std::size_t AsyncImageWriter::framesWritten() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return written_;
}

std::vector<float> AsyncImageWriter::reusablePixels() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (spare_.empty()) return {};
  std::vector<float> pixels = std::move(spare_.back());
  spare_.pop_back();
  return pixels;
}

void AsyncImageWriter::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
    if (queue_.empty()) return;  // closing, and everything is written
    std::exception_ptr error;
    std::vector<float> pixels;
    {
      ImageWriteJob job = std::move(queue_.front());
      queue_.pop_front();
      lock.unlock();
      changed_.notify_all();  // room in the queue
      try {
        write_(job);
      } catch (...) {
        error = std::current_exception();
      }
      pixels = std::move(job.film.pixels);
    }  // the rest of the frame's memory is released outside the lock

    lock.lock();
    if (error) {
      error_ = error;
      queue_.clear();
    } else {
      ++written_;
      if (!pixels.empty() && spare_.size() <= capacity_) spare_.push_back(std::move(pixels));
    }
    lock.unlock();
    changed_.notify_all();
    lock.lock();
  }
}

}  // namespace flypath::image
