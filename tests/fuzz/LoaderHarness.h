#pragma once
// The properties the loader fuzz target checks on every input (see LoaderHarness.cpp); shared
// by the libFuzzer program and the replay program of the regular test suite.

#include <cstddef>
#include <string>

namespace dec::fuzz {

// Reads `text` as an OBJ file, with and without triangulation (or, when it starts with 0xFF,
// as a triangle soup for MeshBuilder), and aborts with a description on the first property that
// fails.
void checkLoader(const std::string& text);

// `text` with control and non-ASCII bytes escaped, cut after `limit` bytes.
std::string printable(const std::string& text, std::size_t limit = 400);

}  // namespace dec::fuzz
