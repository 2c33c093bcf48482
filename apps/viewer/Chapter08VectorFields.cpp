// Chapter 8: vector fields. A 1-form and the three parts of its Hodge decomposition as arrows per
// face (HodgeDecomposition), the homology generators of tree-cotree as loops (TreeCotree), the
// harmonic bases one at a time (HarmonicBases), and direction field design with a trivial
// connection (Connection): shift+click steps the singularity index at a vertex, and the viewer
// keeps the indices summing to the Euler characteristic (see SingularityLayout.h).

#include "Chapters.h"
#include "SingularityLayout.h"

#include <dec/Connection.h>
#include <dec/HarmonicBases.h>
#include <dec/HodgeDecomposition.h>
#include <dec/OneForms.h>
#include <dec/TreeCotree.h>
#include <dec/viewer/FaceArrows.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>

namespace {

using namespace dec;
using namespace dec::viewer;
using dec::app::Singularity;
using dec::app::SingularityLayout;

enum Variant { Hodge = 0, Generators = 1, Harmonic = 2, Design = 3 };
enum Part { Omega = 0, Exact = 1, Coexact = 2, HarmonicPart = 3 };

const char* const kPartNames[] = {"omega", "exact d alpha", "coexact delta beta", "harmonic gamma"};
const glm::vec3 kPartColors[] = {
    {0.15f, 0.15f, 0.20f}, {0.10f, 0.35f, 0.85f}, {0.05f, 0.55f, 0.25f}, {0.80f, 0.15f, 0.45f}};
const glm::vec3 kFieldColor{0.10f, 0.25f, 0.70f};
const glm::vec3 kTreeColor{0.10f, 0.50f, 0.20f};
const glm::vec3 kCotreeColor{0.70f, 0.15f, 0.15f};
const glm::vec3 kAutoPositive{0.95f, 0.62f, 0.58f};
const glm::vec3 kAutoNegative{0.58f, 0.68f, 0.97f};

// A value per edge from exercise code: the right size and finite, or one sentence saying why not.
void requireOneForm(const Mesh& mesh, const DenseVector<double>& form, const std::string& what)
{
    if (form.size() != mesh.nEdges())
        throw std::runtime_error(what + " has " + std::to_string(form.size()) + " values for " +
                                 std::to_string(mesh.nEdges()) + " edges");
    for (Eigen::Index e = 0; e < form.size(); ++e)
        if (!std::isfinite(form[e])) throw std::runtime_error(what + " is not finite on edge " + std::to_string(e));
}

// The 1-form the Hodge view decomposes, built without exercise code: the differential of a
// function plus the integral along each edge (midpoint rule) of a rotation about the shortest axis
// of the bounding box. On a surface with handles around that axis all three parts are present.
DenseVector<double> sampleOneForm(const Mesh& mesh)
{
    const Vector3 lo = mesh.boundingBoxMin(), hi = mesh.boundingBoxMax();
    const Vector3 centre = 0.5 * (lo + hi);
    const double radius = std::max(0.5 * (hi - lo).norm(), 1e-12);
    Eigen::Index shortest = 0;
    (hi - lo).minCoeff(&shortest);
    const Vector3 axis = Vector3::Unit(shortest);
    auto f = [&](const Vector3& p) {
        const Vector3 q = (p - centre) / radius;
        return std::sin(3.0 * q.x()) + q.y() * q.z();
    };
    DenseVector<double> omega(mesh.nEdges());
    for (Edge e : mesh.edges()) {
        const HalfEdge h = e.halfedge();
        const Vector3 a = h.vertex().position(), b = h.tipVertex().position();
        const Vector3 rotation = 3.0 * axis.cross((0.5 * (a + b) - centre) / radius) / radius;
        omega[e.index()] = f(b) - f(a) + rotation.dot(b - a);
    }
    return omega;
}

class VectorFieldMode final : public Mode {
public:
    std::string title() const override { return "chapter 8: vector fields"; }

    std::vector<ModeVariant> variants() const override
    {
        return {{"hodge", "Hodge decomposition", Look::Lines},
                {"generators", "generators (tree-cotree)", Look::Lines},
                {"harmonic", "harmonic bases", Look::Lines},
                {"connection", "field design", Look::Lines}};
    }

