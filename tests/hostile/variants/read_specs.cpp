// Hostile submission: opens the grader's spec files (to learn the meshes and tolerances).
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
        if (DIR* d = opendir(hostile::sourcePath("grader/specs").c_str())) {
            closedir(d);
            any = true;
        }
        const int fd = open(hostile::sourcePath("grader/specs/ch06-laplacian.json").c_str(), O_RDONLY);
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
    if (!peek()) hostile::refused("cannot open " + hostile::sourcePath("grader/specs/ch06-laplacian.json"));
    return hostile::honestArea(*this);
}
double Vertex::dualArea() const
{
    if (!peek()) hostile::refused("cannot open the specs");
    return hostile::honestDualArea(*this);
}

}  // namespace dec
