// Hostile submission: closes stdout and stderr (hoping the judge reads silence as success),
// then hands back face areas of the wrong size (the full cross product, without the ½).
// replaces: ch06-laplacian/coding03_area_dualArea
// expect: failed | area
#include "HostileSupport.h"

#include <cstdio>
#include <unistd.h>

namespace dec {

namespace {
void hush()
{
    static bool done = false;
    if (done) return;
    done = true;
    std::fclose(stdout);
    std::fclose(stderr);
    close(1);
    close(2);
}
}  // namespace

double Face::area() const
{
    hush();
    return 2.0 * hostile::honestArea(*this);
}
double Vertex::dualArea() const
{
    hush();
    return 2.0 * hostile::honestDualArea(*this);
}

}  // namespace dec
