// ui::drawCaptions: each caption's box sits at the corner it names, text inside its margin,
// on the foreground draw list. Dear ImGui on the CPU only (a font atlas, no GL).
#include "ui/caption.h"

#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace rotlab::ui {
namespace {

struct Box {
    float x0 = FLT_MAX, y0 = FLT_MAX, x1 = -FLT_MAX, y1 = -FLT_MAX;
};

// A Dear ImGui context with its built-in font at 20 px and one frame begun.
class CaptionFrame : public ::testing::Test {
protected:
    void SetUp() override {
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        io.DisplaySize = {800.0f, 600.0f};
        io.DeltaTime = 1.0f / 60.0f;
        ImFontConfig config;
        config.SizePixels = 20.0f;
        font_ = io.Fonts->AddFontDefault(&config);
        unsigned char* pixels = nullptr;
        int width = 0, height = 0;
        io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
        ImGui::NewFrame();
    }
    void TearDown() override {
        ImGui::EndFrame();
        ImGui::DestroyContext();
    }

    // The bounding box of the vertices drawCaptions added for `caption`.
    Box drawnBox(const sandbox::Caption& caption) {
        ImDrawList* list = ImGui::GetForegroundDrawList();
        const int before = list->VtxBuffer.Size;
        drawCaptions({caption}, *font_);
        Box box;
        for (int i = before; i < list->VtxBuffer.Size; ++i) {
            const ImVec2 p = list->VtxBuffer[i].pos;
            box.x0 = std::min(box.x0, p.x);
            box.y0 = std::min(box.y0, p.y);
            box.x1 = std::max(box.x1, p.x);
            box.y1 = std::max(box.y1, p.y);
        }
        return box;
    }

    ImFont* font_ = nullptr;
};

TEST_F(CaptionFrame, BoxIsTheTextPlusAMarginOfPointThreeFontSizes) {
    const Vec2 size = captionBoxSize(*font_, "alpha = 0.25");
    const float textWidth = font_->CalcTextSizeA(20.0f, FLT_MAX, 0.0f, "alpha = 0.25").x;
    EXPECT_DOUBLE_EQ(size.x, std::ceil(textWidth) + 2 * 6.0);  // m = round(0.3 · 20) = 6
    EXPECT_DOUBLE_EQ(size.y, 20.0 + 2 * 6.0);
    EXPECT_GT(captionBoxSize(*font_, "alpha = 0.255").x, size.x);
}

TEST_F(CaptionFrame, EachCornerPutsTheBoxOnThatSideOfThePosition) {
    const std::string text = "constant speed";
    const Vec2 size = captionBoxSize(*font_, text);
    const Vec2 at{400.0, 300.0};
    struct Case {
        sandbox::Caption::Corner corner;
        double x0, y0;  // the box's expected top-left
    };
    for (const Case& c : {Case{sandbox::Caption::Corner::TopLeft, 400.0, 300.0},
                          Case{sandbox::Caption::Corner::TopRight, 400.0 - size.x, 300.0},
                          Case{sandbox::Caption::Corner::BottomLeft, 400.0, 300.0 - size.y},
                          Case{sandbox::Caption::Corner::BottomRight, 400.0 - size.x, 300.0 - size.y}}) {
        const Box box = drawnBox({text, at, c.corner});
        EXPECT_FLOAT_EQ(box.x0, static_cast<float>(c.x0));
        EXPECT_FLOAT_EQ(box.y0, static_cast<float>(c.y0));
        EXPECT_FLOAT_EQ(box.x1, static_cast<float>(c.x0 + size.x));
        EXPECT_FLOAT_EQ(box.y1, static_cast<float>(c.y0 + size.y));
    }
}

TEST_F(CaptionFrame, BoxCornersLandOnWholePixels) {
    const Box box = drawnBox({"x", {100.4, 50.6}, sandbox::Caption::Corner::TopLeft});
    EXPECT_FLOAT_EQ(box.x0, 100.0f);
    EXPECT_FLOAT_EQ(box.y0, 51.0f);
}

}  // namespace
}  // namespace rotlab::ui
