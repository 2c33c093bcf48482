#include "SingularityLayout.h"

#include <algorithm>
#include <cstdlib>
#include <limits>

namespace dec::app {

SingularityLayout::SingularityLayout(const Mesh& mesh)
    : positions_(mesh.position.raw()), chi_(mesh.eulerCharacteristic())
{
    balance();
}

int SingularityLayout::indexAt(int vertex) const
{
    int k = 0;
    for (const Singularity& s : placed_) k += s.vertex == vertex ? s.index : 0;
    for (const Singularity& s : automatic_) k += s.vertex == vertex ? s.index : 0;
    return k;
}

void SingularityLayout::step(int vertex)
{
    if (vertex < 0 || vertex >= static_cast<int>(positions_.size())) return;
    const int now = indexAt(vertex);
    const int next = now == 0 ? 1 : now == 1 ? -1 : 0;
    auto at = [vertex](const Singularity& s) { return s.vertex == vertex; };
    placed_.erase(std::remove_if(placed_.begin(), placed_.end(), at), placed_.end());
    automatic_.erase(std::remove_if(automatic_.begin(), automatic_.end(), at), automatic_.end());
    if (next != 0) placed_.push_back({vertex, next});
    balance();
}

void SingularityLayout::clearPlaced()
{
    placed_.clear();
    balance();
}

void SingularityLayout::setBalancing(bool on)
{
    balancing_ = on;
    balance();
}

VertexData<int> SingularityLayout::indices() const
{
    VertexData<int> k(positions_.size(), 0);
    for (const Singularity& s : placed_) k[static_cast<std::size_t>(s.vertex)] += s.index;
    for (const Singularity& s : automatic_) k[static_cast<std::size_t>(s.vertex)] += s.index;
    return k;
}

int SingularityLayout::placedSum() const
{
    int sum = 0;
    for (const Singularity& s : placed_) sum += s.index;
    return sum;
}

int SingularityLayout::missing() const
{
    int sum = placedSum();
    for (const Singularity& s : automatic_) sum += s.index;
    return chi_ - sum;
}

void SingularityLayout::balance()
{
    if (!balancing_) {
        automatic_.clear();
        return;
    }
    const int deficit = chi_ - placedSum();
    const int sign = deficit > 0 ? 1 : -1;
    const std::size_t needed = static_cast<std::size_t>(std::abs(deficit));
    // Keep the oldest automatic singularities that still have the right sign.
    std::vector<Singularity> kept;
    for (const Singularity& s : automatic_)
        if (s.index == sign && kept.size() < needed) kept.push_back(s);
    automatic_ = kept;
    while (automatic_.size() < needed) automatic_.push_back({farthestVertex(), sign});
}

// The vertex whose distance to the nearest singularity is largest; with none yet, the vertex
// farthest from the centre of the bounding box. Ties go to the lowest index.
int SingularityLayout::farthestVertex() const
{
    std::vector<Vector3> taken;
    for (const Singularity& s : placed_) taken.push_back(positions_[static_cast<std::size_t>(s.vertex)]);
    for (const Singularity& s : automatic_) taken.push_back(positions_[static_cast<std::size_t>(s.vertex)]);
    if (taken.empty()) {
        Vector3 lo = positions_.front(), hi = lo;
        for (const Vector3& p : positions_) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
        taken.push_back(0.5 * (lo + hi));
    }
    int best = 0;
    double bestDistance = -1.0;
    for (std::size_t v = 0; v < positions_.size(); ++v) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const Vector3& t : taken) nearest = std::min(nearest, (positions_[v] - t).squaredNorm());
        if (nearest > bestDistance) bestDistance = nearest, best = static_cast<int>(v);
    }
    return best;
}

}  // namespace dec::app
