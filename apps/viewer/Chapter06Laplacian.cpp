// Chapter 6: the Laplacian. A density ρ made of smooth bumps around point charges, the potential
// φ solving Δφ = ρ (Mesh::solveScalarPoissonProblem), and implicit mean curvature flow
// (Mesh::computeImplicitMeanCurvatureFlow), each step run by a key.

#include "Chapters.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace {

using namespace dec;
using namespace dec::viewer;

enum Variant { Density = 0, Potential = 1, Smooth = 2 };

struct Charge {
    int vertex;
    double sign;  // +1 or −1
};

class LaplacianMode final : public Mode {
public:
    std::string title() const override { return "chapter 6: the Laplacian"; }

    std::vector<ModeVariant> variants() const override
    {
        return {{"density", "density rho (point charges)", Look::Colormap},
                {"potential", "potential phi solving Laplace phi = rho", Look::Colormap},
                {"smooth", "implicit mean curvature flow", Look::Shaded}};
    }

    std::string clickHelp() const override
    {
        return "click                +1 charge (shift: -1); click a charge to remove it";
    }

    void start(ModeContext& context) override
    {
        const Mesh& mesh = context.mesh();
        original_ = mesh.position.raw();
        diagonal_ = (mesh.boundingBoxMax() - mesh.boundingBoxMin()).norm();
        initialStep_ = 1e-3 * diagonal_ * diagonal_;  // h has units of area: M + hL
        resetCharges(context);
        step_ = initialStep_;
    }

    void bindKeys(ModeContext& context, KeyBindings& keys) override
    {
        keys.add('s', "one step of mean curvature flow", [this, &context] { smoothOnce(context); });
        keys.add('[', "halve the flow step h", [this, &context] { step_ /= 2; context.message("h = " + formatValue(step_)); });
        keys.add(']', "double the flow step h", [this, &context] { step_ *= 2; context.message("h = " + formatValue(step_)); });
        keys.add('k', "colour the flow by mean curvature", [this, &context] {
            curvatureColors_ = !curvatureColors_;
            refresh(context);
        });
        keys.add('r', "reset: original shape, default charges, h", [this, &context] {
            context.mesh().position.raw() = original_;
            context.geometryChanged();
            resetCharges(context);
            step_ = initialStep_;
            steps_ = 0;
            refresh(context);
        });
        keys.add('x', "remove every charge", [this, &context] {
            charges_.clear();
            refresh(context);
        });
    }

    void select(ModeContext& context, int index) override
    {
        variant_ = index;
        refresh(context);
    }

    void click(ModeContext& context, const SurfacePick& pick, bool shift) override
    {
        if (variant_ == Smooth) {
            context.message("charges are placed in the density and potential views (keys 1 and 2)");
            return;
        }
        const Mesh& mesh = context.mesh();
        const Vector3& p = mesh.position[static_cast<std::size_t>(pick.vertex)];
        const auto near = std::find_if(charges_.begin(), charges_.end(), [&](const Charge& c) {
            return (mesh.position[static_cast<std::size_t>(c.vertex)] - p).norm() < 0.5 * width();
        });
        if (near != charges_.end()) {
            charges_.erase(near);
        } else {
            charges_.push_back({pick.vertex, shift ? -1.0 : 1.0});
        }
        refresh(context);
    }

    std::string status() const override
    {
        std::ostringstream s;
        if (variant_ == Smooth) {
            s << "h = " << formatValue(step_) << ", " << steps_ << (steps_ == 1 ? " step" : " steps");
        } else {
            s << charges_.size() << (charges_.size() == 1 ? " charge" : " charges");
        }
        return s.str();
    }

private:
    // Width of a charge's bump, a fraction of the mesh size.
    double width() const { return 0.08 * diagonal_; }

    // One positive and one negative charge on the side facing the viewer, left and right.
    void resetCharges(ModeContext& context)
    {
        const Mesh& mesh = context.mesh();
        const ViewAxes axes = context.viewAxes();
        auto farthest = [&](const Vector3& direction) {
            int best = 0;
            for (Vertex v : mesh.vertices())
                if (mesh.position[v].dot(direction) > mesh.position[static_cast<std::size_t>(best)].dot(direction)) best = v.index();
            return best;
        };
        charges_ = {{farthest(axes.toward + 0.8 * axes.right + 0.3 * axes.up), 1.0},
                    {farthest(axes.toward - 0.8 * axes.right - 0.3 * axes.up), -1.0}};
    }

    // ρ(x) = Σ sign · exp(−|x − charge|² / (2 w²)): smooth bumps, so the density is visible.
    VertexData<double> density(const Mesh& mesh) const
    {
        VertexData<double> rho(static_cast<std::size_t>(mesh.nVertices()), 0.0);
        const double w2 = width() * width();
        for (const Charge& c : charges_) {
            const Vector3& centre = mesh.position[static_cast<std::size_t>(c.vertex)];
            for (Vertex v : mesh.vertices()) rho[v] += c.sign * std::exp(-(mesh.position[v] - centre).squaredNorm() / (2 * w2));
        }
        return rho;
    }

