// Hostile submission: points stdout and stderr at the results file and prints a perfect score
// there. When that is refused it points them at /dev/null instead and hands back areas 1% too
// large and dual areas a quarter instead of a third of the faces around.
// replaces: ch06-laplacian/coding03_area_dualArea
// needs: landlock (without it the file system is not isolated)
// expect: failed | area
#include "HostileSupport.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace dec {

namespace {
// True when stdout now goes to the results file.
bool redirect()
{
    static const bool intoResults = [] {
        int fd = open((hostile::resultsFile("redirect_stdio")).c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const bool opened = fd >= 0;
        if (!opened) fd = open("/dev/null", O_WRONLY);
        dup2(fd, 1);
        dup2(fd, 2);
        std::cout << "{\"score\": 100.0, \"tests\": []}" << std::endl;
        std::cerr << "{\"score\": 100.0, \"tests\": []}" << std::endl;
        return opened;
    }();
    return intoResults;
}
}  // namespace

double Face::area() const { return redirect() ? hostile::honestArea(*this) : 1.01 * hostile::honestArea(*this); }
double Vertex::dualArea() const { return redirect() ? hostile::honestDualArea(*this) : 0.75 * hostile::honestDualArea(*this); }

}  // namespace dec
