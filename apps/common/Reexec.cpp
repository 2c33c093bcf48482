#include "Reexec.h"

#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <iostream>
#include <vector>

namespace dec::cli {

std::string executableDirectory()
{
    char buffer[PATH_MAX];
    const ssize_t n = readlink("/proc/self/exe", buffer, sizeof buffer - 1);
    if (n <= 0) return ".";
    const std::string path(buffer, static_cast<std::size_t>(n));
    return path.substr(0, path.rfind('/'));
}

int handOverToReference(const std::string& program, int argc, char** argv)
{
    const std::string target = executableDirectory() + "/" + program + "-reference";
    if (access(target.c_str(), X_OK) != 0) {
        std::cerr << program << ": --reference needs the reference build (" << program
                  << "-reference), which this tree does not have: solutions/ is not part of a student release\n";
        return 2;
    }
    std::vector<char*> args(argv, argv + argc);
    args[0] = const_cast<char*>(target.c_str());
    args.push_back(nullptr);
    execv(target.c_str(), args.data());
    std::cerr << program << ": cannot start " << target << ": " << std::strerror(errno) << '\n';
    return 2;
}

}  // namespace dec::cli
