// rotlab: the entry point. Chooses the host and hands over:
//   rotlab [--state FILE] [--state-out FILE] [...]   the window (app/window/window.h)
//   rotlab --demo NAME|FILE.json                     the window on a demo (app/files/demo.h)
//   rotlab --list-demos                              the demos: name and title, one a line
//   rotlab capture ...                               headless capture (app/capture/capture.h)
//   rotlab calc ...                                  the calculator (app/calc/calc.h)
// Every failure a user can cause ends here as one line on stderr and a non-zero exit.
#include "app/calc/calc.h"
#include "app/cli/cli_args.h"
#include "math/quat.h"
#ifdef ROTLAB_HAS_GUI
#include "app/capture/capture.h"
#include "app/files/demo.h"
#include "app/window/window.h"
#endif

#include <csignal>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

namespace {

constexpr const char* kUsage =
    "usage: rotlab [--state FILE | --demo NAME|FILE.json] [--state-out FILE]\n"
    "              [--keys FILE [--keys-format F] [--every N] [--fix-flips]]\n"
    "                                    keys from a recording (rotlab capture --help)\n"
    "              [--frames N --screenshot OUT.png]\n"
    "       rotlab --list-demos                   the demos (--demo NAME): name and title\n"
    "       rotlab capture -o OUT.png [options]   (rotlab capture --help)\n"
    "       rotlab calc SUBCOMMAND ...            (rotlab calc --help)\n";

// Every failure ends here, its outputs already undone (the program's OutputTransaction,
// app/files/output_files.h, removed what it staged on the way out), and the message is
// printed on one line with control bytes escaped (whatever built it: a UsageError is escaped
// already, a MathError or a library's message may not be).
int fail(const char* message, int exitCode) {
    std::fprintf(stderr, "rotlab: %s\n", rotlab::app::escapedForTerminal(message).c_str());
    return exitCode;
}

}  // namespace

int main(int argc, char** argv) {
    // A write past a file-size limit (ulimit -f) or into a closed pipe (`-o - | head`) fails
    // with EFBIG / EPIPE and one line, instead of a signal killing the run half-way.
    std::signal(SIGXFSZ, SIG_IGN);
    std::signal(SIGPIPE, SIG_IGN);
    std::vector<std::string> args(argv + 1, argv + argc);
    try {
        if (!args.empty() && args[0] == "calc") {
            return rotlab::app::runCalc({args.begin() + 1, args.end()});
        }
        if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
            std::fputs(kUsage, stdout);
            return 0;
        }
#ifdef ROTLAB_HAS_GUI
        if (!args.empty() && args[0] == "--list-demos") {
            if (args.size() > 1) {
                throw rotlab::app::UsageError("--list-demos: unexpected argument " +
                                              rotlab::app::quotedForMessage(args[1]) +
                                              " (it takes none)");
            }
            const std::vector<rotlab::app::DemoInfo> demos = rotlab::app::listDemos();
            std::size_t width = 0;
            for (const auto& d : demos) width = std::max(width, d.name.size());
            for (const auto& d : demos) {
                std::printf("%-*s  %s\n", static_cast<int>(width), d.name.c_str(), d.title.c_str());
            }
            return 0;
        }
        if (!args.empty() && args[0] == "capture") {
            return rotlab::app::runCapture({args.begin() + 1, args.end()});
        }
        return rotlab::app::runWindow(args);
#else
        std::fputs("rotlab: built without the window and capture (ROTLAB_BUILD_GUI=OFF)\n", stderr);
        return 1;
#endif
    } catch (const rotlab::app::UsageError& e) {
        return fail(e.what(), 2);
    } catch (const rotlab::MathError& e) {
        return fail(e.what(), 2);
    } catch (const std::exception& e) {
        return fail(e.what(), 1);
    }
}
