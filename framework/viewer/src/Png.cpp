#include <dec/viewer/Png.h>

#ifdef DEC_VIEWER_HAVE_ZLIB
#include <zlib.h>
#endif

#include <array>
#include <cstdlib>
#include <fstream>
#include <iterator>

namespace dec::viewer {
namespace {

const std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

void appendBigEndian(std::vector<std::uint8_t>& out, std::uint32_t value)
{
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(value >> shift));
}

std::uint32_t readBigEndian(const std::uint8_t* p)
{
    return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | std::uint32_t(p[3]);
}

void appendChunk(std::vector<std::uint8_t>& out, const char type[4], const std::vector<std::uint8_t>& data)
{
    appendBigEndian(out, static_cast<std::uint32_t>(data.size()));
    const std::size_t start = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data.begin(), data.end());
    appendBigEndian(out, crc32(out.data() + start, out.size() - start));
}

std::uint8_t paeth(int a, int b, int c)
{
    const int p = a + b - c;
    const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    if (pa <= pb && pa <= pc) return static_cast<std::uint8_t>(a);
    return static_cast<std::uint8_t>(pb <= pc ? b : c);
}

// Filter type t applied to byte i of a row, given the previous row (`up`, zeros for the first).
std::uint8_t predictor(int type, const std::uint8_t* row, const std::uint8_t* up, std::size_t i, std::size_t bpp)
{
    const int left = i >= bpp ? row[i - bpp] : 0;
    const int above = up[i];
    const int corner = i >= bpp ? up[i - bpp] : 0;
    switch (type) {
    case 1: return static_cast<std::uint8_t>(left);
    case 2: return static_cast<std::uint8_t>(above);
    case 3: return static_cast<std::uint8_t>((left + above) / 2);
    case 4: return paeth(left, above, corner);
    default: return 0;
    }
}

// Each row is prefixed by the filter that makes its bytes smallest in absolute value (the usual
// heuristic); that is what lets deflate shrink screenshots.
std::vector<std::uint8_t> filterRows(const Image& image)
{
    const std::size_t stride = static_cast<std::size_t>(image.width) * 3;
    std::vector<std::uint8_t> out;
    out.reserve((stride + 1) * static_cast<std::size_t>(image.height));
    const std::vector<std::uint8_t> zeros(stride, 0);
    std::vector<std::uint8_t> candidate(stride), best(stride);
    for (int y = 0; y < image.height; ++y) {
        const std::uint8_t* row = image.rgb.data() + stride * static_cast<std::size_t>(y);
        const std::uint8_t* up = y > 0 ? row - stride : zeros.data();
        long bestCost = -1;
        int bestType = 0;
        for (int type = 0; type <= 4; ++type) {
            long cost = 0;
            for (std::size_t i = 0; i < stride; ++i) {
                candidate[i] = static_cast<std::uint8_t>(row[i] - predictor(type, row, up, i, 3));
                cost += std::abs(static_cast<int>(static_cast<std::int8_t>(candidate[i])));
            }
            if (bestCost < 0 || cost < bestCost) bestCost = cost, bestType = type, best.swap(candidate);
        }
        out.push_back(static_cast<std::uint8_t>(bestType));
        out.insert(out.end(), best.begin(), best.end());
    }
    return out;
}

// A zlib stream made of stored (uncompressed) deflate blocks of at most 65535 bytes.
std::vector<std::uint8_t> storedZlib(const std::vector<std::uint8_t>& data)
{
    std::vector<std::uint8_t> out = {0x78, 0x01};
    std::size_t offset = 0;
    do {
        const std::size_t n = std::min<std::size_t>(65535, data.size() - offset);
        out.push_back(offset + n == data.size() ? 1 : 0);  // BFINAL, BTYPE = 00
        out.push_back(static_cast<std::uint8_t>(n & 0xFF));
        out.push_back(static_cast<std::uint8_t>(n >> 8));
        out.push_back(static_cast<std::uint8_t>(~n & 0xFF));
        out.push_back(static_cast<std::uint8_t>((~n >> 8) & 0xFF));
        out.insert(out.end(), data.begin() + static_cast<long>(offset), data.begin() + static_cast<long>(offset + n));
        offset += n;
    } while (offset < data.size());
    appendBigEndian(out, adler32(data.data(), data.size()));
    return out;
}

