#pragma once
// An offscreen multisampled framebuffer of any size (not limited by the window or the screen),
// copied to the window or read back as an image once the frame is drawn.

#include "GL.h"

#include <dec/viewer/Image.h>

namespace dec::viewer {

class RenderTarget {
public:
    RenderTarget() = default;
    ~RenderTarget();
    RenderTarget(const RenderTarget&) = delete;
    RenderTarget& operator=(const RenderTarget&) = delete;

    // Makes the target width × height with up to `samples` samples per pixel (0: no
    // multisampling), re-allocating only when something changed, and binds it.
    void bind(int width, int height, int samples);
    // Copies the finished frame into the window's framebuffer.
    void blitToWindow() const;
    // Resolves the samples and reads the frame back, top row first.
    Image read() const;

    int width() const { return width_; }
    int height() const { return height_; }

private:
    void release();

    int width_ = 0, height_ = 0, samples_ = 0, requestedSamples_ = -1;
    GLuint multisampled_ = 0, colorSamples_ = 0, depthSamples_ = 0;
    GLuint resolved_ = 0, colorResolved_ = 0;
};

}  // namespace dec::viewer
