#include "Window.h"

#include <stdexcept>

namespace dec::viewer {
namespace {

std::string lastError;

void recordError(int, const char* description) { lastError = description ? description : "unknown GLFW error"; }

WindowInput* inputOf(GLFWwindow* w) { return static_cast<WindowInput*>(glfwGetWindowUserPointer(w)); }

}  // namespace

Window::Window(int width, int height, const std::string& title, bool visible)
{
    glfwSetErrorCallback(recordError);
    if (!glfwInit())
        throw std::runtime_error("cannot start GLFW (" + lastError +
                                 "); without a display, run under `xvfb-run -a` or use --screenshot");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
        glfwTerminate();
        throw std::runtime_error("cannot open an OpenGL 3.3 window (" + lastError + ")");
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(1);
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) {
        if (WindowInput* in = inputOf(w); in && action != GLFW_RELEASE) in->key(key, mods);
    });
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int mods) {
        if (WindowInput* in = inputOf(w)) in->mouseButton(button, action == GLFW_PRESS, mods);
    });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
        if (WindowInput* in = inputOf(w)) in->cursor(x, y);
    });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) {
        if (WindowInput* in = inputOf(w)) in->scroll(dy);
    });
    glfwSetFramebufferSizeCallback(window_, [](GLFWwindow* w, int, int) {
        if (WindowInput* in = inputOf(w)) in->resized();
    });
    glfwSetWindowRefreshCallback(window_, [](GLFWwindow* w) {
        if (WindowInput* in = inputOf(w)) in->resized();
    });
}

Window::~Window()
{
    glfwDestroyWindow(window_);
    glfwTerminate();
}

void Window::setInput(WindowInput* input) { glfwSetWindowUserPointer(window_, input); }
bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }
void Window::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::swapBuffers() { glfwSwapBuffers(window_); }
void Window::waitEvents(double timeoutSeconds) { glfwWaitEventsTimeout(timeoutSeconds); }
double Window::time() const { return glfwGetTime(); }

int Window::framebufferWidth() const
{
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return w;
}

int Window::framebufferHeight() const
{
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return h;
}

double Window::pixelRatio() const
{
    int w = 0, h = 0, fw = 0, fh = 0;
    glfwGetWindowSize(window_, &w, &h);
    glfwGetFramebufferSize(window_, &fw, &fh);
    return w > 0 ? static_cast<double>(fw) / w : 1.0;
}

}  // namespace dec::viewer
