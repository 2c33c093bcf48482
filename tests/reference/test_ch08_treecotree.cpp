// Chapter 8, Coding 17: homology generators by tree-cotree.

#include "TestSupport.h"
#include "checks/IndependentHomology.h"
#include "test_ch08_meshes.h"

#include <dec/MeshGenerators.h>
#include <dec/TreeCotree.h>

#include <catch2/catch.hpp>

#include <Eigen/LU>

#include <cmath>

using namespace dec;

namespace {

void checkTreeCotree(const Mesh& m, int genus)
{
    REQUIRE(m.genus() == genus);
    TreeCotree tc(m);
    tc.build();

    // Primal tree: |V| - 1 edges, every vertex but the root reached from its parent, no cycles.
    int treeEdges = 0;
    for (Vertex v : m.vertices()) {
        const HalfEdge h = tc.primalParent[v];
        if (v.index() == 0) {
            CHECK_FALSE(h.isValid());
            continue;
        }
        REQUIRE(h.isValid());
        CHECK(h.tipVertex() == v);
        ++treeEdges;
        Vertex w = v;
        int steps = 0;
        while (tc.primalParent[w].isValid() && steps <= m.nVertices()) {
            w = tc.primalParent[w].vertex();
            ++steps;
        }
        CHECK(w.index() == 0);
    }
    CHECK(treeEdges == m.nVertices() - 1);

    // Dual cotree: |F| - 1 dual edges, none crossing the primal tree, no cycles.
    int cotreeEdges = 0;
    for (Face f : m.faces()) {
        const HalfEdge h = tc.dualParent[f];
        if (f.index() == 0) {
            CHECK_FALSE(h.isValid());
            continue;
        }
        REQUIRE(h.isValid());
        CHECK(h.face() == f);
        CHECK_FALSE(tc.inPrimalTree(h.edge()));
        ++cotreeEdges;
        Face g = f;
        int steps = 0;
        while (tc.dualParent[g].isValid() && steps <= m.nFaces()) {
            g = tc.dualParent[g].flip().face();
            ++steps;
        }
        CHECK(g.index() == 0);
    }
    CHECK(cotreeEdges == m.nFaces() - 1);
    int bothTrees = 0;
    for (Edge e : m.edges()) bothTrees += tc.inPrimalTree(e) && tc.inDualTree(e);
    CHECK(bothTrees == 0);

    // Exactly 2g generators, each a closed dual loop that crosses no primal tree edge and exactly one
    // edge outside both trees.
    REQUIRE(static_cast<int>(tc.generators.size()) == 2 * genus);
    for (const DualLoop& loop : tc.generators) {
        CHECK(dualLoopProblem(m, loop).empty());
        int outside = 0;
        for (HalfEdge h : loop) {
            CHECK_FALSE(tc.inPrimalTree(h.edge()));
            outside += !tc.inDualTree(h.edge());
        }
        CHECK(outside == 1);
    }
    // ... and together a basis of the homology: unimodular intersections with a primal basis.
    if (genus > 0) {
        const auto primal = grader::primalHomologyBasis(m);
        REQUIRE(static_cast<int>(primal.size()) == 2 * genus);
        const DenseMatrix<double> M = grader::intersectionMatrix(m, primal, tc.generators);
        CHECK(std::abs(M.determinant()) == Approx(1.0).margin(1e-9));
    }
}

}  // namespace

TEST_CASE("tree-cotree on a sphere: trees and no generators", "[ch08][treecotree]")
{
    checkTreeCotree(generate::icosphere(3), 0);
}

TEST_CASE("tree-cotree on a torus: two generators", "[ch08][treecotree]")
{
    checkTreeCotree(generate::torus(2.0, 0.6, 15, 9), 1);
}

TEST_CASE("tree-cotree on genus 2 and 3", "[ch08][treecotree]")
{
    checkTreeCotree(test::holedPlate(2), 2);
    checkTreeCotree(test::holedPlate(3, 2), 3);
    checkTreeCotree(generate::genusSurface(2, 1), 2);
    checkTreeCotree(generate::genusSurface(3, 0), 3);
}

TEST_CASE("tree-cotree can be rebuilt: generators are replaced, not appended", "[ch08][treecotree]")
{
    const Mesh m = generate::torus(2.0, 0.6, 8, 6);
    TreeCotree tc(m);
    tc.build();
    tc.build();
    CHECK(tc.generators.size() == 2);
}

TEST_CASE("tree-cotree refuses a mesh with boundary", "[ch08][treecotree]")
{
    const Mesh m = generate::disk(3);
    CHECK_THROWS_AS(TreeCotree(m), std::invalid_argument);
}