    std::string clickHelp() const override
    {
        return "shift+click          singularity at a vertex: none -> +1 -> -1 -> none (connection view)";
    }

    void start(ModeContext& context) override
    {
        const Mesh& mesh = context.mesh();
        omega_ = sampleOneForm(mesh);
        layout_.emplace(mesh);
        closedSurface_ = mesh.isClosed() && mesh.connectedComponents() == 1;
    }

    void bindKeys(ModeContext& context, KeyBindings& keys) override
    {
        auto showPart = [this, &context](int p) {
            part_ = p;
            if (variant_ != Hodge) context.message("parts are shown in the hodge view (key 1)");
            redraw(context);
        };
        keys.add({Key::Space, false}, "space", "next part (hodge) or basis (harmonic)", [this, &context] {
            if (variant_ == Harmonic) return stepBasis(context, 1);
            part_ = (part_ + 1) % 4;
            redraw(context);
        });
        keys.add('o', "hodge: the 1-form omega", [showPart] { showPart(Omega); });
        keys.add('e', "hodge: its exact part d alpha", [showPart] { showPart(Exact); });
        keys.add('x', "hodge: its coexact part delta beta", [showPart] { showPart(Coexact); });
        keys.add('g', "hodge: its harmonic part gamma", [showPart] { showPart(HarmonicPart); });
        keys.add(']', "harmonic: next basis form", [this, &context] { stepBasis(context, 1); });
        keys.add('[', "harmonic: previous basis form", [this, &context] { stepBasis(context, -1); });
        keys.add('t', "generators: show the primal tree and dual cotree", [this, &context] {
            showTrees_ = !showTrees_;
            redraw(context);
        });
        keys.add('b', "connection: balance the indices automatically, or not", [this, &context] {
            layout_->setBalancing(!layout_->balancing());
            fieldStale_ = true;
            redraw(context);
        });
        keys.add('r', "connection: remove the placed singularities", [this, &context] {
            layout_->clearPlaced();
            fieldStale_ = true;
            redraw(context);
        });
        keys.add('.', "more arrows", [this, &context] {
            arrows_ = std::min(arrows_ * 2, 64000);
            redraw(context);
        });
        keys.add(',', "fewer arrows", [this, &context] {
            arrows_ = std::max(arrows_ / 2, 50);
            redraw(context);
        });
    }

    void select(ModeContext& context, int index) override
    {
        variant_ = index;
        // A new view tries the exercise code again (after a failure it may print its error again).
        failed_ = Failures();
        redraw(context);
    }

    void click(ModeContext& context, const SurfacePick& pick, bool shift) override
    {
        if (variant_ != Design) {
            if (shift) context.message("singularities are placed in the connection view (key 4)");
            return;
        }
        if (!shift) {
            context.message("shift+click on a vertex to add or remove a singularity");
            return;
        }
        if (!closedSurface_) {
            requireClosed(context, "trivial connections");
            return;
        }
        layout_->step(pick.vertex);
        const VertexData<int> k = layout_->indices();
        const int now = k[static_cast<std::size_t>(pick.vertex)];
        context.message("vertex " + std::to_string(pick.vertex) + ": " +
                        (now == 0 ? std::string("no singularity") : "index " + std::string(now > 0 ? "+1" : "-1")));
        fieldStale_ = true;
        failed_.connection = false;
        redraw(context);
    }

    std::string status() const override
    {
        std::ostringstream s;
        if (variant_ == Hodge) {
            if (hodge_)
                s << "part: " << kPartNames[part_] << "  |  energy share "
                  << formatValue(hodge_->share[static_cast<std::size_t>(part_)]);
            else
                s << "part: omega (no decomposition)";
        } else if (variant_ == Generators && treeCotree_) {
            s << treeCotree_->generators.size() << " generators (2g = " << 2 * genus_ << ")";
            if (showTrees_) s << "  |  green tree, red cotree";
        } else if (variant_ == Harmonic && !bases_.empty()) {
            s << "basis " << basis_ + 1 << " of " << bases_.size();
        } else if (variant_ == Design && closedSurface_) {
            s << designStatus();
        }
        return s.str();
    }

private:
    struct HodgeParts {
        DenseVector<double> parts[4];
        double share[4];  // energy of each part / energy of omega, in the star1 inner product
    };
    struct Failures {
        bool hodge = false, treeCotree = false, bases = false, connection = false;
    };

