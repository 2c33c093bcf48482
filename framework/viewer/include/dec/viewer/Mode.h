#pragma once
// The interface a chapter implements to show its exercises in the viewer. A mode has one or more
// variants (the names `--mode` accepts, selected at run time by the number keys); it fills the
// Scene, adds its own keys and may react to clicks on the surface. It never touches OpenGL.

#include <dec/Mesh.h>
#include <dec/viewer/KeyBindings.h>
#include <dec/viewer/Picking.h>
#include <dec/viewer/Scene.h>

#include <functional>
#include <string>
#include <vector>

namespace dec::viewer {

// What a variant's picture is made of; the screenshot test checks each kind in its own way.
enum class Look {
    Shaded,    // the shaded surface, possibly with its own normals
    Colormap,  // a scalar field through a colormap
    Lines,     // line work over the surface (normals, arrows, loops)
    Texture,   // a texture (checkerboard) in texture coordinates
};
std::string lookName(Look look);  // "shaded", "colormap", "lines", "texture"

struct ModeVariant {
    std::string name;   // what --mode accepts, e.g. "area"
    std::string label;  // what the status line and help show, e.g. "area-weighted normals"
    Look look = Look::Shaded;
};

// The camera's axes in world coordinates, each of unit length.
struct ViewAxes {
    Vector3 toward;  // from the scene towards the viewer
    Vector3 right;
    Vector3 up;
};

// The viewer, as seen from a mode.
class ModeContext {
public:
    virtual ~ModeContext() = default;

    virtual Mesh& mesh() = 0;
    virtual Scene& scene() = 0;
    // Call after editing the scene, so the viewer sends it to the GPU again.
    virtual void sceneChanged() = 0;
    // Call after moving mesh vertices: the viewer's own normals are recomputed, the scene re-sent.
    virtual void geometryChanged() = 0;
    // Display settings the user can also toggle (keys f and w).
    virtual void setFlatShading(bool on) = 0;
    virtual void setWireframe(bool on) = 0;
    virtual ViewAxes viewAxes() const = 0;
    // A line for the status bar, echoed on the terminal.
    virtual void message(const std::string& text) = 0;
    // Runs `work` (typically exercise code); an exception becomes a message ("not implemented:
    // Coding 5: ..." or "error while <what>: ...") on screen and terminal. Returns whether it succeeded.
    virtual bool attempt(const std::string& what, const std::function<void()>& work) = 0;
};

class Mode {
public:
    virtual ~Mode() = default;

    // "chapter 5: vertex normals", for the status line and help.
    virtual std::string title() const = 0;
    // At least one; variant i is selected by key i+1 and named by `--mode`.
    virtual std::vector<ModeVariant> variants() const = 0;

    // Called once before the first select(), e.g. to keep the original positions.
    virtual void start(ModeContext&) {}
    // Shows variant `index`; typically rebuilds the scene.
    virtual void select(ModeContext& context, int index) = 0;
    // The mode's own keys (the viewer's keys and the number keys are bound already).
    virtual void bindKeys(ModeContext&, KeyBindings&) {}
    // A click (not a drag) on the surface; `shift` tells whether shift was held.
    virtual void click(ModeContext&, const SurfacePick&, bool /*shift*/) {}
    // What clicking does, for the help ("click: add a +1 charge"), or empty when it does nothing.
    virtual std::string clickHelp() const { return {}; }
    // Current parameters for the status line ("h = 0.01, 3 steps"), or empty.
    virtual std::string status() const { return {}; }
};

}  // namespace dec::viewer
