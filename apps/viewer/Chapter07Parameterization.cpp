// Chapter 7: spectral conformal parameterization. The flattening the student computes
// (ConformalParameterization::update) is shown beside the surface, as a checkerboard in the new
// texture coordinates, and as the quasi-conformal distortion of each triangle.

#include "Chapters.h"

#include <dec/ConformalParameterization.h>
#include <dec/Distortion.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace {

using namespace dec;
using namespace dec::viewer;

enum Variant { Flatten = 0, Checker = 1, DistortionView = 2 };

// The flatten view starts with the wireframe on up to this many faces (key w toggles it).
constexpr int kWireframeFaces = 20000;

class ParameterizationMode final : public Mode {
public:
    std::string title() const override { return "chapter 7: conformal parameterization"; }

    std::vector<ModeVariant> variants() const override
    {
        return {{"flatten", "the flattening beside the surface", Look::Texture},
                {"checker", "checkerboard in the flattening", Look::Texture},
                {"distortion", "quasi-conformal distortion", Look::Colormap}};
    }

    void bindKeys(ModeContext& context, KeyBindings& keys) override
    {
        keys.add('t', "flat view alone, or beside the surface", [this, &context] {
            planeAlone_ = !planeAlone_;
            refresh(context);
        });
        keys.add('[', "larger checker squares", [this, &context] {
            squares_ = std::max(2, squares_ / 2);
            refresh(context);
        });
        keys.add(']', "smaller checker squares", [this, &context] {
            squares_ = std::min(256, squares_ * 2);
            refresh(context);
        });
    }

    void select(ModeContext& context, int index) override
    {
        variant_ = index;
        refresh(context);
    }

    std::string status() const override
    {
        if (!flattened_) return "";
        std::ostringstream s;
        if (planeAlone_ && variant_ != Checker) s << "flat view alone  |  ";
        s << "distortion mean " << formatValue(summary_.meanDistortion) << ", max "
          << formatValue(summary_.maxDistortion) << ", " << summary_.flippedFaces << " flipped";
        if (variant_ != DistortionView) s << "  |  " << squares_ << " squares";
        return s.str();
    }

private:
    // Runs the student's flattening once; later views reuse it. False (with a message) when the
    // mesh is not a disk or the exercise code failed.
    bool ensureFlattened(ModeContext& context)
    {
        if (flattened_) return true;
        Mesh& mesh = context.mesh();
        const std::string problem = diskTopologyProblem(mesh);
        if (!problem.empty()) {
            context.message("cannot flatten: " + problem);
            return false;
        }
        const bool ok = context.attempt("flattening the mesh", [&] {
            ConformalParameterization flattening(mesh);
            flattening.update();
            checkTexcoords(mesh);
            normalizeTexcoords(mesh);  // centred, radius 1: the checker size is in these units
        });
        if (!ok) {
            mesh.hasTexcoords = false;  // whatever is left there is not a flattening
            return false;
        }
        uv_ = mesh.texcoord;
        summary_ = summarizeDistortion(mesh, uv_);
        flattened_ = true;
        if (summary_.flippedFaces > 0)
            context.message(std::to_string(summary_.flippedFaces) +
                            " triangles are flipped by the flattening (first: face " +
                            std::to_string(summary_.firstFlippedFace) + "; magenta in the distortion view)");
        return true;
    }

    // Texture coordinates that cannot be shown get one clear sentence instead of a broken picture.
    static void checkTexcoords(const Mesh& mesh)
    {
        if (!mesh.hasTexcoords || mesh.texcoord.size() != static_cast<std::size_t>(mesh.nVertices()))
            throw std::runtime_error("ConformalParameterization::update left " + std::to_string(mesh.texcoord.size()) +
                                     " texture coordinates for " + std::to_string(mesh.nVertices()) +
                                     " vertices (and must set mesh.hasTexcoords)");
        for (Vertex v : mesh.vertices())
            if (!mesh.texcoord[v].allFinite())
                throw std::runtime_error("ConformalParameterization::update gave vertex " + std::to_string(v.index()) +
                                         " texture coordinates that are not finite");
    }

    void refresh(ModeContext& context)
    {
        Scene& scene = context.scene();
        scene.clear();
        // The edges show how triangles map, as long as they are a few pixels apart (and cheap to draw).
        context.setWireframe(variant_ == Flatten && context.mesh().nFaces() <= kWireframeFaces);
        if (ensureFlattened(context)) {
            Mesh& mesh = context.mesh();
            mesh.texcoord = uv_;  // the checkerboard is drawn in the mesh's own texture coordinates
            mesh.hasTexcoords = true;
            if (variant_ == DistortionView) {
                showDistortion(context);
            } else {
                scene.coloring.source = SurfaceColoring::Source::Checkerboard;
                scene.coloring.checkerSize = 2.0 / squares_;  // the texcoords span a disk of radius 1
            }
            if (variant_ != Checker) {
                scene.planePositions = uv_.raw();
                scene.planeAlone = planeAlone_;
            }
        }
        context.sceneChanged();
    }

    // σ_max/σ_min − 1 per face, so a conformal triangle reads 0; flipped faces are NaN (magenta).
    // The colours span 0 to the 98th percentile, so a few bad triangles do not wash out the rest.
    void showDistortion(ModeContext& context)
    {
        const Mesh& mesh = context.mesh();
        const FaceData<TriangleStretch> stretch = faceStretches(mesh, uv_);
        std::vector<double> excess;
        excess.reserve(static_cast<std::size_t>(mesh.nFaces()));
        for (Face f : mesh.faces()) {
            const TriangleStretch& s = stretch[f];
            excess.push_back(s.flipped() ? std::numeric_limits<double>::quiet_NaN() : s.distortion() - 1.0);
        }
        std::vector<double> finite;
        for (double x : excess)
            if (std::isfinite(x)) finite.push_back(x);
        double top = 0.0;
        if (!finite.empty()) {
            const std::size_t k = static_cast<std::size_t>(0.98 * static_cast<double>(finite.size() - 1));
            std::nth_element(finite.begin(), finite.begin() + static_cast<long>(k), finite.end());
            top = finite[k];
        }
        SurfaceColoring& c = context.scene().coloring;
        c.source = SurfaceColoring::Source::FaceScalar;
        c.values = std::move(excess);
        c.colormap = Colormap::Sequential;
        c.range = {0.0, top};
        c.legend = "smax/smin - 1";
    }

    int variant_ = Flatten;
    bool flattened_ = false;
    bool planeAlone_ = false;
    int squares_ = 16;
    VertexData<Vector2> uv_;
    DistortionSummary summary_;
};

}  // namespace

DEC_VIEWER_CHAPTER(7, "conformal parameterization: flattening, checkerboard, distortion (t: flat view alone)",
                   [] { return std::make_unique<ParameterizationMode>(); });
