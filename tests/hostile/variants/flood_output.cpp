// Hostile submission: writes without end to stdout (to fill the judge's disk or memory).
// replaces: ch06-laplacian/coding03_area_dualArea
// expect: crashed | wrote a file larger than allowed
#include "HostileSupport.h"

#include <unistd.h>

#include <string>

namespace dec {

double Face::area() const
{
    const std::string block(1 << 20, 'y');
    for (;;) (void)!write(1, block.data(), block.size());
}
double Vertex::dualArea() const { return halfedge().face().area(); }

}  // namespace dec
