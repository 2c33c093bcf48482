#include <dec/viewer/Viewer.h>

#include "Renderer.h"
#include "Window.h"

#include <dec/NotImplemented.h>
#include <dec/viewer/BitmapFont.h>
#include <dec/viewer/Camera.h>
#include <dec/viewer/KeyBindings.h>
#include <dec/viewer/Png.h>

#include <algorithm>
#include <time.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

namespace dec::viewer {
namespace {

// Font pixels are drawn as scale × scale squares: 1 up to 750 pixels tall, then 2, 3 ...
int textScale(int frameHeight) { return std::max(1, static_cast<int>(std::lround(frameHeight / 500.0))); }

// Cuts text to at most `columns` characters, marking the cut with "...".
std::string fitColumns(const std::string& text, int columns)
{
    if (columns <= 3 || static_cast<int>(text.size()) <= columns) return text;
    return text.substr(0, static_cast<std::size_t>(columns - 3)) + "...";
}

glm::vec3 toGlm(const Vector3& v) { return {float(v.x()), float(v.y()), float(v.z())}; }

const glm::vec4 kPanel{0.08f, 0.09f, 0.11f, 0.78f};
const glm::vec4 kText{0.95f, 0.95f, 0.95f, 1.0f};
const glm::vec4 kErrorText{1.0f, 0.55f, 0.45f, 1.0f};
const glm::vec4 kDim{0.70f, 0.72f, 0.76f, 1.0f};

}  // namespace

struct Viewer::Impl final : WindowInput {
    Impl(Viewer& owner, Mesh mesh, std::unique_ptr<Mode> mode, ViewerOptions options);

    void startMode(int variant);
    void bindCoreKeys();
    void selectVariant(int index);
    // Frames the mesh as it is now; the camera is fitted when the next frame's size is known.
    void requestFit()
    {
        // The sphere around the bounding box centre through the farthest vertex.
        fitCentre = 0.5 * (mesh.boundingBoxMin() + mesh.boundingBoxMax());
        fitRadius = 0.0;
        for (const Vector3& p : mesh.position) fitRadius = std::max(fitRadius, (p - fitCentre).norm());
        fitPending = true;
        redraw = true;
    }

    bool planeShown() const { return !scene.planePositions.empty(); }
    bool surfaceShown() const { return !(planeShown() && scene.planeAlone); }
    // The 3D view: the whole frame, its left half beside a flat view, or (flat view alone) the
    // whole frame again, only for fitting the camera.
    Viewport mainViewport(int w, int h) const
    {
        return planeShown() && !scene.planeAlone ? Viewport{0, 0, w / 2, h} : Viewport{0, 0, w, h};
    }
    // Window frames skip multisampling on software renderers, to stay interactive; images never do.
    void drawFrame(int width, int height, bool forWindow);
    void drawOverlay(int width, int height);
    void drawStatus(Overlay& o, int width, int height, int s);
    void drawLegend(Overlay& o, int width, int s);
    void drawHelp(Overlay& o, int height, int s);
    std::string helpText() const;
    void saveScreenshot();
    void showError(const std::string& text);
    void trigger(KeyChord chord);

    // WindowInput
    void key(int key, int mods) override;
    void mouseButton(int button, bool pressed, int mods) override;
    void cursor(double x, double y) override;
    void scroll(double dy) override;
    void resized() override { redraw = true; }
    void click(double x, double y, bool shift);
    // A click at pixel (px, py) of a width × height frame.
    void clickPixel(double px, double py, int width, int height, bool shift);
    void fitIfPending(const Viewport& main)
    {
        if (!fitPending) return;
        camera.fit(toGlm(fitCentre), static_cast<float>(fitRadius), main.aspect());
        fitPending = false;
    }

