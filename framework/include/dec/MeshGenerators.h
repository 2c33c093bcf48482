#pragma once
// Deterministic mesh generators: the same parameters give the same mesh, bit for bit, on every
// run. The shipped meshes/, the tests and the benchmarks are all made with these.

#include <dec/Mesh.h>

namespace dec::generate {

// Geodesic sphere of radius 1: each icosahedron face split into frequency² triangles, vertices
// projected onto the sphere. F = 20·frequency², V = 10·frequency² + 2. Frequency 2^k gives the
// same connectivity as k rounds of 1-to-4 subdivision.
Mesh icosphere(int frequency);

// Torus around the z axis with tube centre radius R and tube radius r, on a nu × nv grid
// (nu around the axis, nv around the tube). V = nu·nv, F = 2·nu·nv, genus 1.
Mesh torus(double R, double r, int nu, int nv);

// Flat unit disk in the plane z = 0 made of `rings` concentric rings (ring k has 6k vertices).
// V = 1 + 3·rings·(rings+1), F = 6·rings², one boundary loop.
Mesh disk(int rings);

// The disk above mapped onto the upper unit hemisphere (polar angle = radius · π/2): boundary
// on the equator.
Mesh hemisphere(int rings);

// The disk lifted onto a curved, disk-like patch z = curvature · (x² − 2y²) / 2 (a saddle when
// curvature ≠ 0), for flattening.
Mesh curvedPatch(int rings, double curvature);

// An icosphere whose vertices are moved radially by a deterministic pseudo-random amount in
// [−amplitude, amplitude] (seeded by `seed`): a rough sphere for smoothing.
Mesh noisySphere(int frequency, double amplitude, unsigned seed);

}  // namespace dec::generate
