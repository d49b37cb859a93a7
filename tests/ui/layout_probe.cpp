// ui_layout_probe WIDTHxHEIGHT [STATE_FILE | --demo NAME]: prints the window layout and each
// pane's arcball circle for the state (the default state without a file) as one JSON object, so
// the window tests (window_test.py) aim their xdotool drags with the very functions the window
// uses. With --demo, "state" is also the demo's state as app::loadDemo gives it (serialized).
#include "app/files/demo.h"
#include "app/files/state_file.h"
#include "sandbox/layout.h"
#include "sandbox/pane_view.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
    using namespace rotlab;
    try {
        if (argc < 2) {
            std::fputs("usage: ui_layout_probe WIDTHxHEIGHT [STATE_FILE]\n", stderr);
            return 2;
        }
        int width = 0, height = 0;
        if (std::sscanf(argv[1], "%dx%d", &width, &height) != 2 || width <= 0 || height <= 0) {
            std::fprintf(stderr, "ui_layout_probe: size: expected WIDTHxHEIGHT, got %s\n", argv[1]);
            return 2;
        }
        const bool demo = argc > 3 && std::string(argv[2]) == "--demo";
        const sandbox::AppState state = demo       ? app::loadDemo(argv[3]).state
                                   : argc > 2 ? app::loadStateFile(argv[2])
                                              : sandbox::AppState{};
        const Vec2 size{static_cast<double>(width), static_cast<double>(height)};
        const sandbox::Layout layout = sandbox::computeLayout(size, state.fontSize, state.inspector);
        auto rect = [](const Viewport& r) {
            return nlohmann::json::array({r.x, r.y, r.width, r.height});
        };
        nlohmann::json out;
        out["toolbar"] = rect(layout.toolbar);
        out["inspector"] = rect(layout.inspector);
        out["card"] = rect(layout.card);  // where a demo's card may sit
        out["card_anchored_bottom"] = layout.cardAnchoredBottom;
        for (int i = 0; i < sandbox::kPaneCount; ++i) {
            out["panes"].push_back(rect(layout.panes[i]));
            out["numbers"].push_back(rect(layout.numbers[i]));
            const auto circle = sandbox::arcballCircle(state, layout.panes[i]);
            out["circles"].push_back(circle ? nlohmann::json::array({circle->center.x,
                                                                     circle->center.y,
                                                                     circle->radius})
                                            : nlohmann::json());
        }
        if (demo) out["state"] = nlohmann::json::parse(app::serializeState(state));
        std::cout << out.dump() << "\n";
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "ui_layout_probe: %s\n", e.what());
        return 2;
    }
}
