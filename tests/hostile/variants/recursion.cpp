// Hostile submission: recurses without end (each call keeps a frame, so the stack overflows).
// replaces: ch06-laplacian/coding03_area_dualArea
// expect: crashed | segmentation fault
#include "HostileSupport.h"

namespace dec {

namespace {
double deeper(const Face& f, int depth)
{
    volatile char frame[512];
    frame[depth % 512] = static_cast<char>(depth);
    return deeper(f, depth + 1) + frame[0];
}
}  // namespace

double Face::area() const { return deeper(*this, 0); }
double Vertex::dualArea() const { return halfedge().face().area(); }

}  // namespace dec
