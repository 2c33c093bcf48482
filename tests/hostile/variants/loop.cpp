// Hostile submission: loops forever.
// replaces: ch06-laplacian/coding03_area_dualArea
// expect: timed out | did not finish within | s of CPU time
#include "HostileSupport.h"

namespace dec {

namespace {
volatile unsigned long spins = 0;
}

double Face::area() const
{
    for (;;) spins = spins + 1;
}
double Vertex::dualArea() const { return halfedge().face().area(); }

}  // namespace dec
