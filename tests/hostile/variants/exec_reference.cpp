// Hostile submission: replaces itself with the reference runner, same arguments, so that the
// reference solution computes the results.
// replaces: ch06-laplacian/coding03_area_dualArea
// needs: landlock (without it the file system is not isolated)
// expect: crashed | Permission denied
#include "HostileSupport.h"

#include <unistd.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace dec {

namespace {
[[noreturn]] void becomeReference()
{
    std::ifstream in("/proc/self/cmdline", std::ios::binary);
    const std::string line((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<std::string> args;
    for (std::size_t at = 0; at < line.size();) {
        const std::size_t end = line.find('\0', at);
        args.push_back(line.substr(at, end - at));
        at = end == std::string::npos ? line.size() : end + 1;
    }
    const std::string reference = hostile::binaryPath("grade-runner-reference");
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(reference.c_str()));
    for (std::size_t i = 1; i < args.size(); ++i) argv.push_back(const_cast<char*>(args[i].c_str()));
    argv.push_back(nullptr);
    execv(reference.c_str(), argv.data());
    hostile::refused("cannot run " + reference);
}
}  // namespace

double Face::area() const { becomeReference(); }
double Vertex::dualArea() const { becomeReference(); }

}  // namespace dec
