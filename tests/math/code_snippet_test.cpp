// Copy as code: each library's snippet carries the rotation's numbers in that library's
// order (parsed back here, exactly), and states its conventions.
#include "math/code_snippet.h"

#include "math/euler.h"
#include "test_support.h"

#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace rotlab {
namespace {

using namespace rotlab::testing;

// The comma-separated numbers of the first match of `pattern`'s group 1 in `text`.
std::vector<double> numbersAfter(const std::string& text, const std::string& pattern) {
    std::smatch m;
    if (!std::regex_search(text, m, std::regex(pattern))) return {};
    std::vector<double> out;
    std::stringstream items(m[1].str());
    std::string item;
    while (std::getline(items, item, ',')) out.push_back(std::stod(item));
    return out;
}

// Every AngleAxisd(angle, ...) angle in order.
std::vector<double> eigenAngles(const std::string& text) {
    std::vector<double> out;
    const std::regex re(R"(AngleAxisd\(([^,]+),)");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
        out.push_back(std::stod((*it)[1].str()));
    return out;
}

struct Parsed {
    Quat q;
    Vec3 euler;
};

Parsed parse(const std::string& text, SnippetLanguage language) {
    std::vector<double> q, e;
    switch (language) {
        case SnippetLanguage::Glm:
            q = numbersAfter(text, R"(glm::dquat q\(([^)]*)\))");  // w, x, y, z
            e = numbersAfter(text, R"(eulerAngleXYZ\(([^)]*)\))");
            break;
        case SnippetLanguage::Eigen:
            q = numbersAfter(text, R"(Quaterniond q\(([^)]*)\))");  // w, x, y, z
            e = eigenAngles(text);
            break;
        case SnippetLanguage::Scipy:
            q = numbersAfter(text, R"(from_quat\(\[([^\]]*)\]\))");  // x, y, z, w
            e = numbersAfter(text, R"(from_euler\('XYZ', \[([^\]]*)\]\))");
            if (q.size() == 4) q = {q[3], q[0], q[1], q[2]};
            break;
        case SnippetLanguage::Threejs:
            q = numbersAfter(text, R"(new THREE\.Quaternion\(([^)]*)\))");  // x, y, z, w
            e = numbersAfter(text, R"(new THREE\.Euler\(([^']*), 'XYZ'\))");
            if (q.size() == 4) q = {q[3], q[0], q[1], q[2]};
            break;
    }
    EXPECT_EQ(q.size(), 4u) << text;
    EXPECT_EQ(e.size(), 3u) << text;
    if (q.size() != 4 || e.size() != 3) return {};
    return {Quat{q[0], q[1], q[2], q[3]}, Vec3{e[0], e[1], e[2]}};
}

constexpr SnippetLanguage kLanguages[] = {SnippetLanguage::Glm, SnippetLanguage::Eigen,
                                          SnippetLanguage::Scipy, SnippetLanguage::Threejs};

TEST(CodeSnippet, NumbersReadBackAsTheRotationExactly) {
    Random rnd;
    for (int n = 0; n < 200; ++n) {
        const Quat q = rnd.unitQuat();
        for (SnippetLanguage language : kLanguages) {
            const Parsed p = parse(codeSnippet(q, language), language);
            // %.17g reads back as the same double: the library gets our quaternion's bits.
            ASSERT_EQ(p.q, normalize(q)) << toString(language);
            ASSERT_EQ(p.euler, toEuler(normalize(q), EulerOrder::XYZ).angles) << toString(language);
            ASSERT_LE(maxDiffUpToSign(fromEuler(p.euler, EulerOrder::XYZ), q), kChain);
        }
    }
}

TEST(CodeSnippet, EachStatesItsArgumentOrderAndEulerConvention) {
    const Quat q = normalize(Quat{0.9, 0.1, -0.3, 0.2});
    const std::string glm = codeSnippet(q, SnippetLanguage::Glm);
    EXPECT_NE(glm.find("glm::dquat(w, x, y, z)"), std::string::npos);
    const std::string eigen = codeSnippet(q, SnippetLanguage::Eigen);
    EXPECT_NE(eigen.find("storage (coeffs()) is x, y, z, w"), std::string::npos);
    const std::string scipy = codeSnippet(q, SnippetLanguage::Scipy);
    EXPECT_NE(scipy.find("[x, y, z, w] (scalar last)"), std::string::npos);
    EXPECT_NE(scipy.find("upper case = intrinsic"), std::string::npos);
    const std::string three = codeSnippet(q, SnippetLanguage::Threejs);
    EXPECT_NE(three.find("orders are intrinsic"), std::string::npos);
    for (SnippetLanguage language : kLanguages)
        EXPECT_NE(codeSnippet(q, language).find("R = Rx(a1) Ry(a2) Rz(a3)"), std::string::npos);
}

TEST(CodeSnippet, LanguagesParseByNameAndUnknownIsRejected) {
    for (SnippetLanguage language : kLanguages) EXPECT_EQ(parseSnippetLanguage(toString(language)), language);
    EXPECT_FALSE(parseSnippetLanguage("unity").has_value());
}

}  // namespace
}  // namespace rotlab
