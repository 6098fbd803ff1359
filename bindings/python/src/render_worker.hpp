#pragma once

#include <pthread.h>

#include <condition_variable>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>

#include "rigforge/render/headless_context.hpp"
#include "rigforge/render/image.hpp"

namespace rigforge::python {

// The one thread of the process that renders. EGL keeps one display per process and an OpenGL context is
// current on one thread, while Python may call from any thread: so every picture is drawn on this thread,
// which creates the headless context on the first job and keeps it. Callers wait for their job (with the
// GIL released) and jobs run one at a time. The worker is never destroyed (a detached thread idle at
// interpreter exit touches nothing of Python); a child process made by fork() starts a fresh one.
class RenderWorker {
 public:
  using Job = std::function<Result<RgbaImage>()>;

  static RenderWorker& instance() {
    static const bool registered = [] {
      pthread_atfork(nullptr, nullptr, [] { current() = nullptr; });  // the old thread is gone in the child
      return true;
    }();
    static_cast<void>(registered);
    static std::mutex creation;
    std::lock_guard<std::mutex> lock(creation);
    if (current() == nullptr) current() = new RenderWorker();  // leaked on purpose, see above
    return *current();
  }

  // Runs `job` on the render thread with the headless context current and returns its result; an error
  // (kUnsupported) when no OpenGL 3.3 context can be made. Blocks the calling thread; release the GIL first.
  Result<RgbaImage> run(Job job) {
    std::lock_guard<std::mutex> oneAtATime(callers_);
    std::packaged_task<Result<RgbaImage>()> task([this, job = std::move(job)]() -> Result<RgbaImage> {
      if (!context_) {
        Result<std::unique_ptr<HeadlessContext>> context = HeadlessContext::create();
        if (!context) {
          Error error = context.error();
          error.message = "cannot render without OpenGL: " + error.message;
          return error;
        }
        context_ = std::move(*context);
      }
      return job();
    });
    std::future<Result<RgbaImage>> done = task.get_future();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      pending_ = std::move(task);
      hasPending_ = true;
    }
    wake_.notify_one();
    return done.get();
  }

  // GL_RENDERER and GL_VERSION of the context, creating it when needed; an error without OpenGL.
  Result<std::string> description() {
    std::string text;
    Result<RgbaImage> ran = run([&]() -> Result<RgbaImage> {
      text = context_->description();
      return RgbaImage{};
    });
    if (!ran) return ran.error();
    return text;
  }

 private:
  RenderWorker() {
    std::thread([this] { loop(); }).detach();
  }

  static RenderWorker*& current() {
    static RenderWorker* worker = nullptr;
    return worker;
  }

  void loop() {
    while (true) {
      std::packaged_task<Result<RgbaImage>()> task;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [this] { return hasPending_; });
        task = std::move(pending_);
        hasPending_ = false;
      }
      task();
    }
  }

  std::mutex callers_;  // one job at a time
  std::mutex mutex_;    // guards pending_
  std::condition_variable wake_;
  std::packaged_task<Result<RgbaImage>()> pending_;
  bool hasPending_ = false;
  std::unique_ptr<HeadlessContext> context_;  // used on the render thread only
};

}  // namespace rigforge::python
