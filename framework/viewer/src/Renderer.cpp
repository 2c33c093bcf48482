#include "Renderer.h"

#include "Shaders.h"

#include <dec/viewer/MeshBuffers.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

namespace dec::viewer {

Renderer::Renderer()
{
    surfaceProgram_ = std::make_unique<ShaderProgram>("surface", shaders::surfaceVertex, nullptr, shaders::surfaceFragment);
    edgeProgram_ = std::make_unique<ShaderProgram>("edges", shaders::edgeVertex, nullptr, shaders::edgeFragment);
    lineProgram_ = std::make_unique<ShaderProgram>("lines", shaders::lineVertex, shaders::lineGeometry, shaders::lineFragment);
    markerProgram_ = std::make_unique<ShaderProgram>("markers", shaders::markerVertex, nullptr, shaders::markerFragment);
    overlay_ = std::make_unique<Overlay>();
    glGenTextures(1, &colormapTexture_);
    uploadColormap(Colormap::Sequential);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_PROGRAM_POINT_SIZE);
    glDisable(GL_DITHER);  // the same colour gives the same bytes: plain grey stays exactly grey
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const std::string name = renderer ? renderer : "";
    software_ = name.find("llvmpipe") != std::string::npos || name.find("softpipe") != std::string::npos ||
                name.find("swrast") != std::string::npos;
}

Renderer::~Renderer() { glDeleteTextures(1, &colormapTexture_); }

