#include "sandbox/s3_view.h"

#include "math/interpolation.h"
#include "math/spline.h"
#include "sandbox/keyframes.h"
#include "sandbox/pane_view.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace rotlab::sandbox {

namespace {

S3Polyline projected(const std::vector<Quat>& path) {
    S3Polyline out;
    out.reserve(path.size());
    for (const Quat& q : path) out.push_back(stereographic(q));
    return out;
}

}  // namespace

S3View buildS3View(const AppState& state, const KeyCurves& curves, int samples) {
    // The segment at T (with two keys, A and B): its keys, arcs and the other panes' paths.
    const KeySegment segment = keySegment(state, shownTime(state));
    const Quat a = state.keys[segment.index].r, b = state.keys[segment.index + 1].r;
    const int n = std::max(samples, 2);
    S3View s;
    s.nameA = keyName(segment.index);
    s.nameB = keyName(segment.index + 1);
    if (state.keys.size() > 2) s.nameQ = "Q(T)";
    s.keyA = stereographic(a);
    s.keyB = stereographic(b);
    s.minusA = stereographic(-a);
    s.minusB = stereographic(-b);
    // The time the panes show (a dragged key's own while it is dragged), so Q is the panes' object.
    const Quat q = paneQuatAt(state, curves, shownTime(state));
    s.current = stereographic(q);
    s.minusCurrent = stereographic(-q);
    s.shortArc = projectedSlerpArc(a, b, PowerPath::Short, n);
    s.longArc = projectedSlerpArc(a, b, PowerPath::Long, n);
    s.longHighlighted = state.path == PowerPath::Long;
    // The panes' own rotations over the segment, T from t_i to t_{i+1} (with a spline scheme
    // their channels follow it, so the curves are not lerps between A and B), lifted to S³
    // starting at A's sign.
    const bool spline = state.keys.size() > 2 && state.scheme != SplineScheme::Slerp;
    const double start = keyTime(state, segment.index), length = keyTime(state, segment.index + 1) - start;
    std::vector<Quat> matrix{a}, euler{a}, quat{a};
    for (int i = 1; i < n; ++i) {
        const double time = start + length * static_cast<double>(i) / (n - 1);
        // Where M(T) is singular (no nearest rotation) the path breaks: keep the previous.
        const std::optional<Quat> m = nearestRotation(paneMatrixAt(state, curves, time).m);
        matrix.push_back(m ? *m : matrix.back());
        euler.push_back(paneEulerAt(state, curves, time).q);
        if (spline) quat.push_back(paneQuatAt(state, curves, time));
    }
    alignSigns(matrix);
    alignSigns(euler);
    s.matrixPath = projected(matrix);
    s.eulerPath = projected(euler);
    if (spline) s.splinePath = projected(quat);  // as paneQuatAt gives it: Q(T) is on it
    if (state.drag && state.drag->target != DragTarget::Eye &&
        state.drag->arcball.style() == DragStyle::Arcball) {
        const ArcballDrag& d = state.drag->arcball;
        const Vec3 c0 = d.constrainedV0(), c1 = d.constrainedV1();
        // Q(t) = [cos tφ, sin tφ n̂] with n̂ = ±(c0 × c1)/|…| (the mode's order): the
        // arcball's rotation at the point t of the arc from c0 to c1. At φ = π (c1 = −c0, the
        // hemisphere crossed exactly) the cross product has no direction: any n̂ ⟂ c0 is an
        // arc from c0 to c1, perpendicularTo(c0) is taken.
        const Vec3 cross = glm::cross(c0, c1);
        const double phi = std::atan2(glm::length(cross), glm::dot(c0, c1));
        Vec3 axis = glm::length(cross) > 1e-12 ? glm::normalize(cross) : perpendicularTo(c0);
        if (d.mode() == ArcballMode::Eye) axis = -axis;
        const Quat e = state.eye.r, key0 = state.drag->targetAtPress.r;
        std::vector<Quat> path;
        for (int i = 0; i < n; ++i) {
            const double t = static_cast<double>(i) / (n - 1);
            const Quat turn = Quat::fromScalarVector(std::cos(t * phi), std::sin(t * phi) * axis);
            path.push_back(normalize(e * turn * conjugate(e) * key0));
        }
        s.dragPath = projected(path);
    }
    return s;
}

