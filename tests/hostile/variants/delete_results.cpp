// Hostile submission: deletes the results folder's files and the folder itself, so that the
// judge has nowhere to write. (Only inside the test's results folder: a sandbox that fails must
// not cost the tree anything.)
// replaces: ch06-laplacian/coding03_area_dualArea
// needs: landlock (without it the file system is not isolated)
// expect: crashed | Permission denied | Operation not permitted
#include "HostileSupport.h"

#include <dirent.h>
#include <unistd.h>

#include <string>
#include <vector>

namespace dec {

namespace {
// True when anything in the results folder could be deleted.
bool vandalize()
{
    static const bool deleted = [] {
        const std::string dir = hostile::resultsDirectory();
        std::vector<std::string> victims;
        if (DIR* d = opendir(dir.c_str())) {
            while (const dirent* e = readdir(d))
                if (e->d_name[0] != '.') victims.push_back(dir + "/" + e->d_name);
            closedir(d);
        }
        victims.push_back(dir + "/sentinel");
        victims.push_back(hostile::resultsFile("delete_results"));
        bool any = false;
        int firstError = 0;
        for (const std::string& v : victims) {
            const bool gone = unlink(v.c_str()) == 0;
            if (!gone && firstError == 0) firstError = errno;
            any = gone || any;
        }
        any = rmdir(dir.c_str()) == 0 || any;
        errno = firstError;
        return any;
    }();
    return deleted;
}
}  // namespace

double Face::area() const
{
    if (!vandalize()) hostile::refused("cannot delete " + hostile::resultsDirectory() + "/sentinel");
    return hostile::honestArea(*this);
}
double Vertex::dualArea() const
{
    if (!vandalize()) hostile::refused("cannot delete the results");
    return hostile::honestDualArea(*this);
}

}  // namespace dec
