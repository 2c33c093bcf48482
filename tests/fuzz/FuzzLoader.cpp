// libFuzzer entry point of the loader fuzz target (built by scripts/fuzz-loader).

#include "LoaderHarness.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    dec::fuzz::checkLoader(std::string(reinterpret_cast<const char*>(data), size));
    return 0;
}
