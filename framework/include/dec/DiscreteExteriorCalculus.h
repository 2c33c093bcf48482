#pragma once
// Coding 14-15 (notes §3.6, §8.1.3): the discrete exterior derivatives and the diagonal Hodge stars
// as sparse matrices. Each is built by a static build() templated on the scalar type T (double or
// Complex); the entries are real in every case, so one set of operators serves real and complex
// problems alike. Rows and columns are element indices (v.index(), e.index(), f.index()) and the
// orientations are those of OneForms.h: edge e runs from the tail to the tip of halfedge 2e; the
// face of a halfedge is counter-clockwise. Only real faces are 2-cells: on a mesh with boundary, d1
// and star2 have nFaces() rows and the virtual boundary faces contribute nothing.
//
// The builders are defined (and instantiated for double and Complex) in the Coding 14 and 15
// exercise units.

#include <dec/LinearAlgebra.h>
#include <dec/Mesh.h>

namespace dec {

// Coding 14. star0 (|V|x|V|, diagonal): the dual cell area of each vertex, Vertex::dualArea()
// (one third of the areas of the faces around it).
template <class T>
class HodgeStar0Form {
public:
    static void build(const Mesh& mesh, SparseMatrix<T>& star0);
};

// Coding 14. star1 (|E|x|E|, diagonal): dual over primal edge length, the cotan weight
// (cot a + cot b) / 2 of the angles opposite the edge; a boundary edge has only one such angle.
template <class T>
class HodgeStar1Form {
public:
    static void build(const Mesh& mesh, SparseMatrix<T>& star1);
};

// Coding 14. star2 (|F|x|F|, diagonal): one over the area of each real face.
template <class T>
class HodgeStar2Form {
public:
    static void build(const Mesh& mesh, SparseMatrix<T>& star2);
};

// Coding 15. d0 (|E|x|V|): row e has -1 at the tail and +1 at the tip of edge e.
template <class T>
class ExteriorDerivative0Form {
public:
    static void build(const Mesh& mesh, SparseMatrix<T>& d0);
};

// Coding 15. d1 (|F|x|E|): row f has, for each halfedge h of face f, +1 at edge(h) when h is the
// edge's halfedge 2e and -1 when it is 2e+1. d1 * d0 = 0 exactly.
template <class T>
class ExteriorDerivative1Form {
public:
    static void build(const Mesh& mesh, SparseMatrix<T>& d1);
};

}  // namespace dec
