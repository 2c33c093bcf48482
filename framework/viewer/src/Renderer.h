#pragma once
// Draws a Scene: the shaded surface, its line sets and markers in a 3D view, the optional flat
// view, and the overlay, into an offscreen target that goes to the window or into an image.

#include "Overlay.h"
#include "RenderTarget.h"
#include "ShaderProgram.h"
#include "VertexArray.h"

#include <dec/Mesh.h>
#include <dec/viewer/Camera.h>
#include <dec/viewer/Scene.h>

#include <memory>
#include <vector>

namespace dec::viewer {

// A rectangle of the frame in pixels, (x, y) its top-left corner.
struct Viewport {
    int x = 0, y = 0, width = 1, height = 1;
    float aspect() const { return static_cast<float>(width) / static_cast<float>(height > 0 ? height : 1); }
};

struct DisplaySettings {
    bool flat = false;       // face normals instead of the scene's vertex normals
    bool wireframe = false;  // edges drawn over the surface
};

class Renderer {
public:
    Renderer();
    ~Renderer();

    // Sends the mesh and scene to the GPU; `normals` are used when the scene has none.
    void upload(const Mesh& mesh, const Scene& scene, const std::vector<Vector3>& fallbackNormals);

    // Starts a frame: binds a width × height target and clears it to the background colour.
    // Antialiased frames use 4 samples per pixel.
    void beginFrame(int width, int height, bool antialiased);
    // True for Mesa's software rasterizers (llvmpipe, softpipe), where every sample costs CPU time.
    bool softwareRenderer() const { return software_; }
    void drawSurface(const Camera& camera, const Viewport& viewport, const DisplaySettings& settings);
    // The flat view: the scene's plane positions fitted into the viewport, seen from above.
    void drawPlane(const Viewport& viewport, const DisplaySettings& settings);
    Overlay& overlay() { return *overlay_; }
    // Draws the overlay, then shows the frame in the window or returns it.
    void finishToWindow();
    Image finishToImage();
    // Draws the overlay and waits for the GPU, leaving the frame offscreen (for timing).
    void finishOffscreen();

private:
    void setViewport(const Viewport& viewport) const;
    void drawMesh(const VertexArray& mesh, const glm::mat4& modelView, const glm::mat4& projection,
                  const DisplaySettings& settings, bool lit);
    void uploadColormap(Colormap map);

    std::unique_ptr<ShaderProgram> surfaceProgram_, edgeProgram_, lineProgram_, markerProgram_;
    VertexArray surface_{{3, 3, 1, 2}}, plane_{{3, 3, 1, 2}}, markers_{{3, 3}};
    std::vector<std::unique_ptr<VertexArray>> lines_;
    std::vector<float> lineWidths_;
    float markerSize_ = 12.0f;
    bool closed_ = true;
    bool software_ = false;
    SurfaceColoring coloring_;  // the scene's settings, without its values
    Colormap uploadedColormap_ = Colormap::Sequential;
    Vector2 planeMin_ = Vector2::Zero(), planeMax_ = Vector2::Ones();
    GLuint colormapTexture_ = 0;
    std::unique_ptr<Overlay> overlay_;
    RenderTarget target_;
};

}  // namespace dec::viewer