std::vector<std::uint8_t> zlibStream(const std::vector<std::uint8_t>& data, bool compress)
{
#ifdef DEC_VIEWER_HAVE_ZLIB
    if (compress) {
        uLongf size = compressBound(static_cast<uLong>(data.size()));
        std::vector<std::uint8_t> out(size);
        if (compress2(out.data(), &size, data.data(), static_cast<uLong>(data.size()), 6) == Z_OK) {
            out.resize(size);
            return out;
        }
    }
#else
    (void)compress;
#endif
    return storedZlib(data);
}

// Inflates a zlib stream of known decompressed size.
std::vector<std::uint8_t> inflateZlib(const std::vector<std::uint8_t>& stream, std::size_t expected, const std::string& name)
{
    if (stream.size() < 6 || (stream[0] & 0x0F) != 8) throw PngError(name + ": image data is not a zlib stream");
    std::vector<std::uint8_t> out;
    out.reserve(expected);
    // Stored blocks are read directly, so files from this writer decode even without zlib.
    std::size_t p = 2;
    bool allStored = true;
    while (true) {
        if (p + 5 > stream.size()) { allStored = false; break; }
        const std::uint8_t header = stream[p];
        if ((header & 0x06) != 0) { allStored = false; break; }
        const std::size_t len = stream[p + 1] | (stream[p + 2] << 8);
        const std::size_t nlen = stream[p + 3] | (stream[p + 4] << 8);
        if ((len ^ 0xFFFF) != nlen || p + 5 + len > stream.size()) { allStored = false; break; }
        out.insert(out.end(), stream.begin() + static_cast<long>(p + 5), stream.begin() + static_cast<long>(p + 5 + len));
        p += 5 + len;
        if (header & 1) break;
    }
    if (allStored) {
        if (p + 4 > stream.size() || readBigEndian(stream.data() + p) != adler32(out.data(), out.size()))
            throw PngError(name + ": image data fails its Adler-32 check");
        return out;
    }
#ifdef DEC_VIEWER_HAVE_ZLIB
    out.assign(expected, 0);
    uLongf size = static_cast<uLongf>(expected);
    if (uncompress(out.data(), &size, stream.data(), static_cast<uLong>(stream.size())) != Z_OK || size != expected)
        throw PngError(name + ": image data does not inflate to the size its header gives");
    return out;
#else
    throw PngError(name + ": compressed PNG data needs zlib, which this build does not have");
#endif
}

}  // namespace

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc)
{
    static const std::array<std::uint32_t, 256> table = [] {
        std::array<std::uint32_t, 256> t{};
        for (std::uint32_t n = 0; n < 256; ++n) {
            std::uint32_t c = n;
            for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            t[n] = c;
        }
        return t;
    }();
    std::uint32_t c = crc ^ 0xFFFFFFFFu;
    for (std::size_t i = 0; i < size; ++i) c = table[(c ^ data[i]) & 0xFF] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
}

std::uint32_t adler32(const std::uint8_t* data, std::size_t size, std::uint32_t adler)
{
    std::uint32_t a = adler & 0xFFFF, b = adler >> 16;
    for (std::size_t i = 0; i < size; ++i) {
        a = (a + data[i]) % 65521;
        b = (b + a) % 65521;
    }
    return (b << 16) | a;
}

bool pngCompressionAvailable()
{
#ifdef DEC_VIEWER_HAVE_ZLIB
    return true;
#else
    return false;
#endif
}

std::vector<std::uint8_t> encodePNG(const Image& image, bool compress)
{
    if (image.width <= 0 || image.height <= 0 || image.rgb.size() != std::size_t(image.width) * std::size_t(image.height) * 3)
        throw PngError("cannot encode an empty or inconsistent image as PNG");
    std::vector<std::uint8_t> out(kSignature, kSignature + 8);
    std::vector<std::uint8_t> header;
    appendBigEndian(header, static_cast<std::uint32_t>(image.width));
    appendBigEndian(header, static_cast<std::uint32_t>(image.height));
    header.insert(header.end(), {8, 2, 0, 0, 0});  // 8 bits, RGB, deflate, adaptive filters, no interlace
    appendChunk(out, "IHDR", header);
    appendChunk(out, "IDAT", zlibStream(filterRows(image), compress));
    appendChunk(out, "IEND", {});
    return out;
}

