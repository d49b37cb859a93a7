// AppState: everything the sandbox is, in one plain struct. A frame is a function of this
// state and the input (ui/frame.h); the window and headless capture share it, and the state
// file (app/files/state_file.h) is its JSON form.
#pragma once

#include "math/arcball.h"
#include "math/code_snippet.h"
#include "math/euler.h"
#include "math/power.h"
#include "math/rbt.h"
#include "math/spline.h"

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace rotlab::sandbox {

// What a left-drag rotates: the selected key (AppState::selectedKey) or the eye.
enum class DragTarget { Key, Eye };
// Which auxiliary frame the arcball uses for an object (the notes' frames):
//   ObjectEye: sphere on the object, A = T(O) R(E)     ("object-eye")
//   WorldEye:  sphere at the world origin, A = R(E)     ("world-eye")
// Moving the eye always uses the swapped order (ArcballMode::Eye).
enum class ArcballFrame { ObjectEye, WorldEye };
// The inspector column on the right: shown, or hidden to give the panes the whole width
// (a projector at a large font).
enum class InspectorVisibility { Shown, Hidden };
// The three panes, left to right.
enum class PaneKind { MatrixLerp, EulerLerp, QuatPower };
// Shoemake's axis constraints for a drag: free, the eye's axes x, y, z, or the dragged
// object's own axes (in eye coordinates). Holding Shift (eye) or Ctrl (object) at the press
// constrains that one drag.
enum class ConstraintAxes { Free, Eye, Object };
// Which of those axes: the one nearest the drag's initial motion, or x, y or z explicitly.
enum class ConstraintPick { Nearest, X, Y, Z };

// The last completed (or in-progress) drag, in eye coordinates: v0, v1 and [v0·v1, v0×v1]
// (or [v0·v1, v1×v0] for the eye).
struct LastDrag {
    Vec3 v0{0.0, 0.0, 1.0};
    Vec3 v1{0.0, 0.0, 1.0};
    Quat quat = Quat::identity();
    ArcballMode mode = ArcballMode::Object;  // which order made quat: object or the eye's
    // The frames of "do Q to O wrt A" at the press (UI-only, not in the state file): the
    // inspector's Formulas show A Q A⁻¹ O term by term after the drag too. Absent for a last
    // drag read from a file.
    struct Frames {
        Rbt auxiliaryFrame;  // A
        Rbt targetAtPress;   // O
        bool objectEye = true;  // A = T(O) R(E); else R(E)
    };
    std::optional<Frames> frames;
    // A constrained drag: its axis (eye coordinates) and v0, v1 projected onto the plane ⟂ it,
    // the ends the applied turn carries (c0 = v0, c1 = v1 and no axis when free).
    std::optional<Vec3> axis;
    Vec3 c0{0.0, 0.0, 1.0};
    Vec3 c1{0.0, 0.0, 1.0};
};

// Playback of the time T: T advances by speed·dt while playing; at the last key (T = N−1; α = 1
// with two keys) it loops to 0, ping-pongs, or stops.
struct Playback {
    bool playing = false;
    double speed = 0.25;  // keys per second (α per second with two keys; × real time with keyTimes)
    bool loop = true;
    bool pingPong = false;
    int direction = +1;  // ping-pong's current direction
};

// A drag in progress: which pane it started in, the arcball, what it moves, the target's Rbt
// and the auxiliary frame A at press. Every move sets target = A Q A⁻¹ targetAtPress with
// Q = arcball.rotation(): the increments composed (path independence), with no drift.
struct ActiveDrag {
    PaneKind pane = PaneKind::QuatPower;
    ArcballDrag arcball;
    DragTarget target = DragTarget::Key;
    std::size_t key = 1;  // which key, when target is Key (the selected key at press)
    Rbt targetAtPress;
    Rbt auxiliaryFrame;  // A: T(O) R(E) (object-eye) or R(E) (world-eye, and the eye)
    ArcballFrame frame = ArcballFrame::ObjectEye;  // the frame chosen at the press
    ConstraintAxes constraintAxes = ConstraintAxes::Free;  // the axes pressed with (Shift, Ctrl)
    // The points the pointer lifted to on the sphere, press first (eye coordinates; at most
    // kMaxPointerPathPoints): the overlay draws the path the drag took, which the arc from v0
    // to v1 is not (across the hemisphere's edge, v1 runs along the rim).
    std::vector<Vec3> pointerPath;
    // Window pixels: a drag whose pointer never went further than kTapSlopPixels from its
    // press is a tap (sandbox/input.h).
    Vec2 pressPosition{0.0};
    bool leftTapSlop = false;
    // The last drag before this press: a double tap frames the keys and puts it back, so its
    // two taps leave no zero-length drag in the inspector.
    std::optional<LastDrag> lastDragBefore;
};
inline constexpr std::size_t kMaxPointerPathPoints = 512;

// The last tap in a pane (a press released within kTapSlopPixels of it) and the seconds
// since: a second press within kDoubleTapSeconds and kDoubleTapPixels of it frames the keys.
struct PaneTap {
    Vec2 position{0.0};
    double seconds = 0.0;
    std::optional<LastDrag> lastDragBefore;  // the tap's drag's ActiveDrag::lastDragBefore
};

// The default eye: kDefaultEyeDistance from the world origin, raised by
// kDefaultEyeElevationRadians and pitched down as much, so it looks at the origin (the
// object stays centred) from slightly above and the ground grid reads as a floor:
//   E = T(d (0, sin ε, cos ε)) R(x̂, −ε).
inline constexpr double kDefaultEyeDistance = 6.0;
inline constexpr double kDefaultEyeElevationRadians = 20.0 * 3.14159265358979323846 / 180.0;
inline Rbt defaultEye() {
    const double e = kDefaultEyeElevationRadians;
    return Rbt{{0.0, kDefaultEyeDistance * std::sin(e), kDefaultEyeDistance * std::cos(e)},
               fromAxisAngle({1.0, 0.0, 0.0}, -e)};
}

// What the inspector's "Copy as code" shows: a key (AppState::snippet.key) or q(T).
enum class SnippetSource { Key, Interpolant };

// The default key B: 140° about (−0.3, 1, 0.4). Its XYZ Euler angles (−126.2°, 23.9°, 134.3°)
// are far from every branch cut (a1, a3 = ±180°, a2 = ±90°), so rounding noise cannot move the
// Euler pane's first picture; the turn is large enough that matrix lerp is visibly no rotation.
inline constexpr Vec3 kDefaultKeyBAxis{-0.3, 1.0, 0.4};
inline constexpr double kDefaultKeyBAngleRadians = 140.0 * 3.14159265358979323846 / 180.0;

// A demo's card (demos/*.json, app/files/demo.h): what to look at and which claim of the notes it
// shows. Plain UTF-8 text; the window draws it in a small dismissible panel (ui/demo_card.cpp).
struct DemoCard {
    std::string title;
    std::string text;   // two or three sentences: what to look at and why
    std::string claim;  // the claim of the notes it shows
};

// The keys a new state starts with: key A = the identity, key B = the default above.
inline std::vector<Rbt> defaultKeys() {
    return {Rbt::identity(),
            Rbt::fromRotation(fromAxisAngle(kDefaultKeyBAxis, kDefaultKeyBAngleRadians))};
}
// How many keys a state holds (math/spline.h's kMinSplineKeys … kMaxSplineKeys).
inline constexpr std::size_t kMinKeys = 2;
inline constexpr std::size_t kMaxKeys = kMaxSplineKeys;

struct AppState {
    // The keys c_0 … c_{N−1} (2 ≤ N ≤ kMaxKeys) at times 0 … N−1, or at keyTimes; with two
    // keys they are key A and key B. Translations are shared by the panes (each pane draws its
    // object at the origin of its own viewport's scene).
    std::vector<Rbt> keys = defaultKeys();
    // The keys' times in seconds (a recording's, the first 0; strictly increasing, one per
    // key), or empty: key k at T = k. sandbox/keyframes.h keeps them in step with the keys' edits.
    std::vector<double> keyTimes;
    std::size_t selectedKey = 1;  // the key the arcball and the inspector act on (< N)
    // The eye (sky camera) frame, world coordinates; it looks down its own −z.
    Rbt eye = defaultEye();
    double time = 0.5;  // T ∈ [0, endTime] (N−1, or the last key's time); with two keys T is α
    // How the keys are interpolated (math/spline.h): the quaternion pane by this scheme, the
    // matrix and Euler panes and the translations per channel (piecewise lerp for slerp,
    // Catmull-Rom otherwise). With two keys and slerp, exactly the sandbox's two-key lerps.
    SplineScheme scheme = SplineScheme::Slerp;
    DragTarget target = DragTarget::Key;
    ArcballFrame frame = ArcballFrame::ObjectEye;
    PowerPath path = PowerPath::Short;  // the quaternion pane's way round
    // The Euler pane's convention: order and intrinsic/extrinsic (intrinsic XYZ by default).
    EulerConvention euler;
    std::optional<LastDrag> lastDrag;
    std::optional<ActiveDrag> drag;
    DragStyle dragStyle = DragStyle::Arcball;  // key T toggles (math/arcball.h)
    ConstraintAxes constraintAxes = ConstraintAxes::Free;
    ConstraintPick constraintPick = ConstraintPick::Nearest;
    // The S³ view (key S) in place of the quaternion pane's 3D view, turned by its own arcball:
    // s3View rotates the projected ball (ui/s3_view.h).
    bool showS3 = false;
    Quat s3View = normalize(fromAxisAngle({1.0, 0.0, 0.0}, 0.35) * fromAxisAngle({0.0, 1.0, 0.0}, -0.5));
    std::optional<ArcballDrag> s3Drag;
    Quat s3ViewAtPress = Quat::identity();
    Playback playback;
    float fontSize = 18.0f;  // pixels; the projector setting raises it

    bool showFormulas = false;  // the inspector's Formulas section is open
    // UI-only: the next inspector frame scrolls its Formulas section to the top (key M, the
    // toolbar's Formulas button: sandbox::toggleFormulas).
    bool scrollToFormulas = false;

    // UI-only (not in the state file): panels shown, the last copy/paste message.
    bool showGimbalRings = true;  // the Euler pane's gimbal rings (key G)
    struct {
        SnippetLanguage language = SnippetLanguage::Glm;
        SnippetSource source = SnippetSource::Key;
        std::size_t key = 1;  // with two keys, key A (0) or key B (1); else the selected key
    } snippet;  // the inspector's "Copy as code"
    struct {
        bool shown = false;  // the Euler pane shows the three turns one by one
        double step = 3.0;   // 0 … 3: turns applied (a fraction of the one in progress)
    } turns;
    bool showHelp = false;
    // The timeline's marker held by the mouse (ui/timeline.cpp): dragging it reorders the keys.
    std::optional<std::size_t> timelineDrag;
    std::optional<PaneTap> lastTap;  // sandbox::applyInput: a double tap frames the keys
    InspectorVisibility inspector = InspectorVisibility::Shown;
    // The one pane a narrow layout (a phone, a portrait tablet: sandbox/layout.h) shows, chosen by
    // its tabs (with showS3, the S³ tab); soloPane shows it alone at every width (the page's
    // #pane=, for a slide's iframe). drawerOpen: where the inspector is a drawer over the
    // panes, whether it is open. cardFolded: the demo's card shows only its title.
    PaneKind shownPane = PaneKind::QuatPower;
    bool soloPane = false;
    bool drawerOpen = false;
    bool cardFolded = false;
    std::string statusMessage;
    // The card shown (read from a state file's optional "card", never written: the card belongs
    // to the lesson, not to the sandbox's state); closing it resets it. `demo` is the demo last
    // opened (its name, or the path of a lecturer's file): the menu's position for ←/→.
    std::optional<DemoCard> card;
    std::string demo;
};

}  // namespace rotlab::sandbox
