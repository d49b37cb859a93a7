// Touches into mouse actions, staged over frames (app/web/touch_gestures.h).
#include "app/web/touch_gestures.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace rotlab::app {

namespace {

// sandbox::zoomEye's factor per wheel click.
constexpr double kEyeDistancePerClick = 0.9;

bool inside(const Viewport& rect, Vec2 p) {
    return rect.width > 0.0 && rect.height > 0.0 && p.x >= rect.x && p.x < rect.x + rect.width &&
           p.y >= rect.y && p.y < rect.y + rect.height;
}

}  // namespace

double pinchClicks(double from, double to) {
    if (!(from > 0.0) || !(to > 0.0) || !std::isfinite(from) || !std::isfinite(to)) return 0.0;
    return std::log(to / from) / std::log(1.0 / kEyeDistancePerClick);
}

void stepPaneTab(sandbox::AppState& state, int direction) {
    using sandbox::PaneKind;
    int index = state.shownPane == PaneKind::MatrixLerp  ? 0
                : state.shownPane == PaneKind::EulerLerp ? 1
                : state.showS3                           ? 3
                                                         : 2;
    index = std::clamp(index + (direction > 0 ? 1 : direction < 0 ? -1 : 0), 0, 3);
    state.shownPane = index == 0 ? PaneKind::MatrixLerp
                      : index == 1 ? PaneKind::EulerLerp
                                   : PaneKind::QuatPower;
    state.showS3 = index == 3;
}

TouchGestures::Finger* TouchGestures::finger(std::int64_t id) {
    for (Finger& f : fingers_)
        if (f.id == id) return &f;
    return nullptr;
}

void TouchGestures::queue(PointerAction::Kind kind, Vec2 position, double clicks) {
    if (kind == PointerAction::Kind::Scroll && !pending_.empty() &&
        pending_.back().action.kind == kind && pending_.back().gesture == gesture_) {
        pending_.back().action.clicks += clicks;  // not yet applied: one scroll
        return;
    }
    pending_.push_back({{kind, position, clicks}, gesture_});
}

void TouchGestures::startPinch() {
    ++gesture_;
    mode_ = Mode::Pinch;
    pinchFrom_ = glm::length(fingers_[1].position - fingers_[0].position);
    pinchClicks_ = 0.0;
    queue(PointerAction::Kind::Move, (fingers_[0].position + fingers_[1].position) * 0.5);
}

void TouchGestures::touchStart(std::int64_t id, Vec2 position, const Viewport& tabs) {
    if (Finger* known = finger(id)) {
        known->position = position;
        return;
    }
    fingers_.push_back({id, position});
    if (fingers_.size() == 1) {
        ++gesture_;
        start_ = position;
        if (inside(tabs, position)) {
            mode_ = Mode::TabPending;  // a tap or a swipe: known when it lifts
        } else {
            mode_ = Mode::Drag;
            queue(PointerAction::Kind::Move, position);
            queue(PointerAction::Kind::Press, position);
        }
        return;
    }
    if (fingers_.size() != 2) return;  // a third finger changes nothing
    if (mode_ == Mode::Drag) {
        // The drag becomes a pinch: what it has not applied yet is dropped; a press already
        // applied is released where it was made, so the drag turns nothing.
        const bool pressWaiting = std::any_of(pending_.begin(), pending_.end(), [&](const Queued& q) {
            return q.gesture == gesture_ && q.action.kind == PointerAction::Kind::Press;
        });
        std::erase_if(pending_, [&](const Queued& q) { return q.gesture == gesture_; });
        if (!pressWaiting) {
            queue(PointerAction::Kind::Move, start_);
            queue(PointerAction::Kind::Release, start_);
        }
    }
    startPinch();
}

void TouchGestures::touchMove(std::int64_t id, Vec2 position) {
    Finger* moved = finger(id);
    if (!moved) return;
    moved->position = position;
    if (mode_ == Mode::Drag) {
        queue(PointerAction::Kind::Move, position);
    } else if (mode_ == Mode::Pinch && (id == fingers_[0].id || id == fingers_[1].id)) {
        const double distance = glm::length(fingers_[1].position - fingers_[0].position);
        if (!(pinchFrom_ > 0.0)) {
            pinchFrom_ = distance;  // the fingers began on one point
            return;
        }
        const double clicks = pinchClicks(pinchFrom_, distance);
        if (clicks != pinchClicks_) queue(PointerAction::Kind::Scroll, {0.0, 0.0}, clicks - pinchClicks_);
        pinchClicks_ = clicks;
    }
}

void TouchGestures::touchEnd(std::int64_t id, Vec2 position) {
    const auto lifted = std::find_if(fingers_.begin(), fingers_.end(),
                                     [&](const Finger& f) { return f.id == id; });
    if (lifted == fingers_.end()) return;
    fingers_.erase(lifted);
    switch (mode_) {
        case Mode::Drag:
            queue(PointerAction::Kind::Move, position);
            queue(PointerAction::Kind::Release, position);
            queue(PointerAction::Kind::Leave, position);
            mode_ = Mode::Idle;
            break;
        case Mode::TabPending: {
            const Vec2 travel = position - start_;
            if (std::abs(travel.x) >= kSwipeMinPixels && std::abs(travel.x) > 2.0 * std::abs(travel.y)) {
                queue(travel.x < 0.0 ? PointerAction::Kind::NextTab : PointerAction::Kind::PreviousTab,
                      position);
            } else {  // a tap: the button under where it landed
                queue(PointerAction::Kind::Move, start_);
                queue(PointerAction::Kind::Press, start_);
                queue(PointerAction::Kind::Release, start_);
                queue(PointerAction::Kind::Leave, start_);
            }
            mode_ = Mode::Idle;
            break;
        }
        case Mode::Pinch:
            if (fingers_.size() >= 2) {  // one of three lifted: the pinch goes on from here
                pinchFrom_ = glm::length(fingers_[1].position - fingers_[0].position);
                pinchClicks_ = 0.0;
            } else {
                mode_ = fingers_.empty() ? Mode::Idle : Mode::Lifting;
                if (fingers_.empty()) queue(PointerAction::Kind::Leave, position);
            }
            break;
        case Mode::Lifting:
        case Mode::Idle:
            if (fingers_.empty()) {
                if (mode_ == Mode::Lifting) queue(PointerAction::Kind::Leave, position);
                mode_ = Mode::Idle;
            }
            break;
    }
}

std::vector<PointerAction> TouchGestures::frameBegins() {
    ++frame_;
    std::vector<PointerAction> now;
    while (!pending_.empty()) {
        const PointerAction& action = pending_.front().action;
        const bool waits =
            (action.kind == PointerAction::Kind::Press && moveFrame_ == frame_) ||
            (action.kind == PointerAction::Kind::Release && pressFrame_ == frame_) ||
            (action.kind == PointerAction::Kind::Scroll && moveFrame_ == frame_) ||
            (action.kind == PointerAction::Kind::Leave && releaseFrame_ == frame_);
        if (waits) break;
        if (action.kind == PointerAction::Kind::Move) moveFrame_ = frame_;
        if (action.kind == PointerAction::Kind::Press) pressFrame_ = frame_;
        if (action.kind == PointerAction::Kind::Release) releaseFrame_ = frame_;
        now.push_back(action);
        pending_.pop_front();
    }
    return now;
}

}  // namespace rotlab::app
