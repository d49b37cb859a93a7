// KeyReleaseQueue: a key release goes up only after a NewFrame has seen its key down (and a
// character typed after a modifier's release waits for it), in the
// order the two GLFW hosts call it — the window polls its events between frames (release,
// then poll), the page gets the browser's events before each animation frame.
#include "app/hosts/glfw_input.h"

#include <gtest/gtest.h>

#include <vector>

namespace rotlab::app {
namespace {

std::vector<int> keysOf(const std::vector<KeyReleaseQueue::Release>& releases) {
    std::vector<int> keys;
    for (const KeyReleaseQueue::Release& r : releases) keys.push_back(r.key);
    return keys;
}

TEST(KeyReleaseQueue, AKeyPressedAndReleasedBeforeAFrameStaysDownThroughThatFrame) {
    // The page: press and release arrive together, then the animation frame begins.
    KeyReleaseQueue queue;
    queue.defer({73, 31, 0});
    EXPECT_TRUE(queue.takeSeen().empty()) << "released before any NewFrame saw the key down";
    queue.frameBegins();  // this frame's NewFrame sees key 73 down
    EXPECT_EQ(keysOf(queue.takeSeen()), std::vector<int>{73});
    EXPECT_TRUE(queue.takeSeen().empty()) << "a release goes up once";
}

TEST(KeyReleaseQueue, TheWindowsPollBetweenFramesReleasesWhatThePreviousFrameSaw) {
    // The window: release the seen keys, poll (a press and its release arrive), begin the
    // frame; at the next poll the key goes up.
    KeyReleaseQueue queue;
    EXPECT_TRUE(queue.takeSeen().empty());
    queue.defer({67, 54, 2});
    queue.frameBegins();
    const std::vector<KeyReleaseQueue::Release> seen = queue.takeSeen();
    ASSERT_EQ(seen.size(), 1u);
    EXPECT_EQ(seen[0].key, 67);
    EXPECT_EQ(seen[0].scancode, 54);
    EXPECT_EQ(seen[0].mods, 2);
}

TEST(KeyReleaseQueue, ReleasesAfterAFrameBeganWaitForTheNextOneAndKeepTheirOrder) {
    KeyReleaseQueue queue;
    queue.defer({341, 37, 2});  // Ctrl
    queue.defer({67, 54, 2});   // C
    queue.frameBegins();
    queue.defer({86, 55, 2});   // V, after the frame began: its NewFrame may not have seen it
    EXPECT_EQ(keysOf(queue.takeSeen()), (std::vector<int>{341, 67}));
    EXPECT_TRUE(queue.takeSeen().empty());
    queue.frameBegins();
    EXPECT_EQ(keysOf(queue.takeSeen()), std::vector<int>{86});
}

TEST(KeyReleaseQueue, ACharacterTypedAfterAModifiersReleaseWaitsForItAndTheRestKeepTheirOrder) {
    // Ctrl, Q and Ctrl's release, then "a" and "b", all before one frame: the frame sees Ctrl
    // down (Ctrl+Q); "a" and "b" come with Ctrl's release, at the next frame. A character typed
    // after the frame began, while they wait, waits behind them.
    KeyReleaseQueue queue;
    EXPECT_FALSE(queue.holdCharacter('x')) << "nothing waiting: given at once";
    queue.defer({81, 24, 2});   // Q
    EXPECT_FALSE(queue.holdCharacter('y')) << "a plain key's release holds nothing back";
    queue.defer({341, 37, 0});  // Ctrl
    EXPECT_TRUE(queue.holdCharacter('a'));
    EXPECT_TRUE(queue.holdCharacter('b'));
    EXPECT_TRUE(queue.takeSeenCharacters().empty());
    queue.frameBegins();         // this frame's NewFrame sees Ctrl down
    EXPECT_TRUE(queue.holdCharacter('c')) << "behind the held ones";
    EXPECT_EQ(keysOf(queue.takeSeen()), (std::vector<int>{81, 341}));
    EXPECT_EQ(queue.takeSeenCharacters(), (std::vector<unsigned int>{'a', 'b'}));
    queue.frameBegins();
    EXPECT_EQ(queue.takeSeenCharacters(), std::vector<unsigned int>{'c'});
    EXPECT_FALSE(queue.holdCharacter('d')) << "nothing waiting any more";
}

}  // namespace
}  // namespace rotlab::app
