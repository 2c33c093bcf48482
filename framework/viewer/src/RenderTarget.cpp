#include "RenderTarget.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace dec::viewer {

RenderTarget::~RenderTarget() { release(); }

void RenderTarget::release()
{
    if (multisampled_) glDeleteFramebuffers(1, &multisampled_);
    if (resolved_) glDeleteFramebuffers(1, &resolved_);
    GLuint buffers[] = {colorSamples_, depthSamples_, colorResolved_};
    glDeleteRenderbuffers(3, buffers);
    multisampled_ = resolved_ = colorSamples_ = depthSamples_ = colorResolved_ = 0;
}

void RenderTarget::bind(int width, int height, int samples)
{
    if (width != width_ || height != height_ || samples != requestedSamples_ || !multisampled_) {
        release();
        GLint maxSamples = 0, maxSize = 0;
        glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
        glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
        if (width < 1 || height < 1 || width > maxSize || height > maxSize)
            throw std::runtime_error("cannot render a " + std::to_string(width) + "x" + std::to_string(height) +
                                     " frame: the OpenGL driver allows at most " + std::to_string(maxSize) + " pixels a side");
        requestedSamples_ = samples;
        samples_ = std::clamp(samples, 0, std::max(maxSamples, 0));
        width_ = width;
        height_ = height;

        glGenRenderbuffers(1, &colorSamples_);
        glBindRenderbuffer(GL_RENDERBUFFER, colorSamples_);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width, height);
        glGenRenderbuffers(1, &depthSamples_);
        glBindRenderbuffer(GL_RENDERBUFFER, depthSamples_);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH_COMPONENT24, width, height);
        glGenFramebuffers(1, &multisampled_);
        glBindFramebuffer(GL_FRAMEBUFFER, multisampled_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorSamples_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depthSamples_);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error("the OpenGL driver cannot create a multisampled framebuffer");

        glGenRenderbuffers(1, &colorResolved_);
        glBindRenderbuffer(GL_RENDERBUFFER, colorResolved_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
        glGenFramebuffers(1, &resolved_);
        glBindFramebuffer(GL_FRAMEBUFFER, resolved_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorResolved_);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error("the OpenGL driver cannot create a framebuffer");
    }
    glBindFramebuffer(GL_FRAMEBUFFER, multisampled_);
    glViewport(0, 0, width_, height_);
}

void RenderTarget::blitToWindow() const
{
    glBindFramebuffer(GL_READ_FRAMEBUFFER, multisampled_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Image RenderTarget::read() const
{
    glBindFramebuffer(GL_READ_FRAMEBUFFER, multisampled_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    Image bottomUp(width_, height_);
    glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, bottomUp.rgb.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    Image image(width_, height_);
    const std::size_t stride = static_cast<std::size_t>(width_) * 3;
    for (int y = 0; y < height_; ++y)
        std::copy_n(bottomUp.rgb.begin() + static_cast<long>(stride * static_cast<std::size_t>(height_ - 1 - y)), stride,
                    image.rgb.begin() + static_cast<long>(stride * static_cast<std::size_t>(y)));
    return image;
}

}  // namespace dec::viewer
