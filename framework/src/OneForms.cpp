#include <dec/OneForms.h>

#include <cmath>
#include <queue>

namespace dec {

namespace {

void requireEdgeValues(const Mesh& mesh, const DenseVector<double>& values, const char* what)
{
    if (values.size() != mesh.nEdges())
        throw LinearAlgebraError(std::string(what) + ": the 1-form has " + std::to_string(values.size()) +
                                 " values, the mesh " + std::to_string(mesh.nEdges()) + " edges");
}

}  // namespace

double wrapAngle(double a)
{
    a = std::remainder(a, 2.0 * PI);  // in [-pi, pi]
    return a <= -PI ? a + 2.0 * PI : a;
}

std::string dualLoopProblem(const Mesh& mesh, const DualLoop& loop)
{
    if (loop.empty()) return "the loop is empty";
    const std::size_t n = loop.size();
    for (std::size_t i = 0; i < n; ++i) {
        const HalfEdge h = loop[i];
        if (!h.isValid() || &h.mesh() != &mesh || h.index() >= mesh.nHalfEdges())
            return "step " + std::to_string(i) + " is not a halfedge of this mesh";
        if (h.onBoundary() || h.flip().onBoundary())
            return "step " + std::to_string(i) + " crosses boundary edge " + std::to_string(h.edge().index());
        const HalfEdge next = loop[(i + 1) % n];
        if (!next.isValid() || next.index() >= mesh.nHalfEdges()) continue;  // reported at its own step
        if (next.flip().face() != h.face())
            return "step " + std::to_string(i) + " enters face " + std::to_string(h.face().index()) + " but step " +
                   std::to_string((i + 1) % n) + " leaves face " + std::to_string(next.flip().face().index());
    }
    return {};
}

std::vector<int> loopFaces(const DualLoop& loop)
{
    std::vector<int> faces;
    faces.reserve(loop.size());
    for (HalfEdge h : loop) faces.push_back(h.face().index());
    return faces;
}

double integrate(const DualLoop& loop, const DenseVector<double>& dualForm)
{
    if (loop.empty()) return 0.0;
    requireEdgeValues(loop.front().mesh(), dualForm, "integrate");
    double sum = 0.0;
    for (HalfEdge h : loop) sum += orientationSign(h) * dualForm[h.edge().index()];
    return sum;
}

TangentFrame faceFrame(Face f)
{
    const Vector3 normal = f.normal();
    const Vector3 x = f.halfedge().vector().normalized();
    return {x, normal.cross(x), normal};
}

double angleInFace(Face f, const Vector3& w)
{
    const TangentFrame frame = faceFrame(f);
    return std::atan2(w.dot(frame.y), w.dot(frame.x));
}

Vector3 directionInFace(Face f, double theta)
{
    const TangentFrame frame = faceFrame(f);
    return std::cos(theta) * frame.x + std::sin(theta) * frame.y;
}

double transportAngle(Edge e)
{
    const HalfEdge h = e.halfedge();
    if (h.onBoundary() || h.flip().onBoundary()) return 0.0;
    const Vector3 t = h.vector();
    return wrapAngle(angleInFace(h.face(), t) - angleInFace(h.flip().face(), t));
}

double levicivitaHolonomy(const DualLoop& loop)
{
    double sum = 0.0;
    for (HalfEdge h : loop) sum += orientationSign(h) * transportAngle(h.edge());
    return wrapAngle(sum);
}

FaceData<Vector3> oneFormToFaceVectors(const Mesh& mesh, const DenseVector<double>& omega)
{
    requireEdgeValues(mesh, omega, "oneFormToFaceVectors");
    FaceData<Vector3> vectors(static_cast<std::size_t>(mesh.nFaces()), Vector3::Zero());
    for (Face f : mesh.faces()) {
        const Vector3 n = f.normal();
        const double area = 0.5 * f.halfedge().vector().cross(f.halfedge().next().vector()).norm();
        if (!(area > 0.0)) continue;
        // Whitney form sum over halfedges a->b (opposite corner c) of w_ab (l_a grad l_b - l_b grad l_a),
        // at the barycentre (all l = 1/3): (1 / 6A) sum w_ab n x (a + b - 2c).
        Vector3 sum = Vector3::Zero();
        for (HalfEdge h : f.halfedges()) {
            const Vector3& a = h.vertex().position();
            const Vector3& b = h.tipVertex().position();
            const Vector3& c = h.next().tipVertex().position();
            sum += orientationSign(h) * omega[h.edge().index()] * n.cross(a + b - 2.0 * c);
        }
        vectors[f] = sum / (6.0 * area);
    }
    return vectors;
}

namespace {

// Breadth-first transport from the root over dual edges between real faces: theta[f] for every face
// reached, reached[f] = 1 for those.
void transportFromRoot(const Mesh& mesh, const DenseVector<double>& angles, Face root, double rootAngle,
                       FaceData<double>& theta, std::vector<char>& reached)
{
    requireEdgeValues(mesh, angles, "connection transport");
    theta = FaceData<double>(static_cast<std::size_t>(mesh.nFaces()), 0.0);
    reached.assign(static_cast<std::size_t>(mesh.nFaces()), 0);
    if (mesh.nFaces() == 0) return;
    if (root.index() < 0 || root.index() >= mesh.nFaces()) root = mesh.face(0);
    std::queue<Face> bag;
    reached[static_cast<std::size_t>(root.index())] = 1;
    theta[root] = rootAngle;
    bag.push(root);
    while (!bag.empty()) {
        const Face f = bag.front();
        bag.pop();
        for (HalfEdge h : f.halfedges()) {
            // Cross from f = h.face() into g, along the dual of `into` = h.flip().
            const HalfEdge into = h.flip();
            const Face g = into.face();
            if (g.isBoundary() || reached[static_cast<std::size_t>(g.index())]) continue;
            theta[g] = theta[f] + orientationSign(into) * (transportAngle(into.edge()) - angles[into.edge().index()]);
            reached[static_cast<std::size_t>(g.index())] = 1;
            bag.push(g);
        }
    }
}

}  // namespace

FaceData<double> connectionToFaceAngles(const Mesh& mesh, const DenseVector<double>& angles, Face root,
                                        double rootAngle)
{
    FaceData<double> theta;
    std::vector<char> reached;
    transportFromRoot(mesh, angles, root, rootAngle, theta, reached);
    return theta;
}

FaceData<Vector3> connectionToFaceVectors(const Mesh& mesh, const DenseVector<double>& angles, Face root,
                                          double rootAngle)
{
    FaceData<double> theta;
    std::vector<char> reached;
    transportFromRoot(mesh, angles, root, rootAngle, theta, reached);
    FaceData<Vector3> vectors(static_cast<std::size_t>(mesh.nFaces()), Vector3::Zero());
    for (Face f : mesh.faces())
        if (reached[static_cast<std::size_t>(f.index())]) vectors[f] = directionInFace(f, theta[f]);
    return vectors;
}

namespace {

// One representative per connected component: the first vertex of each, in index order.
std::vector<int> componentRoots(const Mesh& mesh, std::vector<int>* componentOfVertex = nullptr)
{
    int count = 0;
    std::vector<int> component = mesh.vertexComponents(count);
    std::vector<int> roots;
    for (int v = 0; v < mesh.nVertices(); ++v)
        if (component[static_cast<std::size_t>(v)] == static_cast<int>(roots.size())) roots.push_back(v);
    if (componentOfVertex) *componentOfVertex = std::move(component);
    return roots;
}

// A positive pin of the size of the matrix's own diagonal, so conditioning does not suffer.
double pinValue(const SparseMatrix<double>& A)
{
    const double mean = A.rows() > 0 ? A.diagonal().cwiseAbs().sum() / static_cast<double>(A.rows()) : 1.0;
    return mean > 0.0 ? mean : 1.0;
}

}  // namespace

void pinVertexConstants(const Mesh& mesh, SparseMatrix<double>& A)
{
    if (A.rows() != mesh.nVertices() || A.cols() != mesh.nVertices())
        throw LinearAlgebraError("pinVertexConstants: the matrix is " + std::to_string(A.rows()) + "x" +
                                 std::to_string(A.cols()) + ", not |V|x|V| = " + std::to_string(mesh.nVertices()));
    const double pin = pinValue(A);
    for (int v : componentRoots(mesh)) A.coeffRef(v, v) += pin;
}

void pinFaceConstants(const Mesh& mesh, SparseMatrix<double>& B)
{
    if (B.rows() != mesh.nFaces() || B.cols() != mesh.nFaces())
        throw LinearAlgebraError("pinFaceConstants: the matrix is " + std::to_string(B.rows()) + "x" +
                                 std::to_string(B.cols()) + ", not |F|x|F| = " + std::to_string(mesh.nFaces()));
    std::vector<int> component;
    const std::vector<int> roots = componentRoots(mesh, &component);
    std::vector<char> hasBoundary(roots.size(), 0);
    std::vector<int> firstFace(roots.size(), -1);
    for (Face f : mesh.faces()) {
        const int c = component[static_cast<std::size_t>(f.halfedge().vertex().index())];
        if (firstFace[static_cast<std::size_t>(c)] < 0) firstFace[static_cast<std::size_t>(c)] = f.index();
    }
    for (Vertex v : mesh.vertices())
        if (v.onBoundary()) hasBoundary[static_cast<std::size_t>(component[static_cast<std::size_t>(v.index())])] = 1;
    const double pin = pinValue(B);
    for (std::size_t c = 0; c < roots.size(); ++c)
        if (!hasBoundary[c] && firstFace[c] >= 0) B.coeffRef(firstFace[c], firstFace[c]) += pin;
}

}  // namespace dec