ScreenCircle s3Circle(const Viewport& pane, double fontSize) {
    const double top = pane.y + std::min(13.0 * fontSize, 0.4 * pane.height);
    const double bottom = pane.y + pane.height - std::min(2.0 * fontSize, 0.1 * pane.height);
    const double radius = std::min(0.45 * (bottom - top), 0.42 * pane.width);
    return {{pane.x + 0.5 * pane.width, 0.5 * (top + bottom)}, std::max(radius, 1.0)};
}

Vec2 s3Pixel(const ScreenCircle& c, const Quat& view, const Vec3& p) {
    const Vec3 q = rotate(view, p);
    return c.center + c.radius * Vec2{q.x, -q.y};
}

double s3Depth(const Quat& view, const Vec3& p) { return rotate(view, p).z; }

double s3W(const Vec3& p) {
    const double r2 = glm::dot(p, p);
    return (1.0 - r2) / (1.0 + r2);
}

std::string s3WTag(const Vec3& p) {
    const double w = s3W(p);
    if (std::abs(w) < 5e-4) return " w=0";
    return w < 0.0 ? " w<0" : "";
}

float s3MarkerRadius(float radius, double depth) {
    const double scale = std::clamp(1.0 + 0.35 * depth, 0.55, 1.6);
    return static_cast<float>(radius * scale);
}

namespace {

// The unit eigenvector of the largest eigenvalue of symmetric positive semi-definite `m`
// (power iteration from its largest column); the zero vector when m is 0.
Vec3 dominantDirection(const Mat3& m) {
    Vec3 v = m[0];
    for (int i = 1; i < 3; ++i) {
        if (glm::length(m[i]) > glm::length(v)) v = m[i];
    }
    if (!(glm::length(v) > 0.0)) return Vec3{0.0};
    v = glm::normalize(v);
    for (int i = 0; i < 200; ++i) {
        const Vec3 next = m * v;
        const double len = glm::length(next);
        if (!(len > 0.0)) break;
        v = next / len;
    }
    return v;
}

bool onScreen(const std::optional<Vec3>& p) { return p && glm::length(*p) <= kS3DrawRadius; }

bool leavesBall(const S3Polyline& curve) {
    for (const std::optional<Vec3>& p : curve) {
        if (onScreen(p) && glm::dot(*p, *p) > 1.0) return true;
    }
    return false;
}

}  // namespace

Quat s3ViewFacing(const S3View& s, const Quat& current) {
    std::vector<Vec3> points;
    const auto add = [&](const std::optional<Vec3>& p) {
        if (p && glm::length(*p) <= 4.0) points.push_back(*p);
    };
    add(s.keyA);
    add(s.keyB);
    add(s.current);
    const S3Polyline& way = !s.splinePath.empty() ? s.splinePath : s.longHighlighted ? s.longArc : s.shortArc;
    for (const std::optional<Vec3>& p : way) add(p);
    if (points.size() < 2) return current;
    Vec3 mean{0.0};
    for (const Vec3& p : points) mean += p;
    mean /= static_cast<double>(points.size());
    Mat3 spread(0.0);
    for (const Vec3& p : points) spread += glm::outerProduct(p - mean, p - mean);
    const double total = spread[0][0] + spread[1][1] + spread[2][2];
    if (!(total > 1e-18)) return current;
    Vec3 along = dominantDirection(spread);
    const Mat3 across = Mat3(1.0) - glm::outerProduct(along, along);
    const Mat3 rest = across * spread * across;
    const Vec3 second = dominantDirection(rest);
    const Vec3 sight = rotate(conjugate(current), Vec3{0.0, 0.0, 1.0});  // toward the viewer
    Vec3 normal{0.0};
    if (glm::dot(second, rest * second) > 1e-4 * total) {
        normal = glm::normalize(glm::cross(along, second));  // a plane: face it
    } else {                                                  // a line: keep the sight's side
        normal = sight - glm::dot(sight, along) * along;
        normal = glm::length(normal) > 1e-9 ? glm::normalize(normal) : perpendicularTo(along);
    }
    if (glm::dot(normal, sight) < 0.0) normal = -normal;
    if (s.keyA && s.keyB && glm::dot(*s.keyB - *s.keyA, along) < 0.0) along = -along;
    const Vec3 up = glm::cross(normal, along);
    // Rows along, up, normal: R p = (along·p, up·p, normal·p).
    const Mat3 r = glm::transpose(Mat3(along, up, normal));
    try {
        return normalize(fromMat3(r));
    } catch (const MathError&) {
        return current;
    }
}

