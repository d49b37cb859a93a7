// The one way rotlab reads a file it was given (a state, a demo, an --input script, a key
// file): at most a limit of bytes, checked on the raw bytes before anything parses them.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace rotlab::app {

// The UTF-8 byte order mark some editors (Excel's "CSV UTF-8") put at the start of a text.
inline constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

// `text` without one leading UTF-8 byte order mark.
std::string_view withoutUtf8Bom(std::string_view text);

// The bytes of the file at `path`, without a leading UTF-8 byte order mark (every file rotlab
// reads is text). Reads at most limitBytes + 1 bytes, so /dev/zero, a FIFO or a huge file
// costs no more than the limit. UsageError, one line, `what` naming the file
// ("state file 'x.json'") and `limitName` whose limit it is ("a state file"):
//   "cannot read <what>: <reason>"  (missing, unreadable, a directory: "is a directory")
//   "<what>: too large (<limitName> is at most <limitBytes> bytes)"
std::string readFileBounded(const std::string& path, std::size_t limitBytes, std::string_view what,
                            std::string_view limitName);

// The file's lines, streamed (the same limits and refusals as readFileBounded; the byte order
// mark skipped): onLine gets each line without its '\n' (a '\r' before it kept), the last
// one ("" after a final newline) too, while the file is read in 64 KiB pieces, so the memory
// held is one line. A line longer than lineLimitBytes is UsageError "<what>: line L is
// longer than N bytes".
void forEachLineBounded(const std::string& path, std::size_t limitBytes, std::size_t lineLimitBytes,
                        std::string_view what, std::string_view limitName,
                        const std::function<void(std::string_view line)>& onLine);

}  // namespace rotlab::app
