// accuracy_dump: prints rotlab's pow and slerp (and, beside them, GLM's and Eigen's) for many
// inputs at 17 significant digits, for scripts/accuracy.py to check against mpmath. Not a
// gtest: it reads one case per line on stdin and writes one line per case on stdout.
//
//   in:  pow   W X Y Z ALPHA PATH
//        slerp AW AX AY AZ BW BX BY BZ ALPHA PATH
//   out: rotlab W X Y Z [glm W X Y Z] [eigen W X Y Z]
//
// The GLM and Eigen columns appear for the short path only (their slerp is short-way;
// glm::pow and Eigen's identity-slerp stand in for a short-way power).
#include "math/power.h"

#include <glm/ext/quaternion_exponential.hpp>
#include <glm/gtc/quaternion.hpp>
#ifdef ROTLAB_ACCURACY_WITH_EIGEN
#include <Eigen/Geometry>
#endif

#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

namespace {

using rotlab::Quat;

void print(const char* tag, double w, double x, double y, double z) {
    std::printf(" %s %.17g %.17g %.17g %.17g", tag, w, x, y, z);
}

}  // namespace

int main() {
    std::string line;
    int lineNumber = 0;
    while (std::getline(std::cin, line)) {
        ++lineNumber;
        std::istringstream in(line);
        std::string op, pathName;
        Quat a, b;
        double alpha = 0.0;
        in >> op >> a.w >> a.x >> a.y >> a.z;
        if (op == "slerp") in >> b.w >> b.x >> b.y >> b.z;
        in >> alpha >> pathName;
        const auto path = rotlab::parsePowerPath(pathName);
        if (!in || !path || (op != "pow" && op != "slerp")) {
            std::fprintf(stderr, "accuracy_dump: line %d: cannot parse '%s'\n", lineNumber,
                         line.c_str());
            return 2;
        }
        const Quat r =
            op == "pow" ? rotlab::pow(a, alpha, *path) : rotlab::slerp(a, b, alpha, *path);
        std::printf("rotlab %.17g %.17g %.17g %.17g", r.w, r.x, r.y, r.z);
        if (*path == rotlab::PowerPath::Short) {
            const glm::dquat ga(a.w, a.x, a.y, a.z), gb(b.w, b.x, b.y, b.z);
            const glm::dquat g =
                op == "pow" ? glm::pow(a.w < 0 ? -ga : ga, alpha) : glm::slerp(ga, gb, alpha);
            print("glm", g.w, g.x, g.y, g.z);
#ifdef ROTLAB_ACCURACY_WITH_EIGEN
            const Eigen::Quaterniond ea(a.w, a.x, a.y, a.z), eb(b.w, b.x, b.y, b.z);
            const Eigen::Quaterniond e =
                op == "pow" ? Eigen::Quaterniond::Identity().slerp(alpha, ea) : ea.slerp(alpha, eb);
            print("eigen", e.w(), e.x(), e.y(), e.z());
#endif
        }
        std::printf("\n");
    }
    return 0;
}
