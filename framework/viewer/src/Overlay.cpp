#include "Overlay.h"

#include "Shaders.h"

#include <dec/viewer/BitmapFont.h>

namespace dec::viewer {
namespace {

// The atlas holds printable ASCII (95 glyphs) and a box for anything else, side by side with one
// empty column and row between them.
constexpr int kAtlasGlyphs = 96;
constexpr int kCellWidth = font::kGlyphWidth + 1;
constexpr int kAtlasWidth = kAtlasGlyphs * kCellWidth;
constexpr int kAtlasHeight = font::kGlyphHeight + 1;

int atlasSlot(unsigned char c) { return c >= 32 && c <= 126 ? c - 32 : kAtlasGlyphs - 1; }

}  // namespace

Overlay::Overlay() : array_({2, 2, 4})
{
    program_ = std::make_unique<ShaderProgram>("overlay", shaders::overlayVertex, nullptr, shaders::overlayFragment);
    std::vector<unsigned char> pixels(static_cast<std::size_t>(kAtlasWidth * kAtlasHeight), 0);
    for (int slot = 0; slot < kAtlasGlyphs; ++slot) {
        const char c = slot < 95 ? static_cast<char>(32 + slot) : '\x7f';
        for (int y = 0; y < font::kGlyphHeight; ++y)
            for (int x = 0; x < font::kGlyphWidth; ++x)
                if (font::glyphPixel(c, x, y)) pixels[static_cast<std::size_t>(y * kAtlasWidth + slot * kCellWidth + x)] = 255;
    }
    glGenTextures(1, &fontTexture_);
    glBindTexture(GL_TEXTURE_2D, fontTexture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, kAtlasWidth, kAtlasHeight, 0, GL_RED, GL_UNSIGNED_BYTE, pixels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

Overlay::~Overlay() { glDeleteTextures(1, &fontTexture_); }

void Overlay::quad(float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1, const glm::vec4& top,
                   const glm::vec4& bottom)
{
    const float corners[6][4] = {{x0, y0, u0, v0}, {x1, y0, u1, v0}, {x1, y1, u1, v1},
                                 {x0, y0, u0, v0}, {x1, y1, u1, v1}, {x0, y1, u0, v1}};
    for (const auto& c : corners) {
        const glm::vec4& color = c[1] == y0 ? top : bottom;
        vertices_.insert(vertices_.end(), {c[0], c[1], c[2], c[3], color.r, color.g, color.b, color.a});
    }
}

void Overlay::rect(float x, float y, float width, float height, const glm::vec4& color)
{
    quad(x, y, x + width, y + height, -1, -1, -1, -1, color, color);
}

void Overlay::text(float x, float y, const std::string& text, const glm::vec4& color, int scale)
{
    const float s = static_cast<float>(scale);
    float penX = x, penY = y;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c == '\n') {
            penX = x;
            penY += font::kLineHeight * s;
            continue;
        }
        if ((c & 0xC0) == 0x80) continue;  // UTF-8 continuation byte: the lead byte drew the box
        if (c != ' ') {
            const float u0 = static_cast<float>(atlasSlot(c) * kCellWidth) / kAtlasWidth;
            const float u1 = u0 + static_cast<float>(font::kGlyphWidth) / kAtlasWidth;
            const float v1 = static_cast<float>(font::kGlyphHeight) / kAtlasHeight;
            quad(penX, penY, penX + font::kGlyphWidth * s, penY + font::kGlyphHeight * s, u0, 0, u1, v1, color, color);
        }
        penX += font::kAdvance * s;
    }
}

void Overlay::colorbar(float x, float y, float width, float height, Colormap map)
{
    constexpr int steps = 48;
    for (int i = 0; i < steps; ++i) {
        const double tTop = 1.0 - static_cast<double>(i) / steps, tBottom = 1.0 - static_cast<double>(i + 1) / steps;
        const float y0 = y + height * static_cast<float>(i) / steps, y1 = y + height * static_cast<float>(i + 1) / steps;
        quad(x, y0, x + width, y1, -1, -1, -1, -1, glm::vec4(colormapColor(map, tTop), 1.0f),
             glm::vec4(colormapColor(map, tBottom), 1.0f));
    }
}

void Overlay::draw(int width, int height)
{
    if (vertices_.empty()) return;
    array_.upload(vertices_);
    vertices_.clear();
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    program_->use();
    program_->set("uViewport", glm::vec2(width, height));
    program_->set("uFont", 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, fontTexture_);
    array_.draw(GL_TRIANGLES);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
}

}  // namespace dec::viewer
