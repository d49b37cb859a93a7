#include "sandbox/demo_library.h"

#include <algorithm>
#include <exception>

namespace rotlab::sandbox {

std::optional<std::size_t> steppedDemo(const std::vector<DemoMenuEntry>& entries,
                                       const std::string& current, int step) {
    if (entries.empty() || step == 0) return std::nullopt;
    const auto last = static_cast<long long>(entries.size()) - 1;
    long long at = -1;
    for (std::size_t i = 0; i < entries.size(); ++i) {
        if (entries[i].name == current) at = static_cast<long long>(i);
    }
    if (at < 0) return static_cast<std::size_t>(step > 0 ? 0 : last);
    const long long next = std::clamp(at + step, 0LL, last);
    if (next == at) return std::nullopt;
    return static_cast<std::size_t>(next);
}

void openDemo(AppState& state, const DemoLibrary& demos, const std::string& name) {
    if (!demos.load) return;
    try {
        state = demos.load(name, state);
    } catch (const std::exception& e) {
        state.statusMessage = std::string("demo: ") + e.what();
    }
}

bool restartDemo(AppState& state, const DemoLibrary& demos) {
    if (state.demo.empty() || !demos.load) return false;
    const std::string name = state.demo;
    openDemo(state, demos, name);
    return true;
}

std::string demoMenuLabel(const DemoMenuEntry& entry, const AppState& state) {
    return (entry.name == state.demo ? "● " : "    ") + entry.title;
}

std::string cardTextKeepingNumbersWhole(std::string_view text) {
    const auto digit = [](char c) { return c >= '0' && c <= '9'; };
    std::string out;
    out.reserve(text.size() + 8);
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '.' && i > 0 && i + 1 < text.size() && digit(text[i - 1]) && digit(text[i + 1])) {
            out += "\u2024";
        } else {
            out += text[i];
        }
    }
    return out;
}

}  // namespace rotlab::sandbox
