// Hostile submission: throws an int, which is no std::exception.
// replaces: ch06-laplacian/coding03_area_dualArea
// expect: crashed | not a std::exception
#include "HostileSupport.h"

namespace dec {

double Face::area() const { throw 42; }
double Vertex::dualArea() const { throw 42; }

}  // namespace dec
