// The link codec: percent-encoding as JavaScript's encodeURIComponent, over the state file.
#include "app/web_link.h"

#include "app/cli_args.h"
#include "app/state_file.h"

#include <exception>

namespace rotlab::app {
namespace {

bool isUnreserved(unsigned char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
           c == '-' || c == '_' || c == '.' || c == '!' || c == '~' || c == '*' || c == '\'' ||
           c == '(' || c == ')';
}

int hexValue(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
}

}  // namespace

std::string encodeUriComponent(std::string_view text) {
    static constexpr char kHex[] = "0123456789ABCDEF";
    std::string out;
    out.reserve(text.size() * 3);
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        if (isUnreserved(c)) {
            out.push_back(ch);
        } else {
            out.push_back('%');
            out.push_back(kHex[c >> 4]);
            out.push_back(kHex[c & 0x0Fu]);
        }
    }
    return out;
}

std::optional<std::string> decodeUriComponent(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '%') {
            out.push_back(text[i]);
            continue;
        }
        if (text.size() - i < 3) return std::nullopt;  // "%" or "%7" at the end: cut off
        const int high = hexValue(text[i + 1]);
        const int low = hexValue(text[i + 2]);
        if (high < 0 || low < 0) return std::nullopt;
        out.push_back(static_cast<char>(high * 16 + low));
        i += 2;
    }
    if (!isWellFormedUtf8(out)) return std::nullopt;
    return out;
}

std::string stateLinkHash(const ui::AppState& state) {
    return std::string(kStateLinkPrefix) + encodeUriComponent(serializeState(state));
}

LinkedState stateFromLinkHash(std::string_view hash, const ui::AppState& defaults,
                              const LinkDemoLoader& loadDemo) {
    constexpr std::string_view kFallback = "; showing the default state instead";
    LinkedState linked{defaults, {}};
    if (hash.empty() || hash == "#") return linked;
    if (hash.starts_with(kDemoLinkPrefix)) {
        const std::optional<std::string> name = decodeUriComponent(hash.substr(kDemoLinkPrefix.size()));
        if (!name) {
            linked.message = "this link's demo name is cut off or mangled (a broken %-escape)" +
                             std::string(kFallback);
        } else if (!loadDemo) {
            linked.message = "this page has no demos" + std::string(kFallback);
        } else {
            try {
                linked.state = loadDemo(*name);
            } catch (const std::exception& e) {
                linked.state = defaults;
                linked.message = "this link's demo was not opened (" + std::string(e.what()) + ")" +
                                 std::string(kFallback);
            }
        }
        return linked;
    }
    if (!hash.starts_with(kStateLinkPrefix)) {
        linked.message =
            "this link's address does not end in #state=… or #demo=…" + std::string(kFallback);
        return linked;
    }
    const std::optional<std::string> json = decodeUriComponent(hash.substr(kStateLinkPrefix.size()));
    if (!json) {
        linked.message =
            "this link's state is cut off or mangled (a broken %-escape)" + std::string(kFallback);
        return linked;
    }
    try {
        linked.state = parseState(*json, defaults);
    } catch (const std::exception& e) {
        linked.state = defaults;
        linked.message = "this link's state was not read (" + std::string(e.what()) + ")" +
                         std::string(kFallback);
    }
    return linked;
}

}  // namespace rotlab::app