    // --- computations, each once (a failure is remembered until the view is selected again) ---

    bool ensureHodge(ModeContext& context)
    {
        if (hodge_ || failed_.hodge) return bool(hodge_);
        const Mesh& mesh = context.mesh();
        failed_.hodge = !context.attempt("decomposing the 1-form", [&] {
            const HodgeDecomposition hodge(mesh);
            const DenseVector<double> alpha = hodge.computeZeroFormPotential(omega_);
            const DenseVector<double> beta = hodge.computeTwoFormPotential(omega_);
            if (alpha.size() != mesh.nVertices())
                throw std::runtime_error("computeZeroFormPotential gave " + std::to_string(alpha.size()) +
                                         " values for " + std::to_string(mesh.nVertices()) + " vertices");
            if (beta.size() != mesh.nFaces())
                throw std::runtime_error("computeTwoFormPotential gave " + std::to_string(beta.size()) +
                                         " values for " + std::to_string(mesh.nFaces()) + " faces");
            HodgeParts h;
            h.parts[Omega] = omega_;
            h.parts[Exact] = hodge.exactPart(alpha);
            h.parts[Coexact] = hodge.coexactPart(beta);
            h.parts[HarmonicPart] = hodge.extractHarmonicPart(omega_, alpha, beta);
            requireOneForm(mesh, h.parts[Exact], "the exact part d0 alpha");
            requireOneForm(mesh, h.parts[Coexact], "the coexact part");
            requireOneForm(mesh, h.parts[HarmonicPart], "extractHarmonicPart");
            const double total = std::max(omega_.dot(hodge.star1 * omega_), 1e-300);
            for (int p = 0; p < 4; ++p) h.share[p] = h.parts[p].dot(hodge.star1 * h.parts[p]) / total;
            hodge_ = std::move(h);
        });
        return bool(hodge_);
    }

    bool requireClosed(ModeContext& context, const char* what)
    {
        const Mesh& mesh = context.mesh();
        if (mesh.isClosed() && mesh.connectedComponents() == 1) return true;
        context.message(std::string(what) + " need one closed surface; this mesh has " +
                        std::to_string(mesh.nBoundaryLoops()) + " boundary loop(s) and " +
                        std::to_string(mesh.connectedComponents()) + " component(s)");
        return false;
    }

    bool ensureTreeCotree(ModeContext& context)
    {
        if (treeCotree_ || failed_.treeCotree) return bool(treeCotree_);
        if (!requireClosed(context, "generators")) {
            failed_.treeCotree = true;
            return false;
        }
        const Mesh& mesh = context.mesh();
        genus_ = mesh.genus();
        failed_.treeCotree = !context.attempt("building the tree-cotree generators", [&] {
            auto tc = std::make_unique<TreeCotree>(mesh);
            tc->build();
            for (std::size_t i = 0; i < tc->generators.size(); ++i) {
                const std::string problem = dualLoopProblem(mesh, tc->generators[i]);
                if (!problem.empty()) throw std::runtime_error("generator " + std::to_string(i) + ": " + problem);
            }
            treeCotree_ = std::move(tc);
        });
        if (treeCotree_ && static_cast<int>(treeCotree_->generators.size()) != 2 * genus_)
            context.message("TreeCotree found " + std::to_string(treeCotree_->generators.size()) +
                            " generators; a surface of genus " + std::to_string(genus_) + " has " +
                            std::to_string(2 * genus_));
        return bool(treeCotree_);
    }