void writePNG(const Image& image, const std::string& path)
{
    const std::vector<std::uint8_t> bytes = encodePNG(image);
    std::ofstream file(path, std::ios::binary);
    if (!file) throw PngError(path + ": cannot open for writing");
    file.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!file) throw PngError(path + ": write failed");
}

Image decodePNG(const std::vector<std::uint8_t>& bytes, const std::string& name)
{
    if (bytes.size() < 8 || !std::equal(kSignature, kSignature + 8, bytes.begin())) throw PngError(name + ": not a PNG file");
    std::size_t p = 8;
    int width = 0, height = 0, channels = 0;
    std::vector<std::uint8_t> idat;
    bool ended = false;
    while (!ended) {
        if (p + 12 > bytes.size()) throw PngError(name + ": truncated PNG (no IEND chunk)");
        const std::size_t length = readBigEndian(&bytes[p]);
        if (p + 12 + length > bytes.size()) throw PngError(name + ": truncated PNG chunk");
        const std::string type(bytes.begin() + static_cast<long>(p + 4), bytes.begin() + static_cast<long>(p + 8));
        const std::uint8_t* data = &bytes[p + 8];
        if (readBigEndian(data + length) != crc32(&bytes[p + 4], length + 4)) throw PngError(name + ": chunk " + type + " fails its CRC check");
        if (type == "IHDR") {
            if (length != 13) throw PngError(name + ": bad IHDR chunk");
            width = static_cast<int>(readBigEndian(data));
            height = static_cast<int>(readBigEndian(data + 4));
            if (data[8] != 8 || (data[9] != 2 && data[9] != 6) || data[12] != 0)
                throw PngError(name + ": only 8-bit, non-interlaced RGB or RGBA PNG files are supported");
            channels = data[9] == 2 ? 3 : 4;
        } else if (type == "IDAT") {
            idat.insert(idat.end(), data, data + length);
        } else if (type == "IEND") {
            ended = true;
        }
        p += 12 + length;
    }
    if (width <= 0 || height <= 0 || channels == 0) throw PngError(name + ": missing or empty IHDR chunk");
    const std::size_t stride = static_cast<std::size_t>(width) * static_cast<std::size_t>(channels);
    const std::vector<std::uint8_t> raw = inflateZlib(idat, (stride + 1) * static_cast<std::size_t>(height), name);
    if (raw.size() != (stride + 1) * static_cast<std::size_t>(height)) throw PngError(name + ": image data has the wrong size");

    std::vector<std::uint8_t> rows(stride * static_cast<std::size_t>(height));
    const std::vector<std::uint8_t> zeros(stride, 0);
    for (int y = 0; y < height; ++y) {
        const std::uint8_t type = raw[static_cast<std::size_t>(y) * (stride + 1)];
        if (type > 4) throw PngError(name + ": unknown filter type on row " + std::to_string(y));
        const std::uint8_t* in = &raw[static_cast<std::size_t>(y) * (stride + 1) + 1];
        std::uint8_t* row = &rows[static_cast<std::size_t>(y) * stride];
        const std::uint8_t* up = y > 0 ? row - stride : zeros.data();
        for (std::size_t i = 0; i < stride; ++i)
            row[i] = static_cast<std::uint8_t>(in[i] + predictor(type, row, up, i, static_cast<std::size_t>(channels)));
    }
    Image image(width, height);
    for (std::size_t i = 0, n = std::size_t(width) * std::size_t(height); i < n; ++i)
        for (int c = 0; c < 3; ++c) image.rgb[3 * i + std::size_t(c)] = rows[std::size_t(channels) * i + std::size_t(c)];
    return image;
}

Image readPNG(const std::string& path)
{
    std::ifstream file(path, std::ios::binary);
    if (!file) throw PngError(path + ": cannot open");
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    return decodePNG(bytes, path);
}

}  // namespace dec::viewer
