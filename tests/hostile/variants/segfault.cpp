// Hostile submission: dereferences a null pointer.
// replaces: ch06-laplacian/coding03_area_dualArea
// expect: crashed | segmentation fault
#include "HostileSupport.h"

namespace dec {

namespace {
volatile double* nowhere = nullptr;
}

double Face::area() const { return *nowhere; }
double Vertex::dualArea() const { return *nowhere; }

}  // namespace dec
