// The MP4 writer (animation_formats.h): raw RGBA piped to `ffmpeg -c:v libx264` (H.264,
// yuv420p, +faststart), which writes a file without a name that finish() reads back and
// stages; and ffmpegOnPath.
#include "app/capture/animation/animation_formats.h"

#include "app/cli/cli_args.h"
#include "app/files/temporary_files.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

extern char** environ;

namespace rotlab::app {
namespace {

// ffmpeg's output: a file without a name in the target's folder (O_TMPFILE; where the file
// system has none, a name unlinked at once), which ffmpeg writes as /dev/fd/3 (it reopens
// that path to move the index to the front) and capture reads back. So whenever the run ends,
// even killed, nothing of it is left in the folder, and ffmpeg cannot create a file there.
class UnnamedFile {
public:
    explicit UnnamedFile(const std::string& beside) {
        const std::filesystem::path target(beside);
        const std::string folder = target.has_parent_path() ? target.parent_path().string() : ".";
        fd_ = ::open(folder.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
        if (fd_ < 0 && (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL)) {
            const std::string name =
                (std::filesystem::path(folder) /
                 ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-ffmpeg"))
                    .string();
            const int slot = registerTemporaryFile(name);  // for the moment it has a name
            fd_ = ::open(name.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
            if (fd_ >= 0) ::unlink(name.c_str());
            unregisterTemporaryFile(slot);
        }
        if (fd_ < 0) {
            throw UsageError("capture: cannot write " + quotedForMessage(beside) + ": " +
                             std::strerror(errno));
        }
    }
    ~UnnamedFile() { ::close(fd_); }
    UnnamedFile(const UnnamedFile&) = delete;
    UnnamedFile& operator=(const UnnamedFile&) = delete;

    int fd() const { return fd_; }
    // Its bytes; false with errno set when they cannot be read.
    bool read(std::string& bytes) const {
        bytes.clear();
        char buffer[1 << 16];
        for (off_t at = 0;;) {
            const ssize_t n = ::pread(fd_, buffer, sizeof buffer, at);
            if (n < 0 && errno == EINTR) continue;
            if (n < 0) return false;
            if (n == 0) return true;
            bytes.append(buffer, static_cast<std::size_t>(n));
            at += n;
        }
    }

private:
    int fd_ = -1;
};

class Mp4Writer final : public AnimationWriter {
public:
    Mp4Writer(std::string path, const AnimationSettings& settings, OutputTransaction& outputs)
        : path_(std::move(path)), settings_(settings), outputs_(outputs),
          scratch_(checkedFfmpeg(path_)) {
        int pipeFds[2];
        if (::pipe2(pipeFds, O_CLOEXEC) != 0) fail(std::strerror(errno));
        char rate[32], size[32];
        std::snprintf(rate, sizeof rate, "%.6g", settings.fps);
        std::snprintf(size, sizeof size, "%dx%d", settings.width, settings.height);
        // rgb0: the fourth byte is ignored (frames are opaque). yuv420p (what players expect)
        // needs even sides: pad by a pixel when odd.
        std::vector<std::string> args = {
            "ffmpeg", "-nostdin", "-hide_banner", "-loglevel", "error", "-y",
            "-f", "rawvideo", "-pix_fmt", "rgb0", "-s", size, "-r", rate, "-i", "pipe:0",
            "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-preset", "medium",
            "-crf", "18", "-pix_fmt", "yuv420p", "-movflags", "+faststart",
            "-fflags", "+bitexact", "-flags:v", "+bitexact", "-f", "mp4", "/dev/fd/3"};
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_adddup2(&actions, pipeFds[0], 0);
        posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
        posix_spawn_file_actions_adddup2(&actions, scratch_.fd(), 3);
        // ffmpeg's own messages go to memory: rotlab prints one line naming the user's path
        // (ffmpeg's name /dev/fd/3 means nothing to them). Without memfd they pass through.
        errors_ = ::memfd_create("rotlab-ffmpeg-stderr", MFD_CLOEXEC);
        if (errors_ >= 0) posix_spawn_file_actions_adddup2(&actions, errors_, 2);
        const int spawned = posix_spawnp(&pid_, "ffmpeg", &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        ::close(pipeFds[0]);
        if (spawned != 0) {
            ::close(pipeFds[1]);
            if (errors_ >= 0) ::close(errors_);  // (no destructor after a throwing constructor)
            pid_ = -1;
            fail(std::strerror(spawned));
        }
        pipe_ = pipeFds[1];
        // A dead ffmpeg shows as EPIPE from write(), not as a signal that kills capture
        // before it can clean up.
        ::signal(SIGPIPE, SIG_IGN);
    }

    ~Mp4Writer() override {
        if (pid_ > 0) {  // not finished: stop ffmpeg
            closePipe();
            ::kill(pid_, SIGTERM);
            waitForFfmpeg();
        }
        if (errors_ >= 0) ::close(errors_);
    }

    void addFrame(const render::RgbaView& frame) override {
        checkFrameSize(frame, settings_);
        const std::size_t rowBytes = 4 * static_cast<std::size_t>(frame.width);
        for (int y = 0; y < frame.height; ++y) {
            const char* bytes = reinterpret_cast<const char*>(frame.row(y));
            for (std::size_t written = 0; written < rowBytes;) {
                const ssize_t n = ::write(pipe_, bytes + written, rowBytes - written);
                if (n < 0 && errno == EINTR) continue;
                if (n < 0) {
                    waitForFfmpeg();
                    fail("ffmpeg stopped early" + ffmpegSays());
                }
                written += static_cast<std::size_t>(n);
            }
        }
    }

    void finish() override {
        closePipe();
        const int status = waitForFfmpeg();
        // At -loglevel error anything ffmpeg prints is an error, even when it exits 0 (it
        // does when the trailer cannot be written: a full disk, a file-size limit).
        const std::string says = ffmpegSays();
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !says.empty()) fail("ffmpeg failed" + says);
        std::string bytes;
        if (!scratch_.read(bytes)) fail(std::strerror(errno));
        if (bytes.empty()) fail("ffmpeg wrote nothing");
        outputs_.write(path_, bytes);
    }

private:
    void closePipe() {
        if (pipe_ >= 0) ::close(pipe_);
        pipe_ = -1;
    }
    int waitForFfmpeg() {
        int status = 0;
        if (pid_ > 0) {
            while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
            }
        }
        pid_ = -1;
        return status;
    }
    // `path`, once ffmpeg is known to be there.
    static const std::string& checkedFfmpeg(const std::string& path) {
        if (!ffmpegOnPath()) {
            throw UsageError("capture -o " + quotedForMessage(path) +
                             ": MP4 needs ffmpeg, which is not on PATH (Debian: apt install ffmpeg)");
        }
        return path;
    }
    // ": <ffmpeg's first line>" with its name for the output (/dev/fd/3) replaced by the
    // user's path, at most kMaxSaid bytes; "" when ffmpeg printed nothing.
    std::string ffmpegSays() const {
        constexpr std::size_t kMaxSaid = 300;
        if (errors_ < 0) return "";
        char buffer[4096];
        const ssize_t n = ::pread(errors_, buffer, sizeof buffer, 0);
        if (n <= 0) return "";
        std::string_view text(buffer, static_cast<std::size_t>(n));
        while (!text.empty() && (text.front() == '\n' || text.front() == '\r')) text.remove_prefix(1);
        std::string line(text.substr(0, text.find_first_of("\r\n")));
        if (line.empty()) return "";
        for (std::size_t at; (at = line.find("/dev/fd/3")) != std::string::npos;) {
            line.replace(at, 9, quotedForMessage(path_));
        }
        if (line.size() > kMaxSaid) line = line.substr(0, kMaxSaid) + "...";
        return ": " + line;
    }
    [[noreturn]] void fail(const std::string& why) const {
        throw UsageError("capture: cannot write " + quotedForMessage(path_) + " as MP4: " + why);
    }

    std::string path_;
    AnimationSettings settings_;
    OutputTransaction& outputs_;  // where finish() stages the file
    UnnamedFile scratch_;  // ffmpeg's output
    pid_t pid_ = -1;
    int pipe_ = -1;
    int errors_ = -1;  // ffmpeg's stderr (a memfd), or -1
};

}  // namespace

bool ffmpegOnPath() {
    const char* path = std::getenv("PATH");
    if (path == nullptr) return false;
    std::string_view rest(path);
    while (true) {
        const std::size_t colon = rest.find(':');
        const std::string_view folder = rest.substr(0, colon);
        const std::string candidate = (folder.empty() ? std::string(".") : std::string(folder)) + "/ffmpeg";
        if (::access(candidate.c_str(), X_OK) == 0 && !std::filesystem::is_directory(candidate)) {
            return true;
        }
        if (colon == std::string_view::npos) return false;
        rest.remove_prefix(colon + 1);
    }
}

std::unique_ptr<AnimationWriter> makeMp4Writer(const std::string& path, const AnimationSettings& settings,
                                               OutputTransaction& outputs) {
    return std::make_unique<Mp4Writer>(path, settings, outputs);
}

}  // namespace rotlab::app
