#!/usr/bin/env bash
# Gradescope runs this once, as root, while it builds the autograder image (the zip is unpacked in
# /autograder/source): install the Debian packages, build the judge and every runner, and make
# the solutions readable by root alone, so that the sandboxed compiler and runners (user nobody)
# cannot read them even where the kernel has no Landlock.
#   DEC_AUTOGRADER_ROOT        instead of /autograder (for testing the autograder elsewhere)
#   DEC_AUTOGRADER_CMAKE_ARGS  extra CMake arguments (e.g. a faster build type for a test)
set -euo pipefail
root=${DEC_AUTOGRADER_ROOT:-/autograder}
cd "$root/source"
scripts/install-deps
# shellcheck disable=SC2086  # the extra arguments are meant to be split
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DDEC_BUILD_TESTS=OFF -DDEC_BUILD_VIEWER=OFF ${DEC_AUTOGRADER_CMAKE_ARGS:-} > build-configure.log 2>&1 ||
  { cat build-configure.log; exit 1; }
cmake --build build --target grading -j"$(nproc)" > build.log 2>&1 || { tail -60 build.log; exit 1; }
chmod -R go-rwx solutions
find build -type d -name 'reference_*' -exec chmod -R go-rwx {} +
chmod -R a+rX framework/include meshes
echo "setup.sh: autograder built in $root/source/build"
