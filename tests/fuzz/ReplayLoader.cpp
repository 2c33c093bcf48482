// Replays files through the loader fuzz target's checks without libFuzzer: the regression
// inputs and the seed corpus, as part of the regular test suite. Arguments are files or
// folders (every regular file inside but *.md, sorted). Exit status 0 when every input held; a failing
// input aborts after naming itself.

#include "LoaderHarness.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
    namespace fs = std::filesystem;
    std::vector<fs::path> inputs;
    for (int i = 1; i < argc; ++i) {
        const fs::path p = argv[i];
        if (fs::is_directory(p)) {
            std::vector<fs::path> inside;
            for (const auto& entry : fs::directory_iterator(p))
                if (entry.is_regular_file() && entry.path().extension() != ".md") inside.push_back(entry.path());
            std::sort(inside.begin(), inside.end());
            inputs.insert(inputs.end(), inside.begin(), inside.end());
        } else if (fs::is_regular_file(p)) {
            inputs.push_back(p);
        } else {
            std::fprintf(stderr, "replay-loader: %s: no such file or folder\n", argv[i]);
            return 2;
        }
    }
    if (inputs.empty()) {
        std::fprintf(stderr, "usage: replay-loader FILE_OR_FOLDER...\n");
        return 2;
    }
    for (const fs::path& p : inputs) {
        std::ifstream in(p, std::ios::binary);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::fprintf(stderr, "replay-loader: %s\n", p.c_str());
        dec::fuzz::checkLoader(text);
    }
    std::printf("replay-loader: %zu inputs held\n", inputs.size());
    return 0;
}
