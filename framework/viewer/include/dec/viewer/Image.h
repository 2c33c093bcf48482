#pragma once
// An 8-bit RGB picture: what a screenshot reads back and what PNG files hold.

#include <array>
#include <cstdint>
#include <vector>

namespace dec::viewer {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb;  // 3 bytes per pixel, rows from the top, left to right

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3, 0) {}

    // The red, green and blue bytes of pixel (x, y), y counted from the top.
    std::array<std::uint8_t, 3> pixel(int x, int y) const
    {
        const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
        return {rgb[i], rgb[i + 1], rgb[i + 2]};
    }
    void setPixel(int x, int y, std::array<std::uint8_t, 3> c)
    {
        const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
        rgb[i] = c[0], rgb[i + 1] = c[1], rgb[i + 2] = c[2];
    }
};

}  // namespace dec::viewer
