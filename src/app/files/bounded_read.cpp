#include "app/files/bounded_read.h"

#include "app/cli/cli_args.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <functional>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rotlab::app {

std::string_view withoutUtf8Bom(std::string_view text) {
    if (text.starts_with(kUtf8Bom)) text.remove_prefix(kUtf8Bom.size());
    return text;
}

namespace {

// Opens `path` and hands its bytes to `chunk` in pieces, at most limitBytes of them (one past:
// too large), with the refusals readFileBounded documents.
void readChunksBounded(const std::string& path, std::size_t limitBytes, std::string_view what,
                       std::string_view limitName, const std::function<void(std::string_view)>& chunk) {
    const std::string cannot = "cannot read " + std::string(what) + ": ";
    const auto tooLarge = [&] {
        return UsageError(std::string(what) + ": too large (" + std::string(limitName) + " is at most " +
                          std::to_string(limitBytes) + " bytes)");
    };
    int fd = -1;
    do {
        fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY);
    } while (fd < 0 && errno == EINTR);
    if (fd < 0) throw UsageError(cannot + std::strerror(errno));
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat info {};
    if (::fstat(fd, &info) != 0) throw UsageError(cannot + std::strerror(errno));
    if (S_ISDIR(info.st_mode)) throw UsageError(cannot + "is a directory");
    // A regular file says its size: one past the limit is refused unread.
    if (S_ISREG(info.st_mode) && static_cast<std::size_t>(info.st_size) > limitBytes) throw tooLarge();
    std::size_t total = 0;
    char buffer[1 << 16];
    bool first = true;
    for (;;) {
        // Never more than one byte past the limit.
        const std::size_t want = std::min(sizeof buffer, limitBytes + 1 - total);
        const ssize_t got = ::read(fd, buffer, want);
        if (got < 0 && errno == EINTR) continue;
        if (got < 0) throw UsageError(cannot + std::strerror(errno));
        if (got == 0) break;
        total += static_cast<std::size_t>(got);
        if (total > limitBytes) throw tooLarge();
        std::string_view piece(buffer, static_cast<std::size_t>(got));
        // The byte order mark (whole in the first read of any real file) is dropped.
        if (first && piece.starts_with(kUtf8Bom)) piece.remove_prefix(kUtf8Bom.size());
        first = false;
        chunk(piece);
    }
}

}  // namespace

std::string readFileBounded(const std::string& path, std::size_t limitBytes, std::string_view what,
                            std::string_view limitName) {
    std::string bytes;
    readChunksBounded(path, limitBytes, what, limitName, [&](std::string_view piece) { bytes.append(piece); });
    return bytes;
}

void forEachLineBounded(const std::string& path, std::size_t limitBytes, std::size_t lineLimitBytes,
                        std::string_view what, std::string_view limitName,
                        const std::function<void(std::string_view line)>& onLine) {
    std::string pending;  // the line read so far, at most lineLimitBytes
    std::size_t lineNumber = 1;
    readChunksBounded(path, limitBytes, what, limitName, [&](std::string_view piece) {
        while (!piece.empty()) {
            const std::size_t newline = piece.find('\n');
            const std::string_view part = piece.substr(0, newline);
            if (pending.size() + part.size() > lineLimitBytes) {
                throw UsageError(std::string(what) + ": line " + std::to_string(lineNumber) +
                                 " is longer than " + std::to_string(lineLimitBytes) + " bytes");
            }
            if (newline == std::string_view::npos) {
                pending.append(part);
                return;
            }
            if (pending.empty()) {
                onLine(part);
            } else {
                pending.append(part);
                onLine(pending);
                pending.clear();
            }
            ++lineNumber;
            piece.remove_prefix(newline + 1);
        }
    });
    onLine(pending);  // the last line, empty when the file ends with a newline
}

}  // namespace rotlab::app
