#include <dec/ConformalParameterization.h>
#include <dec/NotImplemented.h>

namespace dec {

// Coding 12 (notes §7.5). Flatten the mesh: build the energy (buildEnergy, Coding 8), take its
// smallest nontrivial eigenvector z with smallestEig (Coding 9) started from
// startingVector(mesh().nVertices()), and store it in the texture coordinates:
// mesh().texcoord[v] = (Re z_v, Im z_v) for every vertex v. Set mesh().hasTexcoords = true.
// (Leave the scale alone: `dec flatten` and the viewer call normalizeTexcoords afterwards.)
void ConformalParameterization::update()
{
    // TODO(Coding 12)
    throw NotImplemented("Coding 12: ConformalParameterization::update");
}

}  // namespace dec
