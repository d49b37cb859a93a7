// The quaternion pane's plots against `rotlab calc` on the same keys: the |ω⃗′| the pane plots
// is calc spline's angular_acceleration, sample for sample.
#include "support/run_process.h"
#include "sandbox/pane_view.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace rotlab::sandbox {
namespace {

std::string quatArg(const Quat& q) {
    char text[128];
    std::snprintf(text, sizeof text, "%.17g,%.17g,%.17g,%.17g", q.w, q.x, q.y, q.z);
    return text;
}

TEST(PaneCalc, TheAccelerationPlotIsCalcSplinesAngularAccelerationAtEverySample) {
    AppState s;
    s.keys = {Rbt::fromRotation(Quat::identity()), Rbt::fromRotation(fromAxisAngle({1.0, 0.0, 0.0}, 1.2)),
              Rbt::fromRotation(fromAxisAngle(glm::normalize(Vec3{0.2, 1.0, 0.3}), 2.0)),
              Rbt::fromRotation(fromAxisAngle({0.0, 0.0, 1.0}, 0.4))};
    for (const SplineScheme scheme : {SplineScheme::Slerp, SplineScheme::CatmullRom, SplineScheme::Squad}) {
        SCOPED_TRACE(std::string(toString(scheme)));
        s.scheme = scheme;
        const AccelerationPlot plot = accelerationPlot(s);
        std::vector<std::string> args = {"calc", "spline", "--scheme", std::string(toString(scheme)), "--samples",
                                         std::to_string(plot.times.size()), "--rad", "--json"};
        for (const Rbt& k : s.keys) args.push_back(quatArg(k.r));
        const rotlab::testing::ProcessResult r = rotlab::testing::runProcess(ROTLAB_BINARY, args);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const nlohmann::json samples = nlohmann::json::parse(r.out)["samples"];
        ASSERT_EQ(samples.size(), plot.magnitude.size());
        for (std::size_t j = 0; j < samples.size(); ++j) {
            EXPECT_DOUBLE_EQ(samples[j]["t"].get<double>(), plot.times[j]);
            EXPECT_NEAR(samples[j]["angular_acceleration"].get<double>(), plot.magnitude[j], 1e-12)
                << "T " << plot.times[j];
        }
    }
}

}  // namespace
}  // namespace rotlab::sandbox
