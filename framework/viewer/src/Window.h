#pragma once
// The GLFW window and its OpenGL 3.3 core context. A hidden window still gives a context, which
// is all offscreen rendering needs (under Xvfb on a machine without a GPU, Mesa's llvmpipe).

#include "GL.h"

#include <string>

namespace dec::viewer {

// Receives the window's input, in window coordinates (which may differ from framebuffer pixels).
class WindowInput {
public:
    virtual ~WindowInput() = default;
    virtual void key(int key, int mods) = 0;                        // a press or repeat
    virtual void mouseButton(int button, bool pressed, int mods) = 0;
    virtual void cursor(double x, double y) = 0;
    virtual void scroll(double dy) = 0;
    virtual void resized() = 0;
};

class Window {
public:
    // Throws std::runtime_error with GLFW's reason when no window or context can be made.
    Window(int width, int height, const std::string& title, bool visible);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    void setInput(WindowInput* input);
    bool shouldClose() const;
    void requestClose();
    void swapBuffers();
    void waitEvents(double timeoutSeconds);

    // Size of the framebuffer in pixels, and pixels per window unit (2 on many HiDPI screens).
    int framebufferWidth() const;
    int framebufferHeight() const;
    double pixelRatio() const;
    double time() const;

private:
    GLFWwindow* window_ = nullptr;
};

}  // namespace dec::viewer
