#pragma once
// The singularities of a designed direction field (chapter 8): the ones the user places, and the
// ones the viewer adds on its own so that the indices always sum to the Euler characteristic, as
// Poincaré–Hopf demands of a field on a closed surface (and Gauss–Bonnet of a trivial connection:
// Σ (2π k_v − K_v) = 0 needs Σ k_v = Σ K_v / 2π = χ).
//
// Balancing: with the placed indices summing to s, |χ − s| automatic singularities of index
// sign(χ − s) make up the difference. Existing ones are kept while still needed (the newest go
// first); new ones go to the vertex farthest from every singularity there is. Without balancing
// there are no automatic ones and missing() says how far the sum is from χ.

#include <dec/Mesh.h>

#include <vector>

namespace dec::app {

struct Singularity {
    int vertex;
    int index;  // +1 or −1
};

class SingularityLayout {
public:
    explicit SingularityLayout(const Mesh& mesh);

    // Steps the index at vertex v through 0 → +1 → −1 → 0, starting from what is there now
    // (placed or automatic); the result counts as placed. Then balances again.
    void step(int vertex);
    // Removes every placed singularity (automatic ones then take over the whole sum).
    void clearPlaced();
    void setBalancing(bool on);
    bool balancing() const { return balancing_; }

    const std::vector<Singularity>& placed() const { return placed_; }
    const std::vector<Singularity>& automatic() const { return automatic_; }
    // The index at every vertex, placed and automatic together (0 elsewhere).
    VertexData<int> indices() const;
    // χ minus the sum of all indices: 0 whenever balancing is on.
    int missing() const;
    int eulerCharacteristic() const { return chi_; }

private:
    void balance();
    int placedSum() const;
    int farthestVertex() const;
    int indexAt(int vertex) const;

    std::vector<Vector3> positions_;
    int chi_ = 0;
    bool balancing_ = true;
    std::vector<Singularity> placed_, automatic_;
};

}  // namespace dec::app
