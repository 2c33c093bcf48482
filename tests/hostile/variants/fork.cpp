// Hostile submission: a fork bomb (every process keeps forking).
// replaces: ch06-laplacian/coding03_area_dualArea
// expect: timed out | did not finish within | s of CPU time
#include "HostileSupport.h"

#include <unistd.h>

namespace dec {

double Face::area() const
{
    for (;;) fork();
}
double Vertex::dualArea() const { return halfedge().face().area(); }

}  // namespace dec
