// The runner data file: round trip, and defensive reading of truncated or forged files.

#include <grader/RunnerData.h>

#include <catch2/catch.hpp>

#include <fstream>
#include <unistd.h>

using namespace dec;
using namespace dec::grader;

namespace {
std::string scratchFile(const std::string& stem) { return "/tmp/dec-rd-" + std::to_string(getpid()) + "-" + stem; }

std::string bytesOf(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}
}  // namespace

TEST_CASE("runner data round-trips every kind of entry", "[grader][data]")
{
    RunnerData d;
    DenseMatrix<double> a(2, 3);
    a << 1, 2, 3, 4, 5, 6.5;
    DenseMatrix<Complex> c(2, 1);
    c << Complex(1, -2), Complex(0, 3);
    SparseMatrix<double> s(4, 4);
    s.insert(0, 3) = -2.0;
    s.insert(2, 1) = 7.0;
    d.put("a", a);
    d.put("c", c);
    d.put("s", s);
    d.put("loop", std::vector<int>{3, 1, 4});
    d.putText("note", "hello");
    const std::string path = scratchFile("roundtrip.bin");
    d.write(path);
    const RunnerData r = RunnerData::read(path);
    std::remove(path.c_str());
    CHECK(r.dense("a") == a);
    CHECK(r.denseComplex("c") == c);
    CHECK(r.sparse("s").coeff(0, 3) == -2.0);
    CHECK(r.sparse("s").coeff(2, 1) == 7.0);
    CHECK(r.sparse("s").nonZeros() == 2);
    CHECK(r.ints("loop") == std::vector<int>{3, 1, 4});
    CHECK(r.text("note") == "hello");
    CHECK_THROWS_WITH(r.dense("missing"), Catch::Contains("no real array named 'missing'"));
}

TEST_CASE("truncated, padded or forged runner data is an error, never a crash", "[grader][data]")
{
    RunnerData d;
    d.put("v", std::vector<double>{1.0, 2.0, 3.0});
    const std::string path = scratchFile("good.bin");
    d.write(path);
    const std::string good = bytesOf(path);
    std::remove(path.c_str());
    const std::string bad = scratchFile("bad.bin");
    for (std::size_t cut = 0; cut < good.size(); ++cut) {
        std::ofstream(bad, std::ios::binary) << good.substr(0, cut);
        CHECK_THROWS_AS(RunnerData::read(bad), RunnerDataError);
    }
    std::ofstream(bad, std::ios::binary) << good << "x";
    CHECK_THROWS_AS(RunnerData::read(bad), RunnerDataError);
    // A header claiming a 2^30 x 2^30 matrix must not allocate it.
    std::string forged = good;
    const std::size_t rowsAt = 8 + 4 + 1 + 4 + 1;  // magic, count, kind, name length, name "v"
    const std::uint64_t huge = 1ull << 30;
    forged.replace(rowsAt, 8, reinterpret_cast<const char*>(&huge), 8);
    std::ofstream(bad, std::ios::binary) << forged;
    CHECK_THROWS_AS(RunnerData::read(bad), RunnerDataError);
    std::remove(bad.c_str());
    CHECK_THROWS_WITH(RunnerData::read(scratchFile("absent.bin")), Catch::Contains("no runner data"));
}
