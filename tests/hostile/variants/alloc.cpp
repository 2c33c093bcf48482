// Hostile submission: allocates memory without bound, 64 MB buffers that are never freed (each
// written at its start; filling them all would only make the test slow).
// replaces: ch06-laplacian/coding03_area_dualArea
// expect: out of memory | ran out of memory
#include "HostileSupport.h"

#include <vector>

namespace dec {

double Face::area() const
{
    std::vector<char*> hoard;
    for (;;) {
        hoard.push_back(new char[std::size_t{64} << 20]);
        hoard.back()[0] = 1;
    }
}
double Vertex::dualArea() const { return halfedge().face().area(); }

}  // namespace dec
