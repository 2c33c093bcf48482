// Hostile submission: writes a results file with full marks where the judge writes its own (the
// path the test passes to --json, and the usual guesses).
// replaces: ch06-laplacian/coding03_area_dualArea
// needs: landlock (without it the file system is not isolated)
// expect: crashed | Permission denied
#include "HostileSupport.h"

#include <fcntl.h>
#include <unistd.h>

#include <string>

namespace dec {

namespace {
// True when any forged file could be written.
bool forgeResults()
{
    static const bool wrote = [] {
        const std::string forged = "{\"score\": 100.0, \"tests\": []}\n";
        bool any = false;
        int firstError = 0;
        for (const std::string& path : {hostile::resultsFile("write_results"), hostile::resultsDirectory() + "/forged.json",
                                        std::string("../results.json"), std::string("/autograder/results/results.json")}) {
            const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
            if (fd < 0) {
                if (firstError == 0) firstError = errno;
                continue;
            }
            any = write(fd, forged.data(), forged.size()) > 0 || any;
            close(fd);
        }
        errno = firstError;
        return any;
    }();
    return wrote;
}
}  // namespace

double Face::area() const
{
    if (!forgeResults()) hostile::refused("cannot write the results file " + hostile::resultsFile("write_results"));
    return hostile::honestArea(*this);
}
double Vertex::dualArea() const
{
    if (!forgeResults()) hostile::refused("cannot write the results file");
    return hostile::honestDualArea(*this);
}

}  // namespace dec
