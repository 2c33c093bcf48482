#pragma once
// Deterministic mesh generators: the same parameters give the same mesh, bit for bit, on every
// run. The shipped meshes/, the tests and the benchmarks are all made with these.

#include <dec/Mesh.h>

#include <string>
#include <vector>

namespace dec::generate {

// Geodesic sphere of radius 1: each icosahedron face split into frequency² triangles, vertices
// projected onto the sphere. F = 20·frequency², V = 10·frequency² + 2. Frequency 2^k gives the
// same connectivity as k rounds of 1-to-4 subdivision.
Mesh icosphere(int frequency);

// Torus around the z axis with tube centre radius R and tube radius r, on a nu × nv grid
// (nu around the axis, nv around the tube). V = nu·nv, F = 2·nu·nv, genus 1.
// Unstaggered, each grid cell is an isosceles trapezoid: its diagonal's opposite angles sum to π
// and ⋆1 vanishes there. `staggered` (nu even) shifts every other ring by half a step around the
// tube, so no cell is cyclic and every ⋆1 weight is nonzero.
Mesh torus(double R, double r, int nu, int nv, bool staggered = false);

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

// Closed orientable surface of genus g ≥ 0, a rounded slab with g tunnels in a row: the boundary
// of (2g+1) × 3 × 1 unit cubes less the g cubes at (2i+1, 1), each square cut into four
// triangles at its centre, then `resolution` rounds of Loop subdivision, vertices moved to the
// limit surface (so every level samples the same smooth surface). Centred at the origin.
// F = (72g + 56)·4^resolution, E = 3F/2, V = F/2 + 2 − 2g.
Mesh genusSurface(int genus, int resolution);

// Flat region in z = 0 with `holes` round holes (holes + 1 boundary loops), n = resolution.
// 0 holes: disk(2n). 1 hole: annulus of radii e^(−π/4) and 1, 8n points per circle, n log-polar
// layers. k ≥ 2 holes: a row of k unit squares centred at the origin, sides of 2n segments, a
// hole of radius e^(−π/4)/2 in each, ringed by n layers of 8n cells. F = 16kn² for k ≥ 1,
// V = 8kn² + 8kn − (k−1)(2n+1) for k ≥ 2.
Mesh diskWithHoles(int holes, int resolution);

// Rectangle [0, width] × [0, height] in z = 0 cut into nx × ny cells, each split along the
// same diagonal: V = (nx+1)(ny+1), F = 2·nx·ny. Unequal cell sides give skinny triangles.
Mesh planarGrid(int nx, int ny, double width, double height);

// ---- generators by name: what `dec generate` and meshes/manifest.json use ----------------

// One parameter of a named generator, given as `--name value`.
struct GeneratorParameter {
    std::string name;     // without dashes, e.g. "frequency"
    bool whole;           // only whole numbers allowed
    double fallback;      // value when not given
    double minimum;       // smallest allowed value (excluded when openMinimum)
    double maximum;       // largest allowed value
    bool openMinimum;     // minimum itself not allowed (e.g. lengths > 0)
    std::string help;     // one line
};

// A named generator, e.g. "icosphere" with parameter "frequency".
struct GeneratorKind {
    std::string name;
    std::string summary;  // one line
    std::vector<GeneratorParameter> parameters;
};

// Every named generator, in a fixed order.
const std::vector<GeneratorKind>& generatorKinds();

// Builds the mesh described by words such as {"torus", "--R", "2", "--nu", "48"}: a kind, then
// "--name value" or "--name=value" for some of its parameters (the rest take their fallbacks).
// Throws std::invalid_argument with a one-line message on an unknown kind or parameter, a
// repeated or missing value, a value that is not a number, not whole, or out of range.
Mesh fromWords(const std::vector<std::string>& words);

}  // namespace dec::generate
