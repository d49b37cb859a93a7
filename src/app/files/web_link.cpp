// The link codec: percent-encoding as JavaScript's encodeURIComponent, over the state file.
#include "app/files/web_link.h"

#include "app/cli/cli_args.h"
#include "app/files/state_file.h"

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

std::string_view linkPaneName(const sandbox::AppState& state) {
    if (!state.soloPane) return {};
    switch (state.shownPane) {
        case sandbox::PaneKind::MatrixLerp: return "matrix";
        case sandbox::PaneKind::EulerLerp: return "euler";
        case sandbox::PaneKind::QuatPower: return state.showS3 ? "s3" : "quat";
    }
    return {};
}

std::string stateLinkHash(const sandbox::AppState& state) {
    std::string hash = std::string(kStateLinkPrefix) + encodeUriComponent(serializeState(state));
    if (const std::string_view pane = linkPaneName(state); !pane.empty()) {
        hash += "&pane=";
        hash += pane;
    }
    return hash;
}

std::optional<std::string> stateLinkHashWithin(const sandbox::AppState& state, std::size_t maxBytes) {
    // A key is at least {"t":[0,0,0],"q":[1,0,0,0]} (27 bytes before escaping).
    constexpr std::size_t kLeastKeyBytes = 27;
    if (state.keys.size() > maxBytes / kLeastKeyBytes) return std::nullopt;
    std::string hash = stateLinkHash(state);
    if (hash.size() > maxBytes) return std::nullopt;
    return hash;
}

namespace {

constexpr std::string_view kFallback = "; showing the default state instead";

// One `name=value` part of a fragment, the value still encoded.
struct LinkPart {
    std::string_view name, value;
};

// The parts of a fragment, or the message for the first one that is not state=, demo= or
// pane=, or is given twice. Empty parts (a stray `&`) are skipped.
std::string splitLinkParts(std::string_view body, std::optional<LinkPart>& state,
                           std::optional<LinkPart>& demo, std::optional<LinkPart>& pane) {
    while (!body.empty()) {
        const std::size_t amp = body.find('&');
        const std::string_view part = body.substr(0, amp);
        body = amp == std::string_view::npos ? std::string_view{} : body.substr(amp + 1);
        if (part.empty()) continue;
        const std::size_t eq = part.find('=');
        const std::string_view name = part.substr(0, eq);
        std::optional<LinkPart>* slot = eq == std::string_view::npos ? nullptr
                                        : name == "state"            ? &state
                                        : name == "demo"             ? &demo
                                        : name == "pane"             ? &pane
                                                                     : nullptr;
        if (slot == nullptr) {
            constexpr std::size_t kShown = 40;  // enough to recognize the part, one line
            const std::string shown = part.size() > kShown ? std::string(part.substr(0, kShown)) + "…"
                                                           : std::string(part);
            return "this link's address does not end in #state=…, #demo=… or #pane=… (it has " +
                   quotedForMessage(shown) + ")";
        }
        if (slot->has_value()) return "this link's address has " + std::string(name) + "= twice";
        *slot = LinkPart{name, part.substr(eq + 1)};
    }
    if (state && demo) return "this link's address has both state= and demo= (one or the other)";
    return {};
}

// The pane= value: soloPane and the pane it shows set in `state`, or the message.
std::string applyLinkPane(std::string_view encoded, sandbox::AppState& state) {
    const std::optional<std::string> name = decodeUriComponent(encoded);
    if (!name) return "this link's pane name is cut off or mangled (a broken %-escape)";
    struct Choice {
        std::string_view name;
        sandbox::PaneKind pane;
        bool s3;
    };
    static constexpr Choice kChoices[] = {{"matrix", sandbox::PaneKind::MatrixLerp, false},
                                          {"euler", sandbox::PaneKind::EulerLerp, false},
                                          {"quat", sandbox::PaneKind::QuatPower, false},
                                          {"s3", sandbox::PaneKind::QuatPower, true}};
    for (const Choice& c : kChoices) {
        if (*name != c.name) continue;
        state.soloPane = true;
        state.shownPane = c.pane;
        state.showS3 = c.s3;
        return {};
    }
    return "this link's pane= is " + quotedForMessage(*name) + ", expected matrix, euler, quat or s3";
}

}  // namespace

LinkedState stateFromLinkHash(std::string_view hash, const sandbox::AppState& defaults,
                              const LinkDemoLoader& loadDemo) {
    LinkedState linked{defaults, {}};
    if (hash.empty() || hash == "#") return linked;
    const auto fail = [&](const std::string& what) {
        linked.state = defaults;
        linked.message = what + std::string(kFallback);
        return linked;
    };
    if (!hash.starts_with('#')) return fail("this link's address does not end in #state=…, #demo=… or #pane=…");
    std::optional<LinkPart> statePart, demoPart, panePart;
    if (const std::string problem = splitLinkParts(hash.substr(1), statePart, demoPart, panePart);
        !problem.empty()) {
        return fail(problem);
    }
    if (demoPart) {
        const std::optional<std::string> name = decodeUriComponent(demoPart->value);
        if (!name) return fail("this link's demo name is cut off or mangled (a broken %-escape)");
        if (!loadDemo) return fail("this page has no demos");
        try {
            linked.state = loadDemo(*name);
        } catch (const std::exception& e) {
            return fail("this link's demo was not opened (" + std::string(e.what()) + ")");
        }
    }
    if (statePart) {
        const std::optional<std::string> json = decodeUriComponent(statePart->value);
        if (!json) return fail("this link's state is cut off or mangled (a broken %-escape)");
        try {
            linked.state = parseState(*json, defaults);
        } catch (const std::exception& e) {
            return fail("this link's state was not read (" + std::string(e.what()) + ")");
        }
    }
    if (panePart) {
        if (const std::string problem = applyLinkPane(panePart->value, linked.state); !problem.empty())
            return fail(problem);
    }
    return linked;
}

}  // namespace rotlab::app