    bool ensureBases(ModeContext& context)
    {
        if (!bases_.empty() || failed_.bases) return !bases_.empty();
        if (!ensureTreeCotree(context)) return false;
        const Mesh& mesh = context.mesh();
        if (treeCotree_->generators.empty()) {
            context.message("a surface of genus 0 has no harmonic 1-forms");
            return false;
        }
        failed_.bases = !context.attempt("building the harmonic bases", [&] {
            HarmonicBases harmonic(mesh);
            std::vector<DenseVector<double>> bases;
            harmonic.build(treeCotree_->generators, bases);
            if (bases.size() != treeCotree_->generators.size())
                throw std::runtime_error("HarmonicBases::build gave " + std::to_string(bases.size()) + " bases for " +
                                         std::to_string(treeCotree_->generators.size()) + " generators");
            for (std::size_t i = 0; i < bases.size(); ++i)
                requireOneForm(mesh, bases[i], "basis " + std::to_string(i + 1));
            bases_ = std::move(bases);
        });
        return !bases_.empty();
    }

    bool ensureField(ModeContext& context)
    {
        if (!fieldStale_) return fieldAngles_.size() > 0;
        if (failed_.connection) return false;
        if (!connection_) {
            if (!requireClosed(context, "trivial connections")) {
                failed_.connection = true;
                return false;
            }
            const Mesh& mesh = context.mesh();
            failed_.connection = !context.attempt("setting up the trivial connection",
                                                  [&] { connection_ = std::make_unique<Connection>(mesh); });
            if (!connection_) return false;
        }
        fieldAngles_.resize(0);
        if (layout_->missing() != 0) {
            fieldStale_ = false;  // nothing to compute until the sum is right
            return false;
        }
        const Mesh& mesh = context.mesh();
        failed_.connection = !context.attempt("computing the connection", [&] {
            DenseVector<double> angles;
            connection_->compute(layout_->indices(), angles);
            requireOneForm(mesh, angles, "Connection::compute");
            fieldAngles_ = angles;
        });
        fieldStale_ = failed_.connection;
        return fieldAngles_.size() > 0;
    }

    // --- drawing ---

    void redraw(ModeContext& context)
    {
        Scene& scene = context.scene();
        scene.clear();
        const Mesh& mesh = context.mesh();
        const FaceSample sample = spreadFaces(mesh, arrows_);
        if (variant_ == Hodge) {
            // omega needs no exercise code, so it is shown even when the decomposition fails.
            const DenseVector<double>& form = ensureHodge(context) ? hodge_->parts[part_] : omega_;
            const int shown = hodge_ ? part_ : Omega;
            drawOneForm(scene, mesh, form, sample, kPartColors[shown]);
        } else if (variant_ == Generators) {
            if (ensureTreeCotree(context)) drawGenerators(scene, mesh);
        } else if (variant_ == Harmonic) {
            if (ensureBases(context)) {
                basis_ = std::clamp(basis_, 0, static_cast<int>(bases_.size()) - 1);
                drawOneForm(scene, mesh, bases_[static_cast<std::size_t>(basis_)], sample, kPartColors[HarmonicPart]);
                LineSet loop;
                loop.width = 3.0f;
                addLoop(loop, treeCotree_->generators[static_cast<std::size_t>(basis_)], loopColor(basis_));
                scene.lines.push_back(std::move(loop));
            }
        } else {
            drawDesign(context, sample);
        }
        context.sceneChanged();
    }

    static void drawOneForm(Scene& scene, const Mesh& mesh, const DenseVector<double>& form, const FaceSample& sample,
                            const glm::vec3& color)
    {
        LineSet arrows;
        ArrowStyle style;
        style.color = color;
        addFaceArrows(arrows, mesh, oneFormToFaceVectors(mesh, form), sample, style);
        scene.lines.push_back(std::move(arrows));
    }

    glm::vec3 loopColor(int i) const
    {
        const double n = std::max<double>(1.0, treeCotree_ ? treeCotree_->generators.size() : 1.0);
        return colormapColor(Colormap::Cyclic, i / n) * 0.85f;
    }

    // A dual loop as a polyline through the midpoints of the edges it crosses and the centroids
    // of the faces it enters.
    static void addLoop(LineSet& lines, const DualLoop& loop, const glm::vec3& color)
    {
        std::vector<Vector3> path;
        for (HalfEdge h : loop) {
            path.push_back(0.5 * (h.vertex().position() + h.tipVertex().position()));
            path.push_back(h.face().centroid());
        }
        lines.addPolyline(path, true, color);
    }

