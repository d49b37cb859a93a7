// libFuzzer target: the CLI's number and rotation parsers (app/cli/cli_args.h) and the math they
// feed. The first byte picks the parser; the rest is the argument. A rotation accepted in any
// form (W,X,Y,Z | aa:... | euler:...) is unit to 4e-16; its power by any accepted number is
// unit too; a refusal is one clean line.
#include "app/cli/cli_args.h"
#include "fuzz_checks.h"
#include "math/arcball.h"
#include "math/power.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace rotlab;
    if (size == 0) return 0;
    const std::uint8_t pick = data[0];
    const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
    try {
        switch (pick % 4) {
            case 0: {  // a rotation, then its power by the number after a '|'
                const std::size_t bar = text.find('|');
                const Quat q = app::parseRotation("Q", text.substr(0, bar));
                fuzz::checkUnit(q, "parseRotation");
                if (bar != std::string_view::npos) {
                    const double alpha = app::parseNumber("alpha", text.substr(bar + 1));
                    try {
                        fuzz::checkUnit(pow(q, alpha, static_cast<PowerPath>(pick / 4 % 3)), "pow");
                        fuzz::checkUnit(slerp(Quat::identity(), q, alpha), "slerp");
                    } catch (const MathError& e) {
                        fuzz::checkMessage(e.what());
                    }
                }
                break;
            }
            case 1: {  // 1..4 numbers
                const auto v = app::parseNumbers("N", text, 1 + pick / 4 % 4);
                for (double x : v)
                    if (!std::isfinite(x)) fuzz::violated("parseNumbers gave a non-finite number");
                break;
            }
            case 2: {  // an axis and an angle, any finite length
                const auto v = app::parseNumbers("axis-angle", text, 4);
                try {
                    fuzz::checkUnit(fromAxisAngle({v[0], v[1], v[2]}, v[3]), "fromAxisAngle");
                } catch (const MathError& e) {
                    fuzz::checkMessage(e.what());
                }
                break;
            }
            case 3: {  // an arcball drag: centre, radius, two pixels
                const auto v = app::parseNumbers("arcball", text, 7);
                try {
                    const ScreenCircle circle{{v[0], v[1]}, v[2]};
                    const Vec3 a = lift(circle, {v[3], v[4]}), b = lift(circle, {v[5], v[6]});
                    fuzz::checkUnit(a, "lift");
                    fuzz::checkUnit(b, "lift");
                    fuzz::checkUnit(arcballRotation(a, b, ArcballMode::Object), "arcballRotation");
                } catch (const MathError& e) {
                    fuzz::checkMessage(e.what());
                }
                break;
            }
        }
    } catch (const app::UsageError& e) {
        fuzz::checkMessage(e.what());
    } catch (const MathError& e) {
        fuzz::checkMessage(e.what());
    }
    return 0;
}
