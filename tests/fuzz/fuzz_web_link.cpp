// libFuzzer target: the page's link decoder (app/files/web_link.h stateFromLinkHash), with the
// page's loader of built-in demos for #demo=NAME. Whatever the hash, the result is a state in
// every documented range with at most one clean line of message; a link read without a
// message reads back the same state from the link the page would write for it.
#include "app/files/demo.h"
#include "app/cli/cli_args.h"
#include "app/files/web_link.h"
#include "fuzz_state_checks.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace {

// The page's loader (app/web/web_main.cpp), its list of names read once.
rotlab::sandbox::AppState builtInDemo(const std::string& name) {
    static const std::vector<rotlab::app::DemoInfo> demos = rotlab::app::listDemos();
    for (const rotlab::app::DemoInfo& d : demos)
        if (d.name == name) return rotlab::app::loadDemo(name).state;
    throw rotlab::app::UsageError("unknown demo " + rotlab::app::quotedForMessage(name));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace rotlab;
    const std::string_view hash(reinterpret_cast<const char*>(data), size);
    const app::LinkedState linked = app::stateFromLinkHash(hash, sandbox::AppState{}, builtInDemo);
    if (!linked.message.empty()) fuzz::checkMessage(linked.message);
    fuzz::checkState(linked.state);
    if (linked.message.empty()) {
        const std::string link = app::stateLinkHash(linked.state);
        const app::LinkedState again = app::stateFromLinkHash(link);
        if (!again.message.empty()) fuzz::violated("the page's own link was refused", again.message);
        if (app::serializeState(again.state) != app::serializeState(linked.state))
            fuzz::violated("the link does not read back as the same state");
    }
    return 0;
}
