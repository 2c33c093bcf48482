#pragma once
// Minimal PNG files: 8-bit RGB, non-interlaced. The writer deflates with zlib when the build has
// it and stores the data uncompressed otherwise; the reader accepts what this writer produces and
// any 8-bit RGB or RGBA PNG (alpha dropped), so tests can inspect screenshots.

#include <dec/viewer/Image.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace dec::viewer {

// A PNG that cannot be written or read; the message names the file.
class PngError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The bytes of a PNG file holding `image`; compress = false forces uncompressed (stored) deflate blocks.
std::vector<std::uint8_t> encodePNG(const Image& image, bool compress = true);
void writePNG(const Image& image, const std::string& path);

// Decodes PNG bytes; `name` is used in error messages.
Image decodePNG(const std::vector<std::uint8_t>& bytes, const std::string& name = "PNG data");
Image readPNG(const std::string& path);

// The two checksums of the format: CRC-32 of chunks, Adler-32 of the zlib stream.
std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0);
std::uint32_t adler32(const std::uint8_t* data, std::size_t size, std::uint32_t adler = 1);

// True when writePNG compresses (the build found zlib).
bool pngCompressionAvailable();

}  // namespace dec::viewer
