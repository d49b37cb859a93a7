// The web page's link codec (app/files/web_link.h): encodeURIComponent's bytes, its inverse, and the
// state a page address starts from.
#include "app/files/state_file.h"
#include "app/files/web_link.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include <random>
#include <string>

namespace {

using rotlab::app::decodeUriComponent;
using rotlab::app::encodeUriComponent;
using rotlab::app::serializeState;
using rotlab::app::stateFromLinkHash;
using rotlab::app::stateLinkHash;
using rotlab::sandbox::AppState;
using rotlab::sandbox::DragTarget;

TEST(WebLink, EncodesLikeJavaScriptsEncodeURIComponent) {
    // encodeURIComponent('{"a": [1.5, -2]} α~*\'()!_.') in any browser:
    EXPECT_EQ(encodeUriComponent("{\"a\": [1.5, -2]} \xCE\xB1~*'()!_."),
              "%7B%22a%22%3A%20%5B1.5%2C%20-2%5D%7D%20%CE%B1~*'()!_.");
    EXPECT_EQ(encodeUriComponent("#state=&?/+%"), "%23state%3D%26%3F%2F%2B%25");
}

TEST(WebLink, DecodeInvertsEncodeForEveryByteString) {
    std::mt19937 random(9);
    std::uniform_int_distribution<int> byte(0, 127);
    for (int trial = 0; trial < 200; ++trial) {
        std::string text;
        for (int i = 0; i < trial % 40; ++i) text.push_back(static_cast<char>(byte(random)));
        text += "\xE2\x80\x96";  // ‖, three UTF-8 bytes
        EXPECT_EQ(decodeUriComponent(encodeUriComponent(text)), text);
    }
}

TEST(WebLink, DecodeRejectsCutOffEscapesAndNonUtf8) {
    EXPECT_FALSE(decodeUriComponent("%7B%2"));
    EXPECT_FALSE(decodeUriComponent("%"));
    EXPECT_FALSE(decodeUriComponent("%G0"));
    EXPECT_FALSE(decodeUriComponent("%CE"));      // the first byte of α without its second
    EXPECT_FALSE(decodeUriComponent("%C0%80"));   // an overlong NUL
    EXPECT_FALSE(decodeUriComponent("%ED%A0%80"));  // a surrogate
    EXPECT_EQ(decodeUriComponent("a%20b"), "a b");
}

TEST(WebLink, StateSurvivesTheLinkRoundTrip) {
    AppState state;
    state.time = 0.125;
    state.target = DragTarget::Eye;
    state.keys[1] = rotlab::Rbt::fromRotation(rotlab::fromAxisAngle({0.3, 1.0, 0.6}, 2.0));
    const rotlab::app::LinkedState linked = stateFromLinkHash(stateLinkHash(state));
    EXPECT_EQ(linked.message, "");
    EXPECT_EQ(serializeState(linked.state), serializeState(state));
}

TEST(WebLink, NoHashIsTheDefaultStateWithoutAMessage) {
    AppState defaults;
    defaults.time = 0.75;
    for (const char* hash : {"", "#"}) {
        const rotlab::app::LinkedState linked = stateFromLinkHash(hash, defaults);
        EXPECT_EQ(linked.message, "") << hash;
        EXPECT_EQ(linked.state.time, 0.75) << hash;
    }
}

TEST(WebLink, BadOrTruncatedHashGivesTheDefaultStateAndOneLineSayingWhy) {
    AppState changed;
    changed.time = 0.9;
    const std::string good = stateLinkHash(changed);
    const AppState defaults;
    struct Case {
        std::string hash;
        std::string mentions;
    };
    const Case cases[] = {
        {good.substr(0, good.size() / 2), "link's state"},  // truncated mid-escape or mid-JSON
        {good.substr(0, good.size() - 1), "link's state"},
        {"#state=" + encodeUriComponent(R"({"version": 1, "alpha": "half"})"), "alpha"},
        {"#state=" + encodeUriComponent(R"({"version": 7})"), "version"},
        {"#state=", "link's state"},
        {"#elsewhere", "#state="},
    };
    for (const Case& c : cases) {
        const rotlab::app::LinkedState linked = stateFromLinkHash(c.hash, defaults);
        EXPECT_NE(linked.message.find(c.mentions), std::string::npos) << c.hash << ": " << linked.message;
        EXPECT_NE(linked.message.find("default state"), std::string::npos) << linked.message;
        EXPECT_EQ(linked.message.find('\n'), std::string::npos) << linked.message;
        EXPECT_EQ(serializeState(linked.state), serializeState(defaults)) << c.hash;
    }
}

// The link goes through the state codec's one validation: a member given twice and a card past
// its limits are refused there as in a file, naming the member.
TEST(WebLink, ALinkWithAMemberGivenTwiceOrAnOverlongCardIsRefusedNamingTheMember) {
    const AppState defaults;
    const rotlab::app::LinkedState twice =
        stateFromLinkHash("#state=" + encodeUriComponent(R"({"version": 2, "time": 0.5, "time": 0.75})"), defaults);
    EXPECT_EQ(twice.message,
              "this link's state was not read (state: time: given twice (each member may appear once)); "
              "showing the default state instead");
    EXPECT_EQ(twice.state.time, defaults.time);
    const rotlab::app::LinkedState card = stateFromLinkHash(
        "#state=" + encodeUriComponent(R"({"version": 2, "card": {"title": ")" + std::string(300, 'x') + R"("}})"),
        defaults);
    EXPECT_NE(card.message.find("state: card.title: too long: 300 bytes (at most 256)"), std::string::npos)
        << card.message;
    EXPECT_FALSE(card.state.card.has_value());
}

TEST(WebLink, DemoHashOpensTheDemoTheLoaderGivesOrSaysWhyNotInOneLine) {
    AppState demo;
    demo.time = 0.25;
    demo.card = rotlab::sandbox::DemoCard{"Title", "text", "claim"};
    std::string asked;
    const rotlab::app::LinkDemoLoader loader = [&](const std::string& name) {
        asked = name;
        if (name != "long-way") throw std::runtime_error("unknown demo '" + name + "'");
        return demo;
    };
    const AppState defaults;
    rotlab::app::LinkedState linked = stateFromLinkHash("#demo=long-way", defaults, loader);
    EXPECT_EQ(linked.message, "");
    EXPECT_EQ(linked.state.time, 0.25);
    ASSERT_TRUE(linked.state.card.has_value());
    EXPECT_EQ(linked.state.card->title, "Title");
    // The name is %-decoded; a bad one is the default state and the loader's own line.
    linked = stateFromLinkHash("#demo=no%20such", defaults, loader);
    EXPECT_EQ(asked, "no such");
    EXPECT_EQ(linked.message,
              "this link's demo was not opened (unknown demo 'no such'); showing the default state instead");
    EXPECT_EQ(serializeState(linked.state), serializeState(defaults));
    EXPECT_FALSE(linked.state.card.has_value());
    for (const char* hash : {"#demo=%4", "#demo=%FF"}) {
        linked = stateFromLinkHash(hash, defaults, loader);
        EXPECT_NE(linked.message.find("demo name is cut off"), std::string::npos) << hash;
        EXPECT_EQ(serializeState(linked.state), serializeState(defaults));
    }
    // Without a loader (a page built without demos) it says so.
    EXPECT_EQ(stateFromLinkHash("#demo=long-way", defaults).message,
              "this page has no demos; showing the default state instead");
}

TEST(WebLink, PaneShowsThatPaneAloneInAnyOrderBesideStateAndDemo) {
    using rotlab::sandbox::PaneKind;
    struct Case {
        const char* name;
        PaneKind pane;
        bool s3;
    };
    const AppState defaults;
    for (const Case& c : {Case{"matrix", PaneKind::MatrixLerp, false}, Case{"euler", PaneKind::EulerLerp, false},
                          Case{"quat", PaneKind::QuatPower, false}, Case{"s3", PaneKind::QuatPower, true}}) {
        const rotlab::app::LinkedState linked = stateFromLinkHash(std::string("#pane=") + c.name, defaults);
        EXPECT_EQ(linked.message, "") << c.name;
        EXPECT_TRUE(linked.state.soloPane) << c.name;
        EXPECT_EQ(linked.state.shownPane, c.pane) << c.name;
        EXPECT_EQ(linked.state.showS3, c.s3) << c.name;
    }
    AppState changed;
    changed.time = 0.125;
    changed.showS3 = true;  // pane=quat wins over the state's S³ view
    const std::string state = "state=" + encodeUriComponent(serializeState(changed));
    for (const std::string& hash : {"#pane=quat&" + state, "#" + state + "&pane=quat",
                                    "#" + state + "&pane=%71uat&"}) {
        const rotlab::app::LinkedState linked = stateFromLinkHash(hash, defaults);
        EXPECT_EQ(linked.message, "") << hash;
        EXPECT_EQ(linked.state.time, 0.125) << hash;
        EXPECT_TRUE(linked.state.soloPane) << hash;
        EXPECT_EQ(linked.state.shownPane, PaneKind::QuatPower) << hash;
        EXPECT_FALSE(linked.state.showS3) << hash;
    }
    AppState demo;
    demo.time = 0.25;
    const rotlab::app::LinkDemoLoader loader = [&](const std::string&) { return demo; };
    const rotlab::app::LinkedState fromDemo = stateFromLinkHash("#pane=euler&demo=long-way", defaults, loader);
    EXPECT_EQ(fromDemo.message, "");
    EXPECT_EQ(fromDemo.state.time, 0.25);
    EXPECT_TRUE(fromDemo.state.soloPane);
    EXPECT_EQ(fromDemo.state.shownPane, PaneKind::EulerLerp);
    // Without pane= every pane shows.
    EXPECT_FALSE(stateFromLinkHash("#" + state, defaults).state.soloPane);
}

TEST(WebLink, TheLinkWrittenBackKeepsPaneBesideTheState) {
    AppState state;
    state.time = 0.375;
    EXPECT_EQ(stateLinkHash(state).find("pane="), std::string::npos);
    state.soloPane = true;
    state.shownPane = rotlab::sandbox::PaneKind::QuatPower;
    const std::string hash = stateLinkHash(state);
    EXPECT_TRUE(hash.starts_with("#state="));
    EXPECT_TRUE(hash.ends_with("&pane=quat")) << hash;
    state.showS3 = true;
    EXPECT_TRUE(stateLinkHash(state).ends_with("&pane=s3"));
    state.shownPane = rotlab::sandbox::PaneKind::MatrixLerp;
    state.showS3 = false;
    const rotlab::app::LinkedState linked = stateFromLinkHash(stateLinkHash(state));
    EXPECT_EQ(linked.message, "");
    EXPECT_TRUE(linked.state.soloPane);
    EXPECT_EQ(linked.state.shownPane, rotlab::sandbox::PaneKind::MatrixLerp);
    EXPECT_EQ(linked.state.time, 0.375);
    EXPECT_EQ(stateLinkHash(linked.state), stateLinkHash(state));
}

TEST(WebLink, AnUnknownPartABadPaneOrAPartTwiceIsTheDefaultStateAndOneLine) {
    AppState changed;
    changed.time = 0.9;
    const std::string state = "state=" + encodeUriComponent(serializeState(changed));
    const AppState defaults;
    struct Case {
        std::string hash;
        std::string mentions;
    };
    const Case cases[] = {
        {"#pane=side", "pane= is 'side', expected matrix, euler, quat or s3"},
        {"#" + state + "&pane=QUAT", "'QUAT'"},
        {"#pane=%7", "pane name is cut off"},
        {"#" + state + "&zoom=2", "(it has 'zoom=2')"},
        {"#pane=quat&pane=euler", "pane= twice"},
        {"#" + state + "&" + state, "state= twice"},
        {"#" + state + "&demo=x", "both state= and demo="},
        {"#pane=quat&nonsense", "#state=…, #demo=… or #pane=…"},
        {"#zoom=%0A" + std::string(60, 'z'), "…')"},  // shown cut short, on one line
    };
    const rotlab::app::LinkDemoLoader loader = [&](const std::string&) { return changed; };
    for (const Case& c : cases) {
        const rotlab::app::LinkedState linked = stateFromLinkHash(c.hash, defaults, loader);
        EXPECT_NE(linked.message.find(c.mentions), std::string::npos) << c.hash << ": " << linked.message;
        EXPECT_NE(linked.message.find("default state"), std::string::npos) << linked.message;
        EXPECT_EQ(linked.message.find('\n'), std::string::npos) << linked.message;
        EXPECT_EQ(serializeState(linked.state), serializeState(defaults)) << c.hash;
        EXPECT_FALSE(linked.state.soloPane) << c.hash;
    }
}

}  // namespace

namespace {

TEST(WebLink, AStateTooLongForAnAddressHasNoLinkAndOneThatFitsHasItsOwn) {
    AppState s;
    const std::string full = stateLinkHash(s);
    EXPECT_EQ(rotlab::app::stateLinkHashWithin(s, full.size()), full);
    EXPECT_EQ(rotlab::app::stateLinkHashWithin(s, full.size() - 1), std::nullopt);
    // A recording of 50,000 keys is refused by its key count alone (no 10 MB serialized).
    s.keys.assign(50000, rotlab::Rbt::identity());
    s.keyTimes.clear();
    s.time = 0.0;
    EXPECT_EQ(rotlab::app::stateLinkHashWithin(s), std::nullopt);
    // 2,000 identity keys fit 1 MiB, as they serialize.
    s.keys.resize(2000);
    const std::optional<std::string> fits = rotlab::app::stateLinkHashWithin(s);
    ASSERT_TRUE(fits.has_value());
    EXPECT_LE(fits->size(), rotlab::app::kMaxLinkBytes);
    EXPECT_EQ(stateFromLinkHash(*fits).state.keys.size(), 2000u);
}

}  // namespace