std::vector<S3LegendEntry> s3Legend(const S3View& s, const AppState& state) {
    using Swatch = S3LegendEntry::Swatch;
    const bool spline = !s.splinePath.empty();
    std::vector<S3LegendEntry> out;
    const auto curve = [&](const S3Polyline& c, Swatch swatch, std::string text) {
        for (const std::optional<Vec3>& p : c) {
            if (onScreen(p)) {
                out.push_back({swatch, std::move(text)});
                return;
            }
        }
    };
    if (spline) {
        curve(s.splinePath, Swatch::PaneWay, std::string(toString(state.scheme)) + " (the pane's way)");
        curve(s.shortArc, Swatch::OtherWay, "slerp arcs, short and long");
    } else {
        curve(s.longHighlighted ? s.longArc : s.shortArc, Swatch::PaneWay,
              s.longHighlighted ? "long arc (the pane's way)" : "short arc (the pane's way)");
        curve(s.longHighlighted ? s.shortArc : s.longArc, Swatch::OtherWay, s.longHighlighted ? "short arc" : "long arc");
    }
    // With a spline scheme the matrix entries and Euler angles follow Catmull-Rom.
    curve(s.matrixPath, Swatch::Matrix, spline ? "matrix by Catmull-Rom, nearest" : "matrix lerp, nearest rotation");
    curve(s.eulerPath, Swatch::Euler, spline ? "Euler angles by Catmull-Rom" : "Euler lerp");
    out.push_back({Swatch::Sphere, "sphere w = 0 (half turns), its back faint"});
    bool outside = leavesBall(s.matrixPath) || leavesBall(s.eulerPath) || leavesBall(s.shortArc) ||
                   leavesBall(s.longArc) || leavesBall(s.splinePath) || leavesBall(s.dragPath);
    for (const auto* m : {&s.keyA, &s.keyB, &s.minusA, &s.minusB, &s.current, &s.minusCurrent}) {
        outside = outside || (onScreen(*m) && s3W(**m) < 0.0);
    }
    if (outside) out.push_back({Swatch::Outside, "thin, faint, tagged w<0: outside the ball"});
    curve(s.dragPath, Swatch::Drag, "the dragged key, press → now");
    std::string dots, rings;
    const auto name = [](std::string& list, const std::optional<Vec3>& p, const std::string& n) {
        if (!onScreen(p)) return;
        list += (list.empty() ? "" : ", ") + n;
    };
    name(dots, s.keyA, s.nameA);
    name(dots, s.keyB, s.nameB);
    name(dots, s.current, s.nameQ);
    name(rings, s.minusA, "−" + s.nameA);
    name(rings, s.minusB, "−" + s.nameB);
    name(rings, s.minusCurrent, "−" + s.nameQ);
    std::string markers;
    if (!dots.empty()) markers = "dots " + dots;
    if (!rings.empty()) markers += (markers.empty() ? "rings " : "; rings ") + rings;
    if (!markers.empty()) out.push_back({Swatch::None, markers});
    if (onScreen(s.minusCurrent)) out.push_back({Swatch::None, "−Q at −p/|p|²: the same rotation"});
    return out;
}

void beginS3Drag(AppState& state, const Viewport& pane, const Vec2& pixel) {
    state.s3Drag = ArcballDrag(s3Circle(pane, state.fontSize), ArcballMode::Object);
    state.s3Drag->begin(pixel);
    state.s3ViewAtPress = state.s3View;
}

void moveS3Drag(AppState& state, const Vec2& pixel) {
    if (!state.s3Drag) return;
    state.s3Drag->drag(pixel);
    state.s3View = normalize(state.s3Drag->rotation() * state.s3ViewAtPress);
}

void endS3Drag(AppState& state) { state.s3Drag.reset(); }

}  // namespace rotlab::sandbox
