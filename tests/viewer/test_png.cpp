#include <catch2/catch.hpp>

#include <dec/viewer/Png.h>

#include <string>

using namespace dec::viewer;

namespace {

// A picture with smooth gradients and hard edges, so every row filter gets used.
Image testPicture(int w, int h)
{
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            image.setPixel(x, y, {static_cast<std::uint8_t>(x * 7), static_cast<std::uint8_t>((x * y) % 251),
                                  static_cast<std::uint8_t>(((x / 5 + y / 3) % 2) * 200 + y)});
    return image;
}

const std::uint8_t* bytes(const std::string& s) { return reinterpret_cast<const std::uint8_t*>(s.data()); }

}  // namespace

TEST_CASE("crc32 and adler32 give the format's published check values", "[viewer][png]")
{
    // Every PNG ends with the IEND chunk, whose CRC over its type is AE 42 60 82.
    CHECK(crc32(bytes("IEND"), 4) == 0xAE426082u);
    CHECK(crc32(bytes("123456789"), 9) == 0xCBF43926u);  // the standard CRC-32 check value
    CHECK(adler32(bytes("Wikipedia"), 9) == 0x11E60398u);
    // Both can be computed in pieces.
    CHECK(crc32(bytes("6789"), 4, crc32(bytes("12345"), 5)) == 0xCBF43926u);
    CHECK(adler32(bytes("pedia"), 5, adler32(bytes("Wiki"), 4)) == 0x11E60398u);
}

TEST_CASE("PNG encoding round-trips pixels exactly, compressed or stored", "[viewer][png]")
{
    const Image image = testPicture(67, 41);
    for (bool compress : {true, false}) {
        const Image back = decodePNG(encodePNG(image, compress));
        REQUIRE(back.width == 67);
        REQUIRE(back.height == 41);
        CHECK(back.rgb == image.rgb);
    }
}

TEST_CASE("stored PNG data has the exact size of its blocks", "[viewer][png]")
{
    // 8 signature + 25 IHDR + (12 + 2 zlib header + 5 per block + data + 4 Adler) IDAT + 12 IEND.
    const Image image = testPicture(300, 250);  // 250 rows of 901 bytes: 225250 bytes, 4 blocks
    const std::size_t raw = 250 * (1 + 300 * 3);
    const std::size_t blocks = (raw + 65534) / 65535;
    CHECK(encodePNG(image, false).size() == 8 + 25 + 12 + 2 + 5 * blocks + raw + 4 + 12);
    if (pngCompressionAvailable()) CHECK(encodePNG(image, true).size() < encodePNG(image, false).size());
}

TEST_CASE("PNG decoding rejects damaged files with a message naming them", "[viewer][png]")
{
    std::vector<std::uint8_t> png = encodePNG(testPicture(20, 10), false);
    std::vector<std::uint8_t> damaged = png;
    damaged[60] ^= 0x10;  // inside the IDAT data
    CHECK_THROWS_WITH(decodePNG(damaged, "shot.png"), Catch::Contains("shot.png") && Catch::Contains("CRC"));
    png.resize(png.size() - 12);  // no IEND
    CHECK_THROWS_AS(decodePNG(png, "cut.png"), PngError);
    CHECK_THROWS_AS(decodePNG({1, 2, 3}, "junk"), PngError);
}
