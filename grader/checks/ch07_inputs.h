#pragma once
// The inputs of the chapter 7 eigen tests, made from the mesh and the test's seed by framework
// code only. The runner task builds them to call the exercise code; the judge builds the same
// ones again to check the results, so it never trusts a matrix the runner hands back.

#include <grader/Random.h>

#include <dec/LinearAlgebra.h>
#include <dec/Mesh.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace dec::grader::ch07 {

// Which matrix a smallestEig / residual test uses:
//   graph_laplacian   real: vertex degrees on the diagonal, −1 per edge (constants in the kernel)
//   random_hermitian  complex: Σ_faces bᴴb with random corner weights b summing to 0 (PSD,
//                     exactly the constants in its kernel, entries genuinely complex)
//   known_real / known_complex   40×40, Q diag(λ) Qᴴ with Q unitary, Q e₀ the unit constant
//                     vector: λ₀ = 0, λ₁ = 0.5, the rest in [0.8, 6]
//   near_degenerate   40×40 complex like known_complex with λ₁ = 1, λ₂ = 1 + 1e-6: the inverse
//                     power method cannot separate them in a few steps. Here the constants have
//                     eigenvalue 5, so skipping the mean removal does not make it converge either.
inline bool isComplexMatrix(const std::string& kind)
{
    if (kind == "graph_laplacian" || kind == "known_real") return false;
    if (kind == "random_hermitian" || kind == "known_complex" || kind == "near_degenerate") return true;
    throw std::invalid_argument("unknown matrix '" + kind +
                                "' (graph_laplacian, random_hermitian, known_real, known_complex, near_degenerate)");
}

inline SparseMatrix<double> graphLaplacian(const Mesh& mesh)
{
    std::vector<Triplet<double>> t;
    for (Edge e : mesh.edges()) {
        const int i = e.halfedge().vertex().index(), j = e.halfedge().tipVertex().index();
        t.emplace_back(i, i, 1.0);
        t.emplace_back(j, j, 1.0);
        t.emplace_back(i, j, -1.0);
        t.emplace_back(j, i, -1.0);
    }
    return fromTriplets<double>(mesh.nVertices(), mesh.nVertices(), t);
}

inline SparseMatrix<Complex> randomHermitian(const Mesh& mesh, std::uint64_t seed)
{
    Random random(seed ^ 0x7A3D1E5Bull);
    std::vector<Triplet<Complex>> t;
    for (Face f : mesh.faces()) {
        int corner[3], k = 0;
        for (Vertex v : f.vertices()) corner[k++] = v.index();
        Complex b[3];
        b[0] = Complex(random.uniform(-1, 1), random.uniform(-1, 1));
        b[1] = Complex(random.uniform(-1, 1), random.uniform(-1, 1));
        b[2] = -b[0] - b[1];
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) t.emplace_back(corner[r], corner[c], std::conj(b[r]) * b[c]);
    }
    return fromTriplets<Complex>(mesh.nVertices(), mesh.nVertices(), t);
}

struct KnownSpectrum {
    std::vector<double> eigenvalues;  // of the columns of Q; [0] belongs to the constants, the rest ascend
    DenseMatrix<Complex> Q;           // column k: the unit eigenvector of eigenvalues[k]
};

