// diskWithHoles and planarGrid: flat meshes with one or several boundary loops.

#include <dec/MeshGenerators.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace dec::generate {
namespace {

using Triangles = std::vector<std::array<int, 3>>;

struct PlanarMesh {
    std::vector<Vector2> points;
    Triangles triangles;

    int add(const Vector2& p)
    {
        points.push_back(p);
        return static_cast<int>(points.size()) - 1;
    }
    // Two triangles for the counter-clockwise quad a b c d, split along its shorter diagonal.
    void quad(int a, int b, int c, int d)
    {
        auto at = [this](int i) { return points[static_cast<std::size_t>(i)]; };
        if ((at(a) - at(c)).squaredNorm() <= (at(b) - at(d)).squaredNorm()) {
            triangles.push_back({a, b, c});
            triangles.push_back({a, c, d});
        } else {
            triangles.push_back({a, b, d});
            triangles.push_back({b, c, d});
        }
    }
};

// Fills the region between a round hole (centre c, radius rho) and the polygon `outer` (existing
// point indices, counter-clockwise and star-shaped around c) with `layers` rings of quads. Point
// j of every ring lies on the ray from c through outer[j]; the radii grow geometrically, so that
// cells keep their aspect ratio from the hole to the outer polygon.
void fillAroundHole(PlanarMesh& mesh, const Vector2& c, double rho, const std::vector<int>& outer, int layers)
{
    const std::size_t n = outer.size();
    std::vector<std::vector<int>> rings(static_cast<std::size_t>(layers) + 1, std::vector<int>(n));
    rings[static_cast<std::size_t>(layers)] = outer;
    for (std::size_t j = 0; j < n; ++j) {
        const Vector2 ray = mesh.points[static_cast<std::size_t>(outer[j])] - c;
        const double reach = ray.norm();
        for (int l = 0; l < layers; ++l) {
            const double radius = rho * std::pow(reach / rho, static_cast<double>(l) / layers);
            rings[static_cast<std::size_t>(l)][j] = mesh.add(c + ray * (radius / reach));
        }
    }
    for (int l = 0; l < layers; ++l) {
        const auto& inner = rings[static_cast<std::size_t>(l)];
        const auto& next = rings[static_cast<std::size_t>(l) + 1];
        for (std::size_t j = 0; j < n; ++j) {
            const std::size_t k = (j + 1) % n;
            mesh.quad(inner[j], next[j], next[k], inner[k]);
        }
    }
}

Mesh toMesh(const PlanarMesh& planar)
{
    std::vector<Vector3> positions;
    positions.reserve(planar.points.size());
    for (const Vector2& p : planar.points) positions.emplace_back(p.x(), p.y(), 0.0);
    return Mesh(std::move(positions), planar.triangles);
}

Vector2 polar(double radius, double angle) { return {radius * std::cos(angle), radius * std::sin(angle)}; }

// Hole radius: this fraction of the distance from the hole's centre to the nearest outer point
// makes the log-polar cells square when the ring has 8·resolution points and `resolution` layers.
const double holeFraction = std::exp(-PI / 4.0);

}  // namespace

Mesh diskWithHoles(int holes, int resolution)
{
    if (holes < 0 || holes > 16) throw std::invalid_argument("disk with holes: holes must be from 0 to 16, not " + std::to_string(holes));
    if (resolution < 1) throw std::invalid_argument("disk with holes: resolution must be at least 1, not " + std::to_string(resolution));
    if (holes == 0) return disk(2 * resolution);
    const int n = resolution;
    PlanarMesh mesh;
    if (holes == 1) {
        std::vector<int> circle;
        for (int j = 0; j < 8 * n; ++j) circle.push_back(mesh.add(polar(1.0, 2.0 * PI * j / (8 * n))));
        fillAroundHole(mesh, Vector2::Zero(), holeFraction, circle, n);
        return toMesh(mesh);
    }
    // A row of unit square cells [m, m+1] × [0, 1], each with a hole at its centre. The sides
    // x = m (2n segments each) are shared by neighbouring cells, so that the cells fit together.
    std::vector<std::vector<int>> side(static_cast<std::size_t>(holes) + 1);  // side m, point j at y = j/(2n)
    for (int m = 0; m <= holes; ++m)
        for (int j = 0; j <= 2 * n; ++j) side[static_cast<std::size_t>(m)].push_back(mesh.add({static_cast<double>(m), j / (2.0 * n)}));
    for (int m = 0; m < holes; ++m) {
        const auto& left = side[static_cast<std::size_t>(m)];
        const auto& right = side[static_cast<std::size_t>(m) + 1];
        std::vector<int> outline = {left.front()};
        for (int i = 1; i < 2 * n; ++i) outline.push_back(mesh.add({m + i / (2.0 * n), 0.0}));
        outline.insert(outline.end(), right.begin(), right.end());
        for (int i = 2 * n - 1; i >= 1; --i) outline.push_back(mesh.add({m + i / (2.0 * n), 1.0}));
        outline.insert(outline.end(), left.rbegin(), left.rend() - 1);
        fillAroundHole(mesh, {m + 0.5, 0.5}, 0.5 * holeFraction, outline, n);
    }
    for (Vector2& p : mesh.points) p -= Vector2(holes / 2.0, 0.5);
    return toMesh(mesh);
}

Mesh planarGrid(int nx, int ny, double width, double height)
{
    if (nx < 1 || ny < 1) throw std::invalid_argument("planar grid: nx and ny must be at least 1");
    if (!(width > 0.0) || !(height > 0.0) || !std::isfinite(width) || !std::isfinite(height))
        throw std::invalid_argument("planar grid: width and height must be positive");
    PlanarMesh mesh;
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) mesh.add({width * i / nx, height * j / ny});
    auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return toMesh(mesh);
}

}  // namespace dec::generate