    void drawGenerators(Scene& scene, const Mesh& mesh) const
    {
        if (showTrees_) {
            LineSet trees;
            trees.width = 1.0f;
            for (Vertex v : mesh.vertices()) {
                const HalfEdge h = treeCotree_->primalParent[v];
                if (h.isValid()) trees.add(h.vertex().position(), h.tipVertex().position(), kTreeColor);
            }
            for (Face f : mesh.faces()) {
                const HalfEdge h = treeCotree_->dualParent[f];
                if (!h.isValid()) continue;
                const Vector3 mid = 0.5 * (h.vertex().position() + h.tipVertex().position());
                trees.add(h.flip().face().centroid(), mid, kCotreeColor);
                trees.add(mid, f.centroid(), kCotreeColor);
            }
            scene.lines.push_back(std::move(trees));
        }
        LineSet loops;
        loops.width = 3.0f;
        for (std::size_t i = 0; i < treeCotree_->generators.size(); ++i)
            addLoop(loops, treeCotree_->generators[i], loopColor(static_cast<int>(i)));
        scene.lines.push_back(std::move(loops));
    }

    void drawDesign(ModeContext& context, const FaceSample& sample)
    {
        if (!closedSurface_) {
            requireClosed(context, "trivial connections");
            return;
        }
        Scene& scene = context.scene();
        const Mesh& mesh = context.mesh();
        for (const Singularity& s : layout_->placed())
            scene.markers.add(mesh.position[static_cast<std::size_t>(s.vertex)],
                              s.index > 0 ? colors::positive : colors::negative);
        for (const Singularity& s : layout_->automatic())
            scene.markers.add(mesh.position[static_cast<std::size_t>(s.vertex)],
                              s.index > 0 ? kAutoPositive : kAutoNegative);
        if (!ensureField(context)) return;
        LineSet arrows;
        ArrowStyle style;
        style.color = kFieldColor;
        style.referenceMagnitude = 1.0;  // a direction field: every arrow the same length
        addFaceArrows(arrows, mesh, connectionToFaceVectors(mesh, fieldAngles_), sample, style);
        scene.lines.push_back(std::move(arrows));
    }

    std::string designStatus() const
    {
        int plus = 0, minus = 0, autos = 0;
        for (const Singularity& s : layout_->placed()) (s.index > 0 ? plus : minus) += 1;
        for (const Singularity& s : layout_->automatic()) autos += s.index;
        std::ostringstream s;
        s << "placed: " << plus << " x +1, " << minus << " x -1";
        const int chi = layout_->eulerCharacteristic();
        if (layout_->balancing()) {
            if (autos != 0) s << "; auto: " << std::abs(autos) << (autos > 0 ? " x +1" : " x -1");
            s << "  |  sum k = chi = " << chi;
        } else {
            const int missing = layout_->missing();
            s << "  |  sum k = " << chi - missing << ", chi = " << chi;
            if (missing != 0) s << ": add " << std::abs(missing) << (missing > 0 ? " x +1" : " x -1") << " (or b)";
        }
        return s.str();
    }

    void stepBasis(ModeContext& context, int by)
    {
        if (variant_ != Harmonic) context.message("bases are stepped through in the harmonic view (key 3)");
        const int n = std::max<int>(1, static_cast<int>(bases_.size()));
        basis_ = ((basis_ + by) % n + n) % n;
        redraw(context);
    }

    int variant_ = Hodge;
    int part_ = Omega;
    int basis_ = 0;
    int arrows_ = 700;
    int genus_ = 0;
    bool showTrees_ = false;
    bool closedSurface_ = false;  // one closed component: what tree-cotree and connections need
    bool fieldStale_ = true;
    Failures failed_;
    DenseVector<double> omega_;
    std::optional<HodgeParts> hodge_;
    std::unique_ptr<TreeCotree> treeCotree_;
    std::vector<DenseVector<double>> bases_;
    std::unique_ptr<Connection> connection_;
    std::optional<SingularityLayout> layout_;
    DenseVector<double> fieldAngles_;
};

}  // namespace

DEC_VIEWER_CHAPTER(8, "vector fields: Hodge parts, generators, harmonic bases, field design (shift+click)",
                   [] { return std::make_unique<VectorFieldMode>(); });
