#pragma once
// The viewer's built-in text font: printable ASCII drawn by hand on a 5×9 grid (7 rows above the
// baseline, 2 for descenders), so the viewer needs no font files.

#include <string>

namespace dec::viewer::font {

constexpr int kGlyphWidth = 5;
constexpr int kGlyphHeight = 9;
constexpr int kAdvance = 6;      // horizontal distance between characters
constexpr int kLineHeight = 11;  // vertical distance between lines

// Whether pixel (x, y) of the glyph for c is set, y = 0 at the top. Characters outside printable
// ASCII are drawn as a hollow box.
bool glyphPixel(char c, int x, int y);

// Width in font pixels of the longest line of text.
int textWidth(const std::string& text);
// Number of lines ('\n'-separated; an empty string is one line).
int lineCount(const std::string& text);

}  // namespace dec::viewer::font
