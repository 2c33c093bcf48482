// The plain viewer (no chapter): the mesh shaded, as a wireframe, or with a checkerboard in the
// texture coordinates of its OBJ file (vt lines) and those coordinates drawn flat beside it.

#include "Chapters.h"

namespace {

using namespace dec;
using namespace dec::viewer;

class PlainView final : public Mode {
public:
    std::string title() const override { return "plain view"; }

    std::vector<ModeVariant> variants() const override
    {
        return {{"shaded", "shaded surface", Look::Shaded},
                {"wireframe", "surface with its edges", Look::Shaded},
                {"texture", "checkerboard in the file's texture coordinates", Look::Texture}};
    }

    void select(ModeContext& context, int index) override
    {
        Scene& scene = context.scene();
        scene.clear();
        context.setWireframe(index == 1);
        if (index == 2) {
            const Mesh& mesh = context.mesh();
            if (!mesh.hasTexcoords) {
                context.message("this mesh has no texture coordinates (no vt lines in its OBJ file)");
            } else {
                scene.coloring.source = SurfaceColoring::Source::Checkerboard;
                scene.coloring.checkerSize = checkerSize(mesh);
                scene.planePositions = mesh.texcoord.raw();
            }
        }
        context.sceneChanged();
    }

private:
    // About 16 squares across the texture coordinates' bounding box.
    static double checkerSize(const Mesh& mesh)
    {
        Vector2 lo = mesh.texcoord.raw().front(), hi = lo;
        for (const Vector2& t : mesh.texcoord) lo = lo.cwiseMin(t), hi = hi.cwiseMax(t);
        const double extent = (hi - lo).maxCoeff();
        return extent > 0 ? extent / 16.0 : 0.1;
    }
};

}  // namespace

DEC_VIEWER_CHAPTER(0, "plain view: shaded, wireframe, texture coordinates", [] { return std::make_unique<PlainView>(); });
