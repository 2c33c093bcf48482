#include <dec/viewer/FaceArrows.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace dec::viewer {

FaceSample spreadFaces(const Mesh& mesh, int count)
{
    FaceSample sample;
    const int n = mesh.nFaces();
    if (n == 0) return sample;
    const double area = mesh.totalArea();
    if (count >= n || !(area > 0.0)) {
        for (int f = 0; f < n; ++f) sample.faces.push_back(f);
        sample.spacing = area > 0.0 ? std::sqrt(area / n) : mesh.meanEdgeLength();
        return sample;
    }
    // A surface of area A passes through about 1.5 A / s² cubes of side s (A / s² when it is an
    // axis-aligned plane, up to √3 A / s² tilted); the first face (in index order) whose centroid
    // falls in a cube stands for it.
    sample.spacing = std::sqrt(1.5 * area / std::max(count, 1));
    const Vector3 origin = mesh.boundingBoxMin();
    std::map<std::tuple<long, long, long>, int> chosen;
    for (Face f : mesh.faces()) {
        const Vector3 cell = ((f.centroid() - origin) / sample.spacing).array().floor();
        chosen.emplace(std::make_tuple(long(cell.x()), long(cell.y()), long(cell.z())), f.index());
    }
    for (const auto& entry : chosen) sample.faces.push_back(entry.second);
    std::sort(sample.faces.begin(), sample.faces.end());
    return sample;
}

int addFaceArrows(LineSet& lines, const Mesh& mesh, const FaceData<Vector3>& vectors, const FaceSample& sample,
                  const ArrowStyle& style)
{
    std::vector<double> magnitudes;
    for (int f : sample.faces) {
        if (f >= static_cast<int>(vectors.size())) continue;
        const double m = vectors[static_cast<std::size_t>(f)].norm();
        if (std::isfinite(m) && m > 0.0) magnitudes.push_back(m);
    }
    if (magnitudes.empty()) return 0;
    double reference = style.referenceMagnitude;
    if (!(reference > 0.0)) {
        const std::size_t k = static_cast<std::size_t>(0.95 * static_cast<double>(magnitudes.size() - 1));
        std::nth_element(magnitudes.begin(), magnitudes.begin() + static_cast<long>(k), magnitudes.end());
        reference = magnitudes[k];
    }
    const double fullLength = style.lengthShare * sample.spacing;
    lines.width = style.width;
    int drawn = 0;
    for (int index : sample.faces) {
        if (index >= static_cast<int>(vectors.size())) continue;
        const Vector3& v = vectors[static_cast<std::size_t>(index)];
        const double m = v.norm();
        if (!std::isfinite(m) || !(m > 0.0)) continue;
        const Face f = mesh.face(index);
        const Vector3 arrow = v * (fullLength * std::min(m / reference, 1.0) / m);
        lines.addArrow(f.centroid() - 0.5 * arrow, arrow, f.normal(), style.color);
        ++drawn;
    }
    return drawn;
}

}  // namespace dec::viewer