void Renderer::uploadColormap(Colormap map)
{
    std::vector<float> texels;
    for (int i = 0; i < 256; ++i) {
        const glm::vec3 c = colormapColor(map, i / 255.0);
        texels.insert(texels.end(), {c.r, c.g, c.b});
    }
    uploadedColormap_ = map;
    glBindTexture(GL_TEXTURE_2D, colormapTexture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 256, 1, 0, GL_RGB, GL_FLOAT, texels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

void Renderer::upload(const Mesh& mesh, const Scene& scene, const std::vector<Vector3>& fallbackNormals)
{
    closed_ = mesh.isClosed();
    const bool ownNormals = scene.normals.size() == static_cast<std::size_t>(mesh.nVertices());
    auto send = [](VertexArray& array, const SurfaceGeometry& g) {
        array.upload(g.vertices);
        array.uploadIndices(0, g.triangles);
        array.uploadIndices(1, g.edges);
    };
    send(surface_, surfaceGeometry(mesh, ownNormals ? scene.normals : fallbackNormals, scene.coloring));
    send(plane_, scene.planePositions.empty() ? SurfaceGeometry{} : planeGeometry(mesh, scene.planePositions, scene.coloring));
    if (!scene.planePositions.empty()) {
        planeMin_ = planeMax_ = scene.planePositions.front();
        for (const Vector2& p : scene.planePositions) planeMin_ = planeMin_.cwiseMin(p), planeMax_ = planeMax_.cwiseMax(p);
    }
    lines_.clear();
    lineWidths_.clear();
    for (const LineSet& set : scene.lines) {
        lines_.push_back(std::make_unique<VertexArray>(std::vector<int>{3, 3}));
        lines_.back()->upload(lineVertices(set));
        lineWidths_.push_back(set.width);
    }
    markers_.upload(markerVertices(scene.markers));
    markerSize_ = scene.markers.size;
    if (scene.coloring.colormap != uploadedColormap_) uploadColormap(scene.coloring.colormap);
    coloring_ = scene.coloring;
    coloring_.values.clear();  // on the GPU now; only the settings are kept
}

void Renderer::beginFrame(int width, int height, bool antialiased)
{
    target_.bind(width, height, antialiased ? 4 : 0);
    glClearColor(colors::background.r, colors::background.g, colors::background.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void Renderer::setViewport(const Viewport& v) const
{
    glViewport(v.x, target_.height() - v.y - v.height, v.width, v.height);  // GL counts rows from the bottom
}

void Renderer::drawMesh(const VertexArray& mesh, const glm::mat4& modelView, const glm::mat4& projection,
                        const DisplaySettings& settings, bool lit)
{
    using Source = SurfaceColoring::Source;
    ShaderProgram& p = *surfaceProgram_;
    p.use();
    p.set("uModelView", modelView);
    p.set("uProjection", projection);
    const bool scalar = coloring_.source == Source::VertexScalar || coloring_.source == Source::FaceScalar;
    p.set("uColoring", scalar ? 1 : coloring_.source == Source::Checkerboard ? 2 : 0);
    p.set("uColor", coloring_.color);
    // A warm tint marks the back side of open surfaces (on closed ones it only shows as a fringe
    // along the silhouette).
    p.set("uBackColor", closed_ ? coloring_.color : glm::vec3(0.80f, 0.66f, 0.52f));
    p.set("uRange", glm::vec2(static_cast<float>(coloring_.range.min), static_cast<float>(coloring_.range.max)));
    p.set("uIsolines", coloring_.isolines);
    p.set("uCheckerSize", static_cast<float>(coloring_.checkerSize > 0 ? coloring_.checkerSize : 0.1));
    p.set("uFlat", settings.flat ? 1 : 0);
    p.set("uLit", lit ? 1 : 0);
    p.set("uColormap", 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, colormapTexture_);
    // Push the surface slightly back so edges, lines and markers lying on it stay visible.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 2.0f);
    // The back faces of a closed surface are always hidden: skipping them halves the work.
    if (closed_ && lit) glEnable(GL_CULL_FACE);
    mesh.drawIndexed(0, GL_TRIANGLES);
    glDisable(GL_CULL_FACE);
    glDisable(GL_POLYGON_OFFSET_FILL);
    if (settings.wireframe) {
        edgeProgram_->use();
        edgeProgram_->set("uModelView", modelView);
        edgeProgram_->set("uProjection", projection);
        edgeProgram_->set("uColor", glm::vec3(0.15f, 0.15f, 0.17f));
        mesh.drawIndexed(1, GL_LINES);
    }
}

void Renderer::drawSurface(const Camera& camera, const Viewport& viewport, const DisplaySettings& settings)
{
    setViewport(viewport);
    const glm::mat4 view = camera.view(), projection = camera.projection(viewport.aspect());
    drawMesh(surface_, view, projection, settings, true);

    lineProgram_->use();
    lineProgram_->set("uModelView", view);
    lineProgram_->set("uProjection", projection);
    lineProgram_->set("uViewport", glm::vec2(viewport.width, viewport.height));
    lineProgram_->set("uDepthBias", 2e-4f);
    for (std::size_t i = 0; i < lines_.size(); ++i) {
        lineProgram_->set("uWidth", lineWidths_[i]);
        lines_[i]->draw(GL_LINES);
    }
    markerProgram_->use();
    markerProgram_->set("uModelView", view);
    markerProgram_->set("uProjection", projection);
    markerProgram_->set("uSize", markerSize_);
    markerProgram_->set("uLift", 0.03f * camera.sceneRadius());
    markers_.draw(GL_POINTS);
}

void Renderer::drawPlane(const Viewport& viewport, const DisplaySettings& settings)
{
    if (plane_.vertexCount() == 0) return;  // no flat view in this scene
    setViewport(viewport);
    // Orthographic view of the plane positions' bounding box with a margin, aspect preserved.
    const Vector2 centre = 0.5 * (planeMin_ + planeMax_);
    const Vector2 size = (planeMax_ - planeMin_).cwiseMax(Vector2(1e-9, 1e-9));
    const double halfHeight = 0.6 * std::max(size.y(), size.x() / static_cast<double>(viewport.aspect()));
    const double halfWidth = halfHeight * static_cast<double>(viewport.aspect());
    const glm::mat4 projection = glm::ortho(float(centre.x() - halfWidth), float(centre.x() + halfWidth),
                                            float(centre.y() - halfHeight), float(centre.y() + halfHeight), -1.0f, 1.0f);
    DisplaySettings flatSettings = settings;
    flatSettings.flat = false;
    drawMesh(plane_, glm::mat4(1.0f), projection, flatSettings, false);
}

void Renderer::finishToWindow()
{
    setViewport({0, 0, target_.width(), target_.height()});
    overlay_->draw(target_.width(), target_.height());
    target_.blitToWindow();
}

void Renderer::finishOffscreen()
{
    setViewport({0, 0, target_.width(), target_.height()});
    overlay_->draw(target_.width(), target_.height());
    glFinish();
}

Image Renderer::finishToImage()
{
    setViewport({0, 0, target_.width(), target_.height()});
    overlay_->draw(target_.width(), target_.height());
    return target_.read();
}

}  // namespace dec::viewer
