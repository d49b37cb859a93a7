#include "math/code_snippet.h"
#include "math/enum_names.h"

#include "math/euler.h"

#include <cstdio>

namespace rotlab {
namespace {

std::string num(double v) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", v == 0.0 ? 0.0 : v);  // no "-0"
    return text;
}

}  // namespace

namespace {
constexpr EnumNames<SnippetLanguage, 4> kSnippetLanguageNames{{{SnippetLanguage::Glm, "glm"},
                                                               {SnippetLanguage::Eigen, "eigen"},
                                                               {SnippetLanguage::Scipy, "scipy"},
                                                               {SnippetLanguage::Threejs, "threejs"}}};
}  // namespace

std::optional<SnippetLanguage> parseSnippetLanguage(std::string_view name) {
    return valueNamed(kSnippetLanguageNames, name);
}

std::string_view toString(SnippetLanguage language) { return nameOf(kSnippetLanguageNames, language); }

std::string codeSnippet(const Quat& unitQ, SnippetLanguage language) {
    const Quat q = normalize(unitQ);
    const Vec3 e = toEuler(q, intrinsic(EulerOrder::XYZ)).angles;
    const std::string w = num(q.w), x = num(q.x), y = num(q.y), z = num(q.z);
    const std::string a1 = num(e[0]), a2 = num(e[1]), a3 = num(e[2]);
    switch (language) {
        case SnippetLanguage::Glm:
            return "// GLM: glm::dquat(w, x, y, z) takes w first (it stores x, y, z, w).\n"
                   "// Euler: intrinsic XYZ, R = Rx(a1) Ry(a2) Rz(a3), radians; glm::eulerAngleXYZ needs\n"
                   "// GLM_ENABLE_EXPERIMENTAL and <glm/gtx/euler_angles.hpp>.\n"
                   "const glm::dquat q(" + w + ", " + x + ", " + y + ", " + z + ");\n"
                   "const glm::dmat4 r = glm::eulerAngleXYZ(" + a1 + ", " + a2 + ", " + a3 + ");\n";
        case SnippetLanguage::Eigen:
            return "// Eigen: Quaterniond(w, x, y, z) takes w first; its storage (coeffs()) is x, y, z, w.\n"
                   "// Euler: intrinsic XYZ, R = Rx(a1) Ry(a2) Rz(a3), radians, as AngleAxisd products.\n"
                   "const Eigen::Quaterniond q(" + w + ", " + x + ", " + y + ", " + z + ");\n"
                   "const Eigen::Matrix3d r = (Eigen::AngleAxisd(" + a1 + ", Eigen::Vector3d::UnitX()) *\n"
                   "                           Eigen::AngleAxisd(" + a2 + ", Eigen::Vector3d::UnitY()) *\n"
                   "                           Eigen::AngleAxisd(" + a3 + ", Eigen::Vector3d::UnitZ())).toRotationMatrix();\n";
        case SnippetLanguage::Scipy:
            return "# SciPy: Rotation.from_quat takes [x, y, z, w] (scalar last).\n"
                   "# Euler: 'XYZ' upper case = intrinsic, R = Rx(a1) Ry(a2) Rz(a3); lower case 'xyz'\n"
                   "# would be extrinsic. Radians (degrees=False).\n"
                   "from scipy.spatial.transform import Rotation\n"
                   "q = Rotation.from_quat([" + x + ", " + y + ", " + z + ", " + w + "])\n"
                   "r = Rotation.from_euler('XYZ', [" + a1 + ", " + a2 + ", " + a3 + "])\n";
        case SnippetLanguage::Threejs:
            return "// three.js: THREE.Quaternion(x, y, z, w) takes w last.\n"
                   "// Euler: three.js orders are intrinsic; 'XYZ' means R = Rx(a1) Ry(a2) Rz(a3), radians.\n"
                   "const q = new THREE.Quaternion(" + x + ", " + y + ", " + z + ", " + w + ");\n"
                   "const e = new THREE.Euler(" + a1 + ", " + a2 + ", " + a3 + ", 'XYZ');\n";
    }
    return "";
}

}  // namespace rotlab
