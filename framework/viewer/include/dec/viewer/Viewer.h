#pragma once
// The viewer: a window (or a hidden one, for screenshots) showing a mesh through one Mode, with
// orbit/pan/zoom, flat/smooth shading, wireframe, a status line, a help overlay and PNG
// screenshots. Exceptions from exercise code become messages; the viewer keeps running.

#include <dec/Mesh.h>
#include <dec/viewer/Image.h>
#include <dec/viewer/Mode.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace dec::viewer {

struct ViewerOptions {
    std::string meshName;     // shown in the title and status line, and used in screenshot names
    int width = 1280;         // window size (screen units)
    int height = 800;
    bool visible = true;      // false: a hidden window, for offscreen frames only
    bool showStatus = true;   // status line and help hint
    bool showLegend = true;   // colormap legend
    std::string buildLabel;   // e.g. "reference", shown in the status line
};

// No window or OpenGL context could be made, or the driver lacks what the viewer needs.
class ViewerError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Viewer final : public ModeContext {
public:
    // Opens the window and shows variant `variant` of `mode`. Throws ViewerError.
    Viewer(Mesh mesh, std::unique_ptr<Mode> mode, int variant, ViewerOptions options);
    ~Viewer() override;

    // Acts as if the characters were typed, in order ('S' = shift+s). Throws std::invalid_argument
    // for a character no key is bound to.
    void typeKeys(const std::string& keys);
    // Acts as if the surface were clicked at pixel (x, y), from the top left, of a width × height
    // frame (a miss does nothing).
    void click(double x, double y, int width, int height, bool shift);
    // Interactive loop until the window is closed.
    void run();
    // One frame of width × height pixels, drawn offscreen.
    Image render(int width, int height);
    // Mean time per frame over `frames` frames drawn as for the window (offscreen), each finished
    // by the GPU: wall-clock
    // milliseconds, and CPU milliseconds of this process (all threads; what a software renderer costs).
    struct FrameTime {
        double wallMs = 0;
        double cpuMs = 0;
    };
    FrameTime measureFrameTime(int width, int height, int frames);
    // 0 when every exercise call succeeded, 3 when one was not implemented, 1 when one failed otherwise.
    int failureStatus() const;
    // The full key and mouse help, as printed on the terminal.
    std::string helpText() const;

    Mesh& mesh() override;
    Scene& scene() override;
    void sceneChanged() override;
    void geometryChanged() override;
    void setFlatShading(bool on) override;
    void setWireframe(bool on) override;
    ViewAxes viewAxes() const override;
    void message(const std::string& text) override;
    bool attempt(const std::string& what, const std::function<void()>& work) override;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace dec::viewer
