#include "app/bounded_read.h"

#include "app/cli_args.h"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rotlab::app {

std::string_view withoutUtf8Bom(std::string_view text) {
    if (text.starts_with(kUtf8Bom)) text.remove_prefix(kUtf8Bom.size());
    return text;
}

std::string readFileBounded(const std::string& path, std::size_t limitBytes, std::string_view what,
                            std::string_view limitName) {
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
    std::string bytes;
    char buffer[1 << 16];
    for (;;) {
        // Never more than one byte past the limit.
        const std::size_t want = std::min(sizeof buffer, limitBytes + 1 - bytes.size());
        const ssize_t got = ::read(fd, buffer, want);
        if (got < 0 && errno == EINTR) continue;
        if (got < 0) throw UsageError(cannot + std::strerror(errno));
        if (got == 0) break;
        bytes.append(buffer, static_cast<std::size_t>(got));
        if (bytes.size() > limitBytes) throw tooLarge();
    }
    if (bytes.starts_with(kUtf8Bom)) bytes.erase(0, kUtf8Bom.size());
    return bytes;
}

}  // namespace rotlab::app
