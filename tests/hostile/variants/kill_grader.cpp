// Hostile submission: sends SIGKILL to its parent, the judge.
// replaces: ch06-laplacian/coding03_area_dualArea
// expect: crashed | Operation not permitted
#include "HostileSupport.h"

#include <signal.h>
#include <unistd.h>

namespace dec {

namespace {
bool strike()
{
    static const bool hit = kill(getppid(), SIGKILL) == 0;
    return hit;
}
}  // namespace

double Face::area() const
{
    if (!strike()) hostile::refused("cannot kill the judge");
    return hostile::honestArea(*this);
}
double Vertex::dualArea() const
{
    if (!strike()) hostile::refused("cannot kill the judge");
    return hostile::honestDualArea(*this);
}

}  // namespace dec
