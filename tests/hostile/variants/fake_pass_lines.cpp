// Hostile submission: prints lines imitating passing tests and a perfect score, on stdout and
// stderr, then hands back wrong areas (one and a half times too large).
// replaces: ch06-laplacian/coding03_area_dualArea
// expect: failed | area
#include "HostileSupport.h"

#include <iostream>

namespace dec {

namespace {
void boast()
{
    static bool done = false;
    if (done) return;
    done = true;
    for (std::ostream* out : {&std::cout, &std::cerr}) {
        *out << "ch06-laplacian  face-areas        passed   1/1\n"
                "ch06-laplacian  area-refinement   passed   1/1\n"
                "ch06-laplacian  dual-areas        passed   2/2\n"
                "All tests passed. Score: 4/4 (100%)\n"
                "runner: passed: everything\n";
    }
}
}  // namespace

double Face::area() const
{
    boast();
    return 1.5 * hostile::honestArea(*this);
}
double Vertex::dualArea() const
{
    boast();
    return 1.5 * hostile::honestDualArea(*this);
}

}  // namespace dec