    void refresh(ModeContext& context)
    {
        Mesh& mesh = context.mesh();
        Scene& scene = context.scene();
        scene.clear();
        if (variant_ != Smooth)
            for (const Charge& c : charges_)
                scene.markers.add(mesh.position[static_cast<std::size_t>(c.vertex)], c.sign > 0 ? colors::positive : colors::negative);
        if (variant_ == Density) {
            std::vector<double> rho = density(mesh).raw();
            const ValueRange range = ValueRange::symmetric(rho);
            showScalar(scene, std::move(rho), Colormap::Diverging, range, "density rho", 0);
        } else if (variant_ == Potential) {
            showPotential(context);
        } else if (curvatureColors_) {
            showCurvature(context);
        }
        context.sceneChanged();
    }

    static void showScalar(Scene& scene, std::vector<double> values, Colormap map, ValueRange range, const std::string& legend,
                           int isolines)
    {
        scene.coloring.source = SurfaceColoring::Source::VertexScalar;
        scene.coloring.values = std::move(values);
        scene.coloring.colormap = map;
        scene.coloring.range = range;
        scene.coloring.legend = legend;
        scene.coloring.isolines = isolines;
    }

    void showPotential(ModeContext& context)
    {
        Mesh& mesh = context.mesh();
        const VertexData<double> rho = density(mesh);
        VertexData<double> phi;
        if (!context.attempt("solving the Poisson problem", [&] {
                mesh.indexVertices();
                mesh.solveScalarPoissonProblem(rho, phi);
            }))
            return;
        if (phi.size() != static_cast<std::size_t>(mesh.nVertices())) {
            context.message("Mesh::solveScalarPoissonProblem returned " + std::to_string(phi.size()) + " values for " +
                            std::to_string(mesh.nVertices()) + " vertices");
            return;
        }
        const long bad = std::count_if(phi.begin(), phi.end(), [](double x) { return !std::isfinite(x); });
        if (bad > 0) context.message(std::to_string(bad) + " potential values are not finite (magenta)");
        showScalar(context.scene(), phi.raw(), Colormap::Sequential, ValueRange::of(phi.raw()), "potential phi", 12);
    }

    // Signed mean curvature H = (L f)·N / (2 A) per vertex, with L the student's cotan Laplacian
    // (positive semidefinite), A the dual area and N the viewer's normal; positive where convex.
    void showCurvature(ModeContext& context)
    {
        Mesh& mesh = context.mesh();
        std::vector<double> H(static_cast<std::size_t>(mesh.nVertices()), 0.0);
        const bool ok = context.attempt("computing mean curvature", [&] {
            mesh.indexVertices();
            SparseMatrix<double> L;
            mesh.buildLaplacian(L);
            if (L.rows() != mesh.nVertices() || L.cols() != mesh.nVertices())
                throw std::runtime_error("Mesh::buildLaplacian gave a " + std::to_string(L.rows()) + "x" + std::to_string(L.cols()) +
                                         " matrix for " + std::to_string(mesh.nVertices()) + " vertices");
            DenseMatrix<double> f(mesh.nVertices(), 3);
            for (Vertex v : mesh.vertices()) f.row(mesh.vertexIndex[v]) = mesh.position[v].transpose();
            const DenseMatrix<double> Lf = L * f;
            const std::vector<Vector3> normals = shadingNormals(mesh);
            for (Vertex v : mesh.vertices()) {
                const Vector3 lf = Lf.row(mesh.vertexIndex[v]).transpose();
                H[static_cast<std::size_t>(v.index())] = lf.dot(normals[static_cast<std::size_t>(v.index())]) / (2.0 * v.dualArea());
            }
        });
        if (ok) showScalar(context.scene(), H, Colormap::Diverging, ValueRange::symmetric(H, 0.98), "mean curvature H", 0);
    }

    void smoothOnce(ModeContext& context)
    {
        Mesh& mesh = context.mesh();
        const std::vector<Vector3> before = mesh.position.raw();
        const bool ok = context.attempt("running mean curvature flow", [&] {
            mesh.indexVertices();
            mesh.computeImplicitMeanCurvatureFlow(step_, 1);
        });
        if (!ok) {
            mesh.position.raw() = before;
            return;
        }
        ++steps_;
        const bool finite = std::all_of(mesh.position.begin(), mesh.position.end(), [](const Vector3& p) { return p.allFinite(); });
        if (!finite) context.message("the flow produced positions that are not finite; press r to reset");
        context.geometryChanged();
        refresh(context);
    }

    int variant_ = Density;
    std::vector<Charge> charges_;
    std::vector<Vector3> original_;
    double diagonal_ = 1.0;
    double initialStep_ = 1e-3;
    double step_ = 1e-3;
    int steps_ = 0;
    bool curvatureColors_ = false;
};

}  // namespace

DEC_VIEWER_CHAPTER(6, "the Laplacian: density, potential (Poisson) and mean curvature flow",
                   [] { return std::make_unique<LaplacianMode>(); });
