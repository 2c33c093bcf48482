// Chapter 5: vertex normals. Keys 1-5 shade the mesh with each of the five definitions the
// student implements (Vertex::normal*); n adds a short line along every vertex normal.

#include "Chapters.h"

#include <cmath>
#include <sstream>

namespace {

using namespace dec;
using namespace dec::viewer;

using NormalMethod = Vector3 (Vertex::*)() const;

struct Definition {
    ModeVariant variant;
    NormalMethod method;
    const char* function;
};

const Definition kDefinitions[] = {
    {{"equal", "equally weighted normals", Look::Shaded}, &Vertex::normalEquallyWeighted, "normalEquallyWeighted"},
    {{"area", "area-weighted normals", Look::Shaded}, &Vertex::normalAreaWeighted, "normalAreaWeighted"},
    {{"angle", "tip-angle weighted normals", Look::Shaded}, &Vertex::normalAngleWeighted, "normalAngleWeighted"},
    {{"mean", "mean curvature normals", Look::Shaded}, &Vertex::normalMeanCurvature, "normalMeanCurvature"},
    {{"sphere", "sphere-inscribed normals", Look::Shaded}, &Vertex::normalSphereInscribed, "normalSphereInscribed"},
};

class NormalsMode final : public Mode {
public:
    std::string title() const override { return "chapter 5: vertex normals"; }

    std::vector<ModeVariant> variants() const override
    {
        std::vector<ModeVariant> v;
        for (const Definition& d : kDefinitions) v.push_back(d.variant);
        return v;
    }

    void bindKeys(ModeContext& context, KeyBindings& keys) override
    {
        keys.add('n', "normal lines on or off", [this, &context] {
            showLines_ = !showLines_;
            drawLines(context);
        });
    }

    void select(ModeContext& context, int index) override
    {
        current_ = index;
        const Definition& d = kDefinitions[index];
        const Mesh& mesh = context.mesh();
        Scene& scene = context.scene();
        scene.clear();
        normals_.clear();
        std::vector<Vector3> computed;
        const bool ok = context.attempt(std::string("computing Vertex::") + d.function, [&] {
            computed.reserve(static_cast<std::size_t>(mesh.nVertices()));
            for (Vertex v : mesh.vertices()) computed.push_back((v.*d.method)());
        });
        if (!ok) {
            // Without the student's normals, flat shading is the honest picture.
            context.setFlatShading(true);
            context.sceneChanged();
            return;
        }
        context.setFlatShading(false);
        normals_ = computed;
        checkNormals(context, d);
        drawLines(context);
    }

    std::string status() const override { return showLines_ ? "normal lines on" : ""; }

private:
    // Reports normals that cannot be right and substitutes the viewer's own for shading them.
    void checkNormals(ModeContext& context, const Definition& d)
    {
        const Mesh& mesh = context.mesh();
        const std::vector<Vector3> reference = shadingNormals(mesh);
        int nonFinite = 0, notUnit = 0, against = 0;
        std::vector<Vector3> shading = normals_;
        for (std::size_t i = 0; i < shading.size(); ++i) {
            Vector3& n = shading[i];
            if (!n.allFinite() || n.norm() == 0.0) {
                ++nonFinite;
                n = reference[i];
                context.scene().markers.add(mesh.position[i], colors::positive);
                continue;
            }
            if (std::abs(n.norm() - 1.0) > 1e-6) ++notUnit;
            if (n.dot(reference[i]) < 0.0) ++against;
            n.normalize();
        }
        context.scene().normals = shading;
        std::ostringstream report;
        if (nonFinite) report << ", " << nonFinite << " not finite or zero (red dots)";
        if (notUnit) report << ", " << notUnit << " not of unit length";
        if (against) report << ", " << against << " pointing against the face orientation";
        if (!report.str().empty()) context.message(std::string("Vertex::") + d.function + ": " + report.str().substr(2));
    }

    void drawLines(ModeContext& context)
    {
        Scene& scene = context.scene();
        scene.lines.clear();
        if (showLines_ && !normals_.empty()) {
            const Mesh& mesh = context.mesh();
            const double length = 0.8 * mesh.meanEdgeLength();
            LineSet lines;
            lines.width = 1.5f;
            for (Vertex v : mesh.vertices()) {
                const Vector3& n = normals_[static_cast<std::size_t>(v.index())];
                if (n.allFinite() && n.norm() > 0.0) lines.add(mesh.position[v], mesh.position[v] + length * n.normalized(), colors::normals);
            }
            scene.lines.push_back(std::move(lines));
        }
        context.sceneChanged();
    }

    int current_ = 0;
    bool showLines_ = false;
    std::vector<Vector3> normals_;  // as the student's code returned them
};

}  // namespace

DEC_VIEWER_CHAPTER(5, "vertex normals: keys 1-5 switch the five definitions, n shows normal lines",
                   [] { return std::make_unique<NormalsMode>(); });
