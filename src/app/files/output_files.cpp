#include "app/files/output_files.h"

#include "app/cli/cli_args.h"
#include "app/files/temporary_files.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rotlab::app {

// A regular file's bytes written and synced beside it under a temporary name, waiting to be
// renamed onto it: the step both ways of writing share.
struct OutputTransaction::Staged {
    std::string temporary;
    std::string target;  // the path resolved through its links
    std::string name;    // the path as given, quoted for a message
    bool targetExisted = false;
    int slot = -1;  // its registration (app/files/temporary_files.h)
};

namespace {

std::string errnoText(int error) { return std::strerror(error); }

// A temporary name beside `path` that no other writer (thread or process) picks.
std::string temporaryPathBeside(const std::filesystem::path& path) {
    static std::atomic<unsigned> counter{0};
    const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
    return (folder / ("." + path.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                      std::to_string(counter++)))
        .string();
}

// Writes all of `bytes` to `fd`; false with errno set on failure.
bool writeAll(int fd, const std::string& bytes) {
    for (std::size_t written = 0; written < bytes.size();) {
        const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return false;
        if (n == 0) {  // a device that takes nothing more
            errno = ENOSPC;
            return false;
        }
        written += static_cast<std::size_t>(n);
    }
    return true;
}

// The path a write to `path` lands on: `path` itself, or, when it is a symbolic link, the
// end of its chain of links (relative targets are relative to the link's folder). A link
// pointing nowhere yet resolves to the file it names, which the write then creates.
std::string resolveLinks(const std::string& path, const std::string& name) {
    std::filesystem::path current(path);
    for (int hop = 0; hop < 40; ++hop) {
        struct stat info {};
        if (::lstat(current.c_str(), &info) != 0 || !S_ISLNK(info.st_mode)) return current.string();
        std::error_code ec;
        const std::filesystem::path target = std::filesystem::read_symlink(current, ec);
        if (ec) throw UsageError("cannot write " + name + ": " + ec.message());
        current = target.is_absolute() ? target : current.parent_path() / target;
    }
    throw UsageError("cannot write " + name + ": " + errnoText(ELOOP));
}

// A path that exists and is not a regular file or a folder (a device such as /dev/null, a
// FIFO): written in place, as a shell's `>` would; it is never replaced by a regular file.
void writeInPlace(const std::string& path, const std::string& name, const std::string& bytes) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) throw UsageError("cannot write " + name + ": " + errnoText(errno));
    if (!writeAll(fd, bytes)) {
        const int error = errno;
        ::close(fd);
        throw UsageError("cannot write " + name + ": " + errnoText(error));
    }
    if (::close(fd) != 0 && errno != EINTR)
        throw UsageError("cannot write " + name + ": " + errnoText(errno));
}

// Unlinks a staged temporary and ends its registration.
void discard(const OutputTransaction::Staged& s) {
    ::unlink(s.temporary.c_str());
    unregisterTemporaryFile(s.slot);
}

// Writes `bytes` for `path`: at once when it is "-" (standard output), a device or a FIFO
// (nothing to rename: nullopt), else into a temporary file beside the file `path` resolves
// to, complete and synced, registered for removal on a signal. UsageError naming `path` and
// the reason; no temporary is left then.
std::optional<OutputTransaction::Staged> stage(const std::string& path, const std::string& bytes) {
    const std::string name = quotedForMessage(path);
    if (path == "-") {
        if (!writeAll(STDOUT_FILENO, bytes))
            throw UsageError("cannot write to standard output: " + errnoText(errno));
        return std::nullopt;
    }
    if (path.empty() || !std::filesystem::path(path).has_filename())
        throw UsageError("cannot write " + name + ": not a file name");
    // Through symbolic links: the file a link points to gets the bytes (atomically, beside
    // it); the link itself stays a link.
    const std::string resolved = resolveLinks(path, name);
    struct stat info {};
    const bool exists = ::stat(resolved.c_str(), &info) == 0;
    if (exists && S_ISDIR(info.st_mode)) throw UsageError("cannot write " + name + ": is a directory");
    if (exists && !S_ISREG(info.st_mode)) {
        writeInPlace(resolved, name, bytes);
        return std::nullopt;
    }
    const std::filesystem::path target(resolved);
    if (!target.has_filename()) throw UsageError("cannot write " + name + ": not a file name");

    OutputTransaction::Staged s{"", resolved, name, exists, -1};
    int fd = -1;
    for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
        s.temporary = temporaryPathBeside(target);
        // Registered first (removed if a signal ends the run): a signal may come as it appears.
        s.slot = registerTemporaryFile(s.temporary);
        fd = ::open(s.temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) break;
        const int error = errno;
        unregisterTemporaryFile(s.slot);
        errno = error;
        if (error != EEXIST) break;
    }
    if (fd < 0) throw UsageError("cannot write " + name + ": " + errnoText(errno));

    // From here on a failure removes the temporary file, so nothing is left behind.
    const auto abandon = [&](int error) {
        if (fd >= 0) ::close(fd);
        discard(s);
        throw UsageError("cannot write " + name + ": " + errnoText(error));
    };
    if (!writeAll(fd, bytes)) abandon(errno);
    if (::fsync(fd) != 0) abandon(errno);
    const int closed = ::close(fd);
    fd = -1;
    if (closed != 0) abandon(errno);
    return s;
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::string& bytes) {
    const std::optional<OutputTransaction::Staged> s = stage(path, bytes);
    if (!s) return;
    if (std::rename(s->temporary.c_str(), s->target.c_str()) != 0) {
        const int error = errno;
        discard(*s);
        throw UsageError("cannot write " + s->name + ": " + errnoText(error));
    }
    unregisterTemporaryFile(s->slot);
}

OutputTransaction::OutputTransaction() = default;

OutputTransaction::~OutputTransaction() { dropStaged(); }

void OutputTransaction::dropStaged() {
    for (const Staged& s : staged_) discard(s);
    staged_.clear();
}

void OutputTransaction::write(const std::string& path, const std::string& bytes) {
    std::optional<Staged> s = stage(path, bytes);
    if (s) staged_.push_back(std::move(*s));
}

void OutputTransaction::commit() {
    // A signal during the renames removes what is renamed so far, too (the files this
    // commit created: each slot is pointed at its final name) and what is still staged.
    std::vector<int> renamed;
    const std::size_t createdBefore = created_.size();
    for (std::size_t i = 0; i < staged_.size(); ++i) {
        const Staged& s = staged_[i];
        if (std::rename(s.temporary.c_str(), s.target.c_str()) != 0) {
            const int error = errno;
            const std::string target = s.target;
            staged_.erase(staged_.begin(), staged_.begin() + static_cast<std::ptrdiff_t>(i));
            dropStaged();
            // All or nothing: what this commit brought into existence goes again.
            for (std::size_t c = createdBefore; c < created_.size(); ++c) ::unlink(created_[c].c_str());
            created_.resize(createdBefore);
            for (const int slot : renamed) unregisterTemporaryFile(slot);
            throw UsageError("cannot write " + quotedForMessage(target) + ": " + std::strerror(error));
        }
        if (s.targetExisted) {
            unregisterTemporaryFile(s.slot);
        } else {
            retargetTemporaryFile(s.slot, s.target);
            renamed.push_back(s.slot);
            created_.push_back(s.target);
        }
    }
    staged_.clear();
    for (const int slot : renamed) unregisterTemporaryFile(slot);
}

}  // namespace rotlab::app
