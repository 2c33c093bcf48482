#pragma once
// The 2D layer over the picture: rectangles, text in the built-in font and colour bars, in pixel
// coordinates from the top-left corner. Calls collect geometry; draw() sends it in one batch.

#include "ShaderProgram.h"
#include "VertexArray.h"

#include <dec/viewer/Colormap.h>

#include <glm/vec4.hpp>

#include <memory>
#include <string>
#include <vector>

namespace dec::viewer {

class Overlay {
public:
    Overlay();
    ~Overlay();

    void rect(float x, float y, float width, float height, const glm::vec4& color);
    // Text with its first line's top-left corner at (x, y), each font pixel `scale` pixels wide.
    void text(float x, float y, const std::string& text, const glm::vec4& color, int scale);
    // A vertical colour bar, the top of the colormap at the top.
    void colorbar(float x, float y, float width, float height, Colormap map);

    // Draws everything collected into a viewport of the given size, then forgets it.
    void draw(int width, int height);

private:
    void quad(float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1, const glm::vec4& top,
              const glm::vec4& bottom);

    std::vector<float> vertices_;
    std::unique_ptr<ShaderProgram> program_;
    VertexArray array_;
    GLuint fontTexture_ = 0;
};

}  // namespace dec::viewer
