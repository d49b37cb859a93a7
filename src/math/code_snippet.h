// A rotation as code for another library: GLM, Eigen, SciPy, three.js. The quaternion in
// that library's argument order, and the same rotation from intrinsic XYZ Euler angles
// (R = Rx(a1) Ry(a2) Rz(a3), radians), each snippet stating its conventions in a comment.
// One function makes the text for both the inspector and `rotlab calc snippet`.
#pragma once

#include "math/quat.h"

#include <optional>
#include <string>
#include <string_view>

namespace rotlab {

enum class SnippetLanguage { Glm, Eigen, Scipy, Threejs };
std::optional<SnippetLanguage> parseSnippetLanguage(std::string_view name);  // glm|eigen|scipy|threejs
std::string_view toString(SnippetLanguage language);

// The snippet for unit Q (normalized first), numbers %.17g so they read back exactly:
//   GLM      glm::dquat(w, x, y, z), glm::eulerAngleXYZ(a1, a2, a3)
//   Eigen    Eigen::Quaterniond(w, x, y, z) (stored x, y, z, w), AngleAxisd X·Y·Z
//   SciPy    Rotation.from_quat([x, y, z, w]), Rotation.from_euler('XYZ', [a1, a2, a3])
//   three.js new THREE.Quaternion(x, y, z, w), new THREE.Euler(a1, a2, a3, 'XYZ')
std::string codeSnippet(const Quat& unitQ, SnippetLanguage language);

}  // namespace rotlab
