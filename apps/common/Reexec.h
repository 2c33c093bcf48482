#pragma once
// Handing a run over to a sibling program: `PROGRAM --reference ...` re-executes
// `PROGRAM-reference` from the same directory with the same arguments.

#include <string>

namespace dec::cli {

// The directory holding the running executable ("." when it cannot be found).
std::string executableDirectory();

// Replaces this process by <executableDirectory()>/<program>-reference with argv[1..] unchanged.
// Returns only on failure, after printing why; the result is then the exit status (2).
int handOverToReference(const std::string& program, int argc, char** argv);

}  // namespace dec::cli
