// The wheel in the browser must move the camera as one notch of the desktop's wheel does:
// Chrome's notch is deltaY = ±100 pixels, Firefox's ±3 lines, downwards positive.
#include "viewer/input.hpp"

#include <gtest/gtest.h>

namespace phong::viewer {
namespace {

TEST(WheelSteps, OneNotchIsOneDesktopStepInEveryDeltaMode) {
    EXPECT_FLOAT_EQ(wheelSteps(-100.0, 0), 1.0f) << "wheel up in pixels: towards the scene";
    EXPECT_FLOAT_EQ(wheelSteps(100.0, 0), -1.0f);
    EXPECT_FLOAT_EQ(wheelSteps(-3.0, 1), 1.0f) << "lines";
    EXPECT_FLOAT_EQ(wheelSteps(1.0, 2), -1.0f) << "pages";
    EXPECT_FLOAT_EQ(wheelSteps(-4.0, 0), 0.04f) << "a touchpad's small pixel deltas zoom smoothly";
}

TEST(WheelSteps, AFlickIsBoundedToFiveNotches) {
    EXPECT_FLOAT_EQ(wheelSteps(-10000.0, 0), 5.0f);
    EXPECT_FLOAT_EQ(wheelSteps(10000.0, 1), -5.0f);
}

} // namespace
} // namespace phong::viewer
