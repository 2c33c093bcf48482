#pragma once
// What a viewer mode asks to be drawn on top of the mesh: how the surface is coloured and shaded,
// line segments (normals, arrows, loops), point markers, and an optional flat view of the mesh
// (a parameterization) beside the 3D one. Positions come from the mesh itself.

#include <dec/Mesh.h>
#include <dec/viewer/Colormap.h>

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace dec::viewer {

namespace colors {
const glm::vec3 surface{0.78f, 0.78f, 0.78f};   // neutral grey: plain shading adds no hue
const glm::vec3 background{0.96f, 0.96f, 0.96f};
const glm::vec3 normals{0.10f, 0.35f, 0.85f};
const glm::vec3 positive{0.85f, 0.15f, 0.12f};
const glm::vec3 negative{0.12f, 0.30f, 0.85f};
const glm::vec3 loops{0.95f, 0.55f, 0.05f};
}  // namespace colors

struct SurfaceColoring {
    enum class Source {
        Uniform,       // one colour
        VertexScalar,  // one value per vertex through a colormap, interpolated over faces
        FaceScalar,    // one value per face through a colormap
        Checkerboard,  // a checkerboard in the mesh's texture coordinates
    };
    Source source = Source::Uniform;
    glm::vec3 color = colors::surface;
    std::vector<double> values;  // per vertex or per face, for the scalar sources
    Colormap colormap = Colormap::Sequential;
    ValueRange range;
    std::string legend;          // legend title; empty hides the legend
    int isolines = 0;            // dark contour lines at this many evenly spaced levels (0 = none)
    double checkerSize = 0.1;    // side of one square, in texture-coordinate units
};

// Line segments with a colour per endpoint, drawn with a width in pixels.
struct LineSet {
    std::vector<Vector3> points;  // segment i runs from points[2i] to points[2i+1]
    std::vector<glm::vec3> colors;
    float width = 2.0f;

    void add(const Vector3& a, const Vector3& b, const glm::vec3& color);
    // An arrow from base along vector, its head in the plane orthogonal to `normal`.
    void addArrow(const Vector3& base, const Vector3& vector, const Vector3& normal, const glm::vec3& color);
    // A closed or open polyline through the given points.
    void addPolyline(const std::vector<Vector3>& path, bool closed, const glm::vec3& color);
    bool empty() const { return points.empty(); }
};

// Round dots at points, drawn with a diameter in pixels (hidden behind the surface like it).
struct MarkerSet {
    std::vector<Vector3> positions;
    std::vector<glm::vec3> colors;
    float size = 12.0f;

    void add(const Vector3& p, const glm::vec3& color);
    bool empty() const { return positions.empty(); }
};

struct Scene {
    SurfaceColoring coloring;
    // Shading normals, one per vertex; empty means the viewer's own (angle-weighted) normals.
    std::vector<Vector3> normals;
    std::vector<LineSet> lines;
    MarkerSet markers;
    // When non-empty (one 2D point per vertex), the mesh is also drawn flat in the right half of
    // the window, coloured like the surface.
    std::vector<Vector2> planePositions;
    // With plane positions: show only the flat view, over the whole window (no 3D view, no picking).
    bool planeAlone = false;

    // Back to plain grey shading with nothing on top.
    void clear() { *this = Scene(); }
};

// The viewer's own smooth-shading normals: tip-angle weighted face normals (unit length).
std::vector<Vector3> shadingNormals(const Mesh& mesh);

}  // namespace dec::viewer
