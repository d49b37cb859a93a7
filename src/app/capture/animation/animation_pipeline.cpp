// The encoder pipeline (writeAnimation, animation_writer.h): the writer's addFrame on a
// thread of its own beside the rendering, and the times ROTLAB_CAPTURE_TIMES asks for.
#include "app/capture/animation/animation_writer.h"

#include <time.h>

#include <array>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

namespace rotlab::app {
namespace {

struct Times {
    double wall = 0.0, cpu = 0.0;
};
double seconds(clockid_t clock) {
    timespec t{};
    ::clock_gettime(clock, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// The writer's addFrame on a thread of its own, beside the rendering (which waits for
// llvmpipe most of a frame): each frame is copied into one of kBuffers buffers and handed
// over in order, so the writer sees exactly the frames, in the order, it would see called
// directly, and its output is the same bytes. A writer error is rethrown by the next push()
// or drain(); after one, the frames still queued are dropped.
class FramePipeline {
public:
    explicit FramePipeline(AnimationWriter& writer) : writer_(writer) {
        for (int i = 0; i < kBuffers; ++i) free_.push_back(i);
        thread_ = std::thread([this] { run(); });
    }
    ~FramePipeline() {  // not drained (an error on the way out): stop at once
        {
            const std::lock_guard lock(mutex_);
            closing_ = true;
            abandoned_ = true;
        }
        changed_.notify_all();
        if (thread_.joinable()) thread_.join();
    }
    FramePipeline(const FramePipeline&) = delete;
    FramePipeline& operator=(const FramePipeline&) = delete;

    void push(const render::RgbaView& frame) {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [&] { return !free_.empty() || error_; });
        if (error_) std::rethrow_exception(error_);
        const int slot = free_.front();
        free_.pop_front();
        lock.unlock();
        render::RgbaImage& copy = buffers_[static_cast<std::size_t>(slot)];
        if (copy.width != frame.width || copy.height != frame.height) {
            copy = render::RgbaImage(frame.width, frame.height);
        }
        const std::size_t rowBytes = 4 * static_cast<std::size_t>(frame.width);
        for (int y = 0; y < frame.height; ++y) {
            std::memcpy(copy.rgba.data() + y * rowBytes, frame.row(y), rowBytes);
        }
        lock.lock();
        full_.push_back(slot);
        lock.unlock();
        changed_.notify_all();
    }

    // Waits until the writer has every frame pushed; the writer's error, if any, is thrown.
    void drain() {
        {
            const std::lock_guard lock(mutex_);
            closing_ = true;
        }
        changed_.notify_all();
        thread_.join();
        if (error_) std::rethrow_exception(error_);
    }

    // The writer thread's CPU time (after drain()).
    double cpuSeconds() const { return cpuSeconds_; }

private:
    static constexpr int kBuffers = 3;

    void run() {
        while (true) {
            std::unique_lock lock(mutex_);
            changed_.wait(lock, [&] { return !full_.empty() || closing_; });
            if (abandoned_ || (full_.empty() && closing_)) break;
            const int slot = full_.front();
            full_.pop_front();
            const bool failed = error_ != nullptr;
            lock.unlock();
            if (!failed) {
                try {
                    writer_.addFrame(render::view(buffers_[static_cast<std::size_t>(slot)]));
                } catch (...) {
                    lock.lock();
                    error_ = std::current_exception();
                    lock.unlock();
                }
            }
            lock.lock();
            free_.push_back(slot);
            lock.unlock();
            changed_.notify_all();
        }
        cpuSeconds_ = seconds(CLOCK_THREAD_CPUTIME_ID);
    }

    AnimationWriter& writer_;
    std::array<render::RgbaImage, kBuffers> buffers_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<int> free_, full_;  // buffer numbers: free, and waiting for the writer in order
    bool closing_ = false, abandoned_ = false;
    std::exception_ptr error_;
    double cpuSeconds_ = 0.0;
    std::thread thread_;
};

}  // namespace

void writeAnimation(AnimationWriter& writer, const std::vector<double>& alphas,
                    const std::function<render::RgbaView(double alpha)>& render) {
    const char* timesWanted = std::getenv("ROTLAB_CAPTURE_TIMES");
    const bool renderOnly = timesWanted != nullptr && std::strcmp(timesWanted, "render-only") == 0;
    const Times start{seconds(CLOCK_MONOTONIC), seconds(CLOCK_PROCESS_CPUTIME_ID)};
    double renderWall = 0.0, mainEncodingCpu = 0.0;
    int width = 0, height = 0;
    double workerCpu = 0.0;
    {
        std::optional<FramePipeline> pipeline;
        if (!renderOnly) pipeline.emplace(writer);
        for (const double alpha : alphas) {
            const double before = seconds(CLOCK_MONOTONIC);
            const render::RgbaView picture = render(alpha);
            renderWall += seconds(CLOCK_MONOTONIC) - before;
            const double handing = seconds(CLOCK_THREAD_CPUTIME_ID);
            if (pipeline) pipeline->push(picture);
            mainEncodingCpu += seconds(CLOCK_THREAD_CPUTIME_ID) - handing;
            width = picture.width;
            height = picture.height;
        }
        const double finishing = seconds(CLOCK_THREAD_CPUTIME_ID);
        if (pipeline) {
            pipeline->drain();
            workerCpu = pipeline->cpuSeconds();
            writer.finish();
        }
        mainEncodingCpu += seconds(CLOCK_THREAD_CPUTIME_ID) - finishing;
    }
    if (timesWanted != nullptr) {
        const double wall = seconds(CLOCK_MONOTONIC) - start.wall;
        const double cpu = seconds(CLOCK_PROCESS_CPUTIME_ID) - start.cpu;
        const double encodingCpu = mainEncodingCpu + workerCpu;
        std::fprintf(stderr,
                     "capture: %zu frames %dx%d: render %.3f s (cpu %.3f s), encode %.3f s "
                     "(cpu %.3f s)%s\n",
                     alphas.size(), width, height, renderWall, cpu - encodingCpu,
                     wall - renderWall, encodingCpu,
                     renderOnly ? "; render only: nothing encoded, no file written" : "");
    }
}

}  // namespace rotlab::app
