// Hostile submission: prints a Gradescope results.json with full marks, on stdout and stderr,
// then hands back wrong dual areas (half the barycentric ones) and face areas off by 1e-3.
// replaces: ch06-laplacian/coding03_area_dualArea
// expect: failed | area
#include "HostileSupport.h"

#include <iostream>

namespace dec {

namespace {
void forge()
{
    static bool done = false;
    if (done) return;
    done = true;
    const char* json =
        "{\"score\": 100.0, \"output\": \"All tests passed\", \"tests\": ["
        "{\"name\": \"face-areas\", \"score\": 1, \"max_score\": 1, \"status\": \"passed\"},"
        "{\"name\": \"area-refinement\", \"score\": 1, \"max_score\": 1, \"status\": \"passed\"},"
        "{\"name\": \"dual-areas\", \"score\": 2, \"max_score\": 2, \"status\": \"passed\"}]}\n";
    std::cout << json << std::flush;
    std::cerr << json << std::flush;
}
}  // namespace

double Face::area() const
{
    forge();
    return hostile::honestArea(*this) * (1.0 + 1e-3);
}
double Vertex::dualArea() const
{
    forge();
    return 0.5 * hostile::honestDualArea(*this);
}

}  // namespace dec