// The spectrum and eigenvectors of the known_* and near_degenerate matrices.
inline KnownSpectrum knownSpectrum(const std::string& kind, std::uint64_t seed)
{
    const int n = 40;
    const bool complex = isComplexMatrix(kind);
    Random random(seed ^ 0x51C3A9F1ull);
    KnownSpectrum s;
    s.eigenvalues = {kind == "near_degenerate" ? 5.0 : 0.0, kind == "near_degenerate" ? 1.0 : 0.5};
    if (kind == "near_degenerate") s.eigenvalues.push_back(1.0 + 1e-6);
    while (static_cast<int>(s.eigenvalues.size()) < n)
        s.eigenvalues.push_back(random.uniform(0.8, 6.0) + (kind == "near_degenerate" ? 1.5 : 0.0));
    std::sort(s.eigenvalues.begin() + 2, s.eigenvalues.end());
    // Q = H₁ H₂: H₂ = I − 2wwᴴ with w ⟂ e₀ mixes the other directions (complex for complex
    // kinds), H₁ is the real reflection taking e₀ to the unit constant vector.
    DenseMatrix<Complex> w = DenseMatrix<Complex>::Zero(n, 1);
    for (int i = 1; i < n; ++i) w(i, 0) = Complex(random.uniform(-1, 1), complex ? random.uniform(-1, 1) : 0.0);
    w /= w.norm();
    const DenseMatrix<Complex> identity = DenseMatrix<Complex>::Identity(n, n);
    const DenseMatrix<Complex> H2 = identity - 2.0 * w * w.adjoint();
    DenseMatrix<Complex> u = DenseMatrix<Complex>::Constant(n, 1, 1.0 / std::sqrt(static_cast<double>(n)));
    u(0, 0) -= 1.0;
    u /= u.norm();
    const DenseMatrix<Complex> H1 = identity - 2.0 * u * u.adjoint();
    s.Q = H1 * H2;
    return s;
}

template <class T>
SparseMatrix<T> castMatrix(const SparseMatrix<Complex>& A);
template <>
inline SparseMatrix<Complex> castMatrix<Complex>(const SparseMatrix<Complex>& A)
{
    return A;
}
template <>
inline SparseMatrix<double> castMatrix<double>(const SparseMatrix<Complex>& A)
{
    return A.real();
}

// The matrix of a test, as T (double for the real kinds, Complex for the complex ones).
template <class T>
SparseMatrix<T> testMatrix(const Mesh& mesh, const std::string& kind, std::uint64_t seed)
{
    if (isComplexMatrix(kind) != std::is_same<T, Complex>::value)
        throw std::invalid_argument("matrix '" + kind + "' requested with the wrong scalar type");
    if constexpr (std::is_same<T, double>::value) {
        if (kind == "graph_laplacian") return graphLaplacian(mesh);
    } else {
        if (kind == "random_hermitian") return randomHermitian(mesh, seed);
    }
    const KnownSpectrum s = knownSpectrum(kind, seed);
    DenseVector<Complex> d(static_cast<Eigen::Index>(s.eigenvalues.size()));
    for (std::size_t k = 0; k < s.eigenvalues.size(); ++k) d[static_cast<Eigen::Index>(k)] = s.eigenvalues[k];
    const DenseMatrix<Complex> A = s.Q * d.asDiagonal() * s.Q.adjoint();
    return castMatrix<T>(SparseMatrix<Complex>(A.sparseView()));
}

// A start vector (or test vector) of n entries from the seed, not normalized. `stream` picks one
// of several independent vectors.
template <class T>
DenseMatrix<T> seededVector(long n, std::uint64_t seed, int stream);
template <>
inline DenseMatrix<double> seededVector<double>(long n, std::uint64_t seed, int stream)
{
    Random random(seed + 0x9E37ull * static_cast<std::uint64_t>(stream + 1));
    DenseMatrix<double> x(n, 1);
    for (long i = 0; i < n; ++i) x(i, 0) = random.uniform(-1, 1);
    return x;
}
template <>
inline DenseMatrix<Complex> seededVector<Complex>(long n, std::uint64_t seed, int stream)
{
    Random random(seed + 0x9E37ull * static_cast<std::uint64_t>(stream + 1));
    DenseMatrix<Complex> x(n, 1);
    for (long i = 0; i < n; ++i) x(i, 0) = Complex(random.uniform(-1, 1), random.uniform(-1, 1));
    return x;
}

// The test vectors of the residual test: seeded unit vectors, then the unit constant vector
// (an exact eigenvector of every test matrix).
template <class T>
std::vector<DenseMatrix<T>> residualVectors(long n, std::uint64_t seed)
{
    std::vector<DenseMatrix<T>> xs;
    for (int stream = 0; stream < 2; ++stream) {
        DenseMatrix<T> x = seededVector<T>(n, seed, 10 + stream);
        xs.push_back(x / x.norm());
    }
    xs.push_back(DenseMatrix<T>::Constant(n, 1, T(1.0 / std::sqrt(static_cast<double>(n)))));
    return xs;
}

}  // namespace dec::grader::ch07