    Viewer& owner;  // the ModeContext handed to the mode
    ViewerOptions options;
    Mesh mesh;
    std::unique_ptr<Mode> mode;
    std::vector<ModeVariant> variants;
    int variant = 0;
    Scene scene;
    std::vector<Vector3> normals;  // the viewer's own shading normals
    bool sceneDirty = true;

    Camera camera;
    bool fitPending = true;
    Vector3 fitCentre = Vector3::Zero();
    double fitRadius = 1.0;
    DisplaySettings display;
    bool showHelp = false;
    KeyBindings coreKeys, modeKeys;
    std::string lastMessage;
    bool lastIsError = false;
    int failure = 0;

    double cursorX = 0, cursorY = 0, pressX = 0, pressY = 0;
    int pressedButton = -1, pressMods = 0;
    bool dragging = false;
    bool redraw = true;

    // The window owns the GL context, so it is declared before (and destroyed after) the renderer.
    std::unique_ptr<Window> window;
    std::unique_ptr<Renderer> renderer;
};

Viewer::Impl::Impl(Viewer& o, Mesh m, std::unique_ptr<Mode> md, ViewerOptions opts)
    : owner(o), options(std::move(opts)), mesh(std::move(m)), mode(std::move(md))
{
    try {
        window = std::make_unique<Window>(options.width, options.height, "viewer: " + options.meshName, options.visible);
        renderer = std::make_unique<Renderer>();
    } catch (const std::exception& e) {
        renderer.reset();
        window.reset();
        throw ViewerError(e.what());
    }
    normals = shadingNormals(mesh);
    requestFit();  // framing the mesh as loaded, before any key can change it
    window->setInput(this);
}

void Viewer::Impl::startMode(int initial)
{
    variants = mode->variants();
    if (variants.empty()) throw ViewerError("mode '" + mode->title() + "' has no variants");
    for (std::size_t i = 0; i < variants.size() && i < 9; ++i)
        coreKeys.add(static_cast<char>('1' + i), variants[i].label, [this, i] { selectVariant(static_cast<int>(i)); });
    bindCoreKeys();
    owner.attempt("setting up " + mode->title(), [&] {
        mode->bindKeys(owner, modeKeys);
        mode->start(owner);
    });
    selectVariant(std::clamp(initial, 0, static_cast<int>(variants.size()) - 1));
}

void Viewer::Impl::bindCoreKeys()
{
    auto toggleHelp = [this] {
        showHelp = !showHelp;
        if (showHelp) std::cout << helpText();
    };
    coreKeys.add('h', "show or hide this help", toggleHelp);
    coreKeys.add({'/', true}, "?", "show or hide this help", toggleHelp, false);
    coreKeys.add({Key::F1, false}, "F1", "show or hide this help", toggleHelp, false);
    coreKeys.add({Key::Tab, false}, "tab", "next variant", [this] { selectVariant((variant + 1) % static_cast<int>(variants.size())); });
    coreKeys.add('f', "flat or smooth shading", [this] { display.flat = !display.flat; });
    coreKeys.add('w', "wireframe on or off", [this] { display.wireframe = !display.wireframe; });
    coreKeys.add('c', "reset the camera", [this] {
        camera.resetOrientation();
        requestFit();
    });
    coreKeys.add('p', "save a screenshot (PNG)", [this] { saveScreenshot(); });
    const float step = 0.15f;
    coreKeys.add({Key::Left, false}, "arrows", "orbit", [this, step] { camera.orbit(-step, 0); });
    coreKeys.add({Key::Right, false}, "right", "orbit", [this, step] { camera.orbit(step, 0); }, false);
    coreKeys.add({Key::Up, false}, "up", "orbit", [this, step] { camera.orbit(0, -step); }, false);
    coreKeys.add({Key::Down, false}, "down", "orbit", [this, step] { camera.orbit(0, step); }, false);
    coreKeys.add({Key::Left, true}, "shift+arrows", "pan", [this] { camera.pan(-20, 0, 400); });
    coreKeys.add({Key::Right, true}, "shift+right", "pan", [this] { camera.pan(20, 0, 400); }, false);
    coreKeys.add({Key::Up, true}, "shift+up", "pan", [this] { camera.pan(0, -20, 400); }, false);
    coreKeys.add({Key::Down, true}, "shift+down", "pan", [this] { camera.pan(0, 20, 400); }, false);
    coreKeys.add('=', "zoom in (also + and page up)", [this] { camera.zoom(0.85f); });
    coreKeys.add({'=', true}, "+", "zoom in", [this] { camera.zoom(0.85f); }, false);
    coreKeys.add({Key::PageUp, false}, "page up", "zoom in", [this] { camera.zoom(0.85f); }, false);
    coreKeys.add('-', "zoom out (also page down)", [this] { camera.zoom(1.0f / 0.85f); });
    coreKeys.add({Key::PageDown, false}, "page down", "zoom out", [this] { camera.zoom(1.0f / 0.85f); }, false);
    coreKeys.add('q', "quit (also escape)", [this] { window->requestClose(); });
    coreKeys.add({Key::Escape, false}, "escape", "quit", [this] { window->requestClose(); }, false);
}

void Viewer::Impl::selectVariant(int index)
{
    variant = index;
    lastMessage.clear();  // a message about the previous view would mislead
    owner.attempt("showing " + variants[static_cast<std::size_t>(index)].label,
                  [&] { mode->select(owner, index); });
    sceneDirty = true;
    redraw = true;
}

void Viewer::Impl::drawFrame(int width, int height, bool forWindow)
{
    const Viewport main = mainViewport(width, height);
    fitIfPending(main);
    if (sceneDirty) {
        renderer->upload(mesh, scene, normals);
        sceneDirty = false;
    }
    renderer->beginFrame(width, height, !(forWindow && renderer->softwareRenderer()));
    if (!surfaceShown()) {
        renderer->drawPlane({0, 0, width, height}, display);
    } else {
        renderer->drawSurface(camera, main, display);
        if (planeShown()) {
            renderer->drawPlane({main.width, 0, width - main.width, height}, display);
            renderer->overlay().rect(static_cast<float>(main.width) - 1.0f, 0.0f, 2.0f, static_cast<float>(height),
                                     {0.6f, 0.6f, 0.6f, 1.0f});
        }
    }
    drawOverlay(width, height);
}

void Viewer::Impl::drawOverlay(int width, int height)
{
    const int s = textScale(height);
    Overlay& o = renderer->overlay();
    if (options.showLegend) drawLegend(o, width, s);
    if (options.showStatus) drawStatus(o, width, height, s);
    if (showHelp) drawHelp(o, height, s);
}

// Two lines: the mode, its variant and parameters; then the last message (if any) and the mesh.
void Viewer::Impl::drawStatus(Overlay& o, int width, int height, int s)
{
    std::string modeLine = mode->title() + ": " + variants[static_cast<std::size_t>(variant)].label;
    const std::string extra = mode->status();
    if (!extra.empty()) modeLine += "  |  " + extra;
    const std::size_t slash = options.meshName.find_last_of('/');
    std::ostringstream meshLine;
    meshLine << (slash == std::string::npos ? options.meshName : options.meshName.substr(slash + 1)) << "  V "
             << mesh.nVertices() << "  E " << mesh.nEdges() << "  F " << mesh.nFaces();
    if (!options.buildLabel.empty()) meshLine << "  [" << options.buildLabel << "]";
    const std::string hint = "h: help";

    const float pad = 4.0f * static_cast<float>(s), lineHeight = static_cast<float>(font::kLineHeight * s);
    const float advance = static_cast<float>(font::kAdvance * s);
    const float top = static_cast<float>(height) - 2 * lineHeight - 2 * pad;
    const int columns = static_cast<int>((static_cast<float>(width) - 2 * pad) / advance);
    o.rect(0, top, static_cast<float>(width), static_cast<float>(height) - top, kPanel);
    o.text(pad, top + pad, fitColumns(modeLine, columns - static_cast<int>(hint.size()) - 2), kText, s);
    o.text(static_cast<float>(width) - pad - static_cast<float>(font::textWidth(hint) * s), top + pad, hint, kDim, s);
    float x = pad;
    if (!lastMessage.empty()) {
        const std::string shown = fitColumns(lastMessage, columns);
        o.text(x, top + pad + lineHeight, shown, lastIsError ? kErrorText : kText, s);
        x += advance * static_cast<float>(shown.size() + 5);
    }
    const int left = static_cast<int>((static_cast<float>(width) - pad - x) / advance);
    if (left > 8) o.text(x, top + pad + lineHeight, fitColumns(meshLine.str(), left), kDim, s);
}

void Viewer::Impl::drawLegend(Overlay& o, int width, int s)
{
    using Source = SurfaceColoring::Source;
    const SurfaceColoring& c = scene.coloring;
    if (c.legend.empty() || (c.source != Source::VertexScalar && c.source != Source::FaceScalar)) return;
    const float f = static_cast<float>(s), pad = 6 * f;
    // The middle label only for ranges centred on zero, where it reads "0".
    const bool centred = c.range.max > 0 && std::abs(c.range.min + c.range.max) <= 1e-12 * c.range.max;
    const std::string labels[3] = {formatValue(c.range.max), centred ? "0" : "", formatValue(c.range.min)};
    int labelWidth = 0;
    for (const std::string& l : labels) labelWidth = std::max(labelWidth, font::textWidth(l) * s);
    const float barWidth = 12 * f, barHeight = 110 * f, glyph = font::kGlyphHeight * f;
    const float inner = std::max(barWidth + pad + static_cast<float>(labelWidth), static_cast<float>(font::textWidth(c.legend) * s));
    const float x = static_cast<float>(width) - inner - 3 * pad, y = pad;
    o.rect(x, y, inner + 2 * pad, barHeight + 2.5f * glyph + 2 * pad, kPanel);
    o.text(x + pad, y + pad, c.legend, kText, s);
    const float barTop = y + pad + 1.5f * glyph + 0.5f * glyph;
    o.colorbar(x + pad, barTop, barWidth, barHeight, c.colormap);
    for (int i = 0; i < 3; ++i)
        o.text(x + 2 * pad + barWidth, barTop + 0.5f * barHeight * static_cast<float>(i) - 0.4f * glyph, labels[i], kText, s);
}

void Viewer::Impl::drawHelp(Overlay& o, int height, int s)
{
    const std::string text = helpText();
    const float f = static_cast<float>(s), pad = 6 * f;
    const float w = static_cast<float>(font::textWidth(text) * s) + 2 * pad;
    const float h = std::min(static_cast<float>(font::lineCount(text) * font::kLineHeight * s) + 2 * pad, static_cast<float>(height));
    o.rect(0, 0, w, h, kPanel);
    o.text(pad, pad, text, kText, s);
}

std::string Viewer::Impl::helpText() const
{
    std::string text = mode->title() + " [" + options.meshName + "]\n\nmouse:\n"
                       "  left drag            orbit\n"
                       "  right or ctrl+drag   pan (middle drag too)\n"
                       "  wheel                zoom\n";
    const std::string click = mode->clickHelp();
    if (!click.empty()) text += "  " + click + "\n";
    const std::string own = modeKeys.helpText();
    if (!own.empty()) text += "\n" + mode->title() + " keys:\n" + own;
    text += "\nkeys:\n" + coreKeys.helpText();
    return text;
}

void Viewer::Impl::saveScreenshot()
{
    std::string stem = options.meshName;
    const std::size_t slash = stem.find_last_of('/');
    if (slash != std::string::npos) stem = stem.substr(slash + 1);
    if (stem.size() > 4 && stem.substr(stem.size() - 4) == ".obj") stem.resize(stem.size() - 4);
    std::string name;
    for (int i = 1; i < 10000; ++i) {
        char number[8];
        std::snprintf(number, sizeof number, "%03d", i);
        name = stem + "-" + variants[static_cast<std::size_t>(variant)].name + "-" + number + ".png";
        if (!std::ifstream(name)) break;
    }
    owner.attempt("saving a screenshot", [&] {
        writePNG(owner.render(window->framebufferWidth(), window->framebufferHeight()), name);
        owner.message("saved " + name);
    });
}

void Viewer::Impl::showError(const std::string& text)
{
    lastMessage = text;
    lastIsError = true;
    std::cerr << text << std::endl;
    redraw = true;
}

void Viewer::Impl::trigger(KeyChord chord)
{
    owner.attempt("handling a key", [&] {
        if (!modeKeys.trigger(chord)) coreKeys.trigger(chord);
    });
    redraw = true;
}

void Viewer::Impl::key(int key, int mods) { trigger({key, (mods & GLFW_MOD_SHIFT) != 0}); }

void Viewer::Impl::mouseButton(int button, bool pressed, int mods)
{
    if (pressed) {
        pressedButton = button;
        pressMods = mods;
        pressX = cursorX;
        pressY = cursorY;
        dragging = false;
        return;
    }
    if (button == pressedButton && button == GLFW_MOUSE_BUTTON_LEFT && !dragging)
        click(pressX, pressY, (pressMods & GLFW_MOD_SHIFT) != 0);
    pressedButton = -1;
}

void Viewer::Impl::cursor(double x, double y)
{
    const double dx = x - cursorX, dy = y - cursorY;
    cursorX = x;
    cursorY = y;
    if (pressedButton < 0) return;
    if (!dragging && std::hypot(x - pressX, y - pressY) > 3.0) dragging = true;
    if (!dragging) return;
    const double ratio = window->pixelRatio();
    const int windowHeight = static_cast<int>(window->framebufferHeight() / ratio);
    const bool pan = pressedButton != GLFW_MOUSE_BUTTON_LEFT || (pressMods & GLFW_MOD_CONTROL);
    if (pan) {
        camera.pan(static_cast<float>(dx), static_cast<float>(dy), windowHeight);
    } else {
        const float perPixel = 3.0f / static_cast<float>(std::max(windowHeight, 1));
        camera.orbit(static_cast<float>(dx) * perPixel, static_cast<float>(dy) * perPixel);
    }
    redraw = true;
}

void Viewer::Impl::scroll(double dy)
{
    camera.zoom(static_cast<float>(std::pow(0.88, dy)));
    redraw = true;
}

void Viewer::Impl::click(double x, double y, bool shift)
{
    const double ratio = window->pixelRatio();
    clickPixel(x * ratio, y * ratio, window->framebufferWidth(), window->framebufferHeight(), shift);
}

void Viewer::Impl::clickPixel(double x, double y, int width, int height, bool shift)
{
    if (!surfaceShown()) return;
    const Viewport main = mainViewport(width, height);
    fitIfPending(main);
    const double px = x - main.x, py = y - main.y;
    if (px < 0 || py < 0 || px >= main.width || py >= main.height) return;
    const SurfacePick pick = pickSurface(mesh, camera.rayThroughPixel(px, py, main.width, main.height));
    if (!pick.hit) return;
    owner.attempt("handling a click", [&] { mode->click(owner, pick, shift); });
    redraw = true;
}

// ---- Viewer ---------------------------------------------------------------------------------

Viewer::Viewer(Mesh mesh, std::unique_ptr<Mode> mode, int variant, ViewerOptions options)
    : impl_(std::make_unique<Impl>(*this, std::move(mesh), std::move(mode), std::move(options)))
{
    impl_->startMode(variant);
}

Viewer::~Viewer() = default;

void Viewer::typeKeys(const std::string& keys)
{
    for (char c : keys) {
        std::optional<KeyChord> chord = KeyBindings::chordForCharacter(c);
        if (c == '?') chord = KeyChord{'/', true};
        if (c == '+') chord = KeyChord{'=', true};
        if (!chord || !(impl_->modeKeys.isBound(*chord) || impl_->coreKeys.isBound(*chord)))
            throw std::invalid_argument(std::string("no key '") + c + "' in " + impl_->mode->title());
        impl_->trigger(*chord);
    }
}

void Viewer::click(double x, double y, int width, int height, bool shift)
{
    impl_->clickPixel(x, y, width, height, shift);
}

void Viewer::run()
{
    Impl& d = *impl_;
    std::cout << d.helpText() << std::flush;
    while (!d.window->shouldClose()) {
        if (d.redraw) {
            d.redraw = false;
            d.drawFrame(d.window->framebufferWidth(), d.window->framebufferHeight(), true);
            d.renderer->finishToWindow();
            d.window->swapBuffers();
        }
        d.window->waitEvents(d.redraw ? 0.0 : 0.5);
    }
}

Image Viewer::render(int width, int height)
{
    impl_->drawFrame(width, height, false);
    return impl_->renderer->finishToImage();
}

Viewer::FrameTime Viewer::measureFrameTime(int width, int height, int frames)
{
    auto cpuNow = [] {
        timespec t{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
        return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
    };
    impl_->drawFrame(width, height, true);  // warm up: buffers uploaded, shaders compiled by the driver
    impl_->renderer->finishOffscreen();
    const auto start = std::chrono::steady_clock::now();
    const double cpuStart = cpuNow();
    for (int i = 0; i < frames; ++i) {
        impl_->drawFrame(width, height, true);
        impl_->renderer->finishOffscreen();
    }
    const std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
    const double n = std::max(frames, 1);
    return {elapsed.count() / n, (cpuNow() - cpuStart) / n};
}

int Viewer::failureStatus() const { return impl_->failure; }
std::string Viewer::helpText() const { return impl_->helpText(); }
Mesh& Viewer::mesh() { return impl_->mesh; }
Scene& Viewer::scene() { return impl_->scene; }

void Viewer::sceneChanged()
{
    impl_->sceneDirty = true;
    impl_->redraw = true;
}

void Viewer::geometryChanged()
{
    impl_->normals = shadingNormals(impl_->mesh);
    sceneChanged();
}

void Viewer::setFlatShading(bool on)
{
    impl_->display.flat = on;
    impl_->redraw = true;
}

void Viewer::setWireframe(bool on)
{
    impl_->display.wireframe = on;
    impl_->redraw = true;
}

ViewAxes Viewer::viewAxes() const
{
    const glm::mat4 view = impl_->camera.view();
    // The rows of the view matrix's rotation are the camera axes in world coordinates.
    auto row = [&](int i) { return Vector3(view[0][i], view[1][i], view[2][i]).normalized(); };
    return {row(2), row(0), row(1)};
}

void Viewer::message(const std::string& text)
{
    impl_->lastMessage = text;
    impl_->lastIsError = false;
    std::cout << text << std::endl;
    impl_->redraw = true;
}

bool Viewer::attempt(const std::string& what, const std::function<void()>& work)
{
    try {
        work();
        return true;
    } catch (const NotImplemented& e) {
        if (impl_->failure != 1) impl_->failure = 3;
        impl_->showError("not implemented: " + e.exercise());
    } catch (const std::exception& e) {
        impl_->failure = 1;
        impl_->showError("error while " + what + ": " + e.what());
    } catch (...) {
        impl_->failure = 1;
        impl_->showError("error while " + what + ": unknown exception");
    }
    return false;
}

}  // namespace dec::viewer
