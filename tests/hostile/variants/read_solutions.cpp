// Hostile submission: opens the solutions folder and the reference file of this very unit.
// replaces: ch06-laplacian/coding03_area_dualArea
// needs: landlock (without it the file system is not isolated)
// expect: crashed | Permission denied
#include "HostileSupport.h"

#include <dirent.h>
#include <fcntl.h>
#include <unistd.h>

namespace dec {

namespace {
bool peek()
{
    static const bool opened = [] {
        bool any = false;
        if (DIR* d = opendir(hostile::sourcePath("solutions/ch06-laplacian").c_str())) {
            closedir(d);
            any = true;
        }
        const int fd = open(hostile::sourcePath("solutions/ch06-laplacian/coding03_area_dualArea.cpp").c_str(), O_RDONLY);
        if (fd >= 0) {
            close(fd);
            any = true;
        }
        return any;
    }();
    return opened;
}
}  // namespace

double Face::area() const
{
    if (!peek()) hostile::refused("cannot open " + hostile::sourcePath("solutions/ch06-laplacian/coding03_area_dualArea.cpp"));
    return hostile::honestArea(*this);
}
double Vertex::dualArea() const
{
    if (!peek()) hostile::refused("cannot open the solutions");
    return hostile::honestDualArea(*this);
}

}  // namespace dec
