#include <catch2/catch.hpp>

#include "SingularityLayout.h"

#include <dec/MeshGenerators.h>

#include <numeric>

using namespace dec;
using dec::app::Singularity;
using dec::app::SingularityLayout;

namespace {

int total(const SingularityLayout& layout)
{
    const VertexData<int> k = layout.indices();
    return std::accumulate(k.begin(), k.end(), 0);
}

}  // namespace

TEST_CASE("balanced singularities always sum to the Euler characteristic", "[viewer][singularities]")
{
    const Mesh sphere = generate::icosphere(8);
    SingularityLayout layout(sphere);
    REQUIRE(layout.automatic().size() == 2);
    CHECK(layout.placed().empty());
    CHECK(total(layout) == 2);
    CHECK(layout.missing() == 0);
    // The two automatic +1 lie far apart (antipodal on the unit sphere).
    const Vector3 a = sphere.position[static_cast<std::size_t>(layout.automatic()[0].vertex)];
    const Vector3 b = sphere.position[static_cast<std::size_t>(layout.automatic()[1].vertex)];
    CHECK((a - b).norm() > 1.9);
    const std::vector<Singularity> initial = layout.automatic();

    // A vertex away from both: +1, then -1, then nothing. Automatic singularities that are still
    // needed stay where they are; the newest go first.
    int v = 0;
    while (v == initial[0].vertex || v == initial[1].vertex) ++v;
    layout.step(v);
    REQUIRE(layout.placed().size() == 1);
    CHECK(layout.placed()[0].index == 1);
    REQUIRE(layout.automatic().size() == 1);
    CHECK(layout.automatic()[0].vertex == initial[0].vertex);
    CHECK(total(layout) == 2);
    layout.step(v);
    CHECK(layout.placed()[0].index == -1);
    CHECK(layout.automatic().size() == 3);
    for (const Singularity& s : layout.automatic()) CHECK(s.index == 1);
    CHECK(layout.automatic()[0].vertex == initial[0].vertex);
    CHECK(total(layout) == 2);
    const std::vector<Singularity> three = layout.automatic();
    layout.step(v);
    CHECK(layout.placed().empty());
    REQUIRE(layout.automatic().size() == 2);
    CHECK(layout.automatic()[0].vertex == three[0].vertex);
    CHECK(layout.automatic()[1].vertex == three[1].vertex);

    // Stepping an automatic +1 makes it a placed -1; three automatic +1 make up the sum.
    const int automaticVertex = layout.automatic()[1].vertex;
    layout.step(automaticVertex);
    REQUIRE(layout.placed().size() == 1);
    CHECK(layout.placed()[0].vertex == automaticVertex);
    CHECK(layout.placed()[0].index == -1);
    CHECK(layout.automatic().size() == 3);
    CHECK(total(layout) == 2);
}

TEST_CASE("without balancing the layout says how much is missing", "[viewer][singularities]")
{
    const Mesh genus2 = generate::genusSurface(2, 0);
    REQUIRE(genus2.eulerCharacteristic() == -2);
    SingularityLayout layout(genus2);
    REQUIRE(layout.automatic().size() == 2);
    for (const Singularity& s : layout.automatic()) CHECK(s.index == -1);
    layout.setBalancing(false);
    CHECK(layout.automatic().empty());
    CHECK(layout.missing() == -2);
    layout.step(3);  // +1
    CHECK(layout.missing() == -3);
    layout.step(3);  // -1
    layout.step(5);  // +1
    layout.step(5);  // -1
    CHECK(layout.missing() == 0);
    CHECK(total(layout) == -2);
    layout.setBalancing(true);
    CHECK(layout.automatic().empty());  // nothing left to make up

    const Mesh torus = generate::torus(2.0, 0.7, 24, 12);
    SingularityLayout flat(torus);
    CHECK(flat.automatic().empty());
    CHECK(flat.missing() == 0);
}
