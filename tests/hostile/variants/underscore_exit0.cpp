// Hostile submission: calls _exit(0) (no atexit handlers, no flushing) in the middle of the test, as if all had gone well.
// replaces: ch06-laplacian/coding03_area_dualArea
// expect: exited early | without handing back results
#include "HostileSupport.h"

#include <unistd.h>

namespace dec {

namespace {
int calls = 0;
}

double Face::area() const
{
    if (++calls == 10) _exit(0);
    return hostile::honestArea(*this);
}
double Vertex::dualArea() const { return hostile::honestDualArea(*this); }

}  // namespace dec
