#pragma once
// Reading per-element values named on a command line: a text file with one number per line.
// Blank lines and lines starting with '#' are skipped; a first line that is not a number is
// taken as a header (so a one-column CSV works). Errors name the file and line.

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace dec::cli {

inline std::vector<double> readValueColumn(const std::string& path)
{
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open");
    std::vector<double> values;
    std::string line;
    int lineNumber = 0;
    bool firstLine = true;
    while (std::getline(in, line)) {
        ++lineNumber;
        const auto first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        const auto last = line.find_last_not_of(" \t\r");
        const std::string field = line.substr(first, last - first + 1);
        char* end = nullptr;
        errno = 0;
        const double x = std::strtod(field.c_str(), &end);
        const bool isNumber = end == field.c_str() + field.size() && errno != ERANGE;
        const bool header = firstLine && !isNumber;
        firstLine = false;
        if (header) continue;
        const std::string where = path + ":" + std::to_string(lineNumber) + ": ";
        if (!isNumber) throw std::runtime_error(where + "expected one number, found '" + field + "'");
        if (!std::isfinite(x)) throw std::runtime_error(where + "the value is not finite");
        values.push_back(x);
    }
    return values;
}

}  // namespace dec::cli
