#include "sandbox/text_wrap.h"

namespace rotlab::sandbox {

std::vector<std::string_view> spacedLines(std::string_view text, double room,
                                          const std::function<double(std::string_view)>& width) {
    std::vector<std::string_view> lines;
    while (!(width(text) <= room)) {
        // The longest prefix that ends where a run of spaces starts and fits; else the first
        // word whole (past the room: nothing narrower keeps it a word).
        std::size_t cut = std::string_view::npos;
        const std::size_t first = text.find_first_not_of(' ');
        if (first == std::string_view::npos) break;
        for (std::size_t space = text.find(' ', first); space != std::string_view::npos;
             space = text.find(' ', space + 1)) {
            if (text[space - 1] == ' ') continue;  // inside a run: its start is the break
            const bool fits = width(text.substr(0, space)) <= room;
            if (fits || cut == std::string_view::npos) cut = space;
            if (!fits) break;
        }
        if (cut == std::string_view::npos) break;
        lines.push_back(text.substr(0, cut));
        const std::size_t next = text.find_first_not_of(' ', cut);
        if (next == std::string_view::npos) return lines;
        text.remove_prefix(next);
    }
    lines.push_back(text);
    return lines;
}

}  // namespace rotlab::sandbox
