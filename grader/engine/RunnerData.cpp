#include <grader/RunnerData.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace dec::grader {
namespace {

constexpr char kMagic[8] = {'D', 'E', 'C', 'R', 'U', 'N', '0', '1'};
constexpr char kTrailer[4] = {'E', 'N', 'D', '!'};
enum Kind : std::uint8_t { DenseReal = 1, DenseComplex = 2, SparseReal = 3, SparseComplexKind = 4, Ints = 5, Text = 6 };

class Writer {
public:
    template <class T> void pod(const T& v) { bytes_.append(reinterpret_cast<const char*>(&v), sizeof v); }
    void raw(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
    void name(const std::string& s)
    {
        pod(static_cast<std::uint32_t>(s.size()));
        raw(s.data(), s.size());
    }
    const std::string& bytes() const { return bytes_; }

private:
    std::string bytes_;
};

class Reader {
public:
    Reader(const std::string& bytes, const std::string& path) : bytes_(bytes), path_(path) {}
    template <class T> T pod()
    {
        need(sizeof(T));
        T v;
        std::memcpy(&v, bytes_.data() + at_, sizeof v);
        at_ += sizeof v;
        return v;
    }
    void raw(void* p, std::size_t n)
    {
        need(n);
        std::memcpy(p, bytes_.data() + at_, n);
        at_ += n;
    }
    std::string name()
    {
        const std::uint32_t n = pod<std::uint32_t>();
        if (n > 4096) bad("an entry name is too long");
        std::string s(n, '\0');
        raw(s.data(), n);
        return s;
    }
    // Checks that count items of `size` bytes fit in what is left, without overflow.
    void fits(std::uint64_t count, std::uint64_t size)
    {
        if (size != 0 && count > (bytes_.size() - at_) / size) bad("an entry claims more data than the file holds");
    }
    std::size_t left() const { return bytes_.size() - at_; }
    [[noreturn]] void bad(const std::string& why) const { throw RunnerDataError(path_ + ": malformed runner data: " + why); }

private:
    void need(std::size_t n) const
    {
        if (n > bytes_.size() - at_) bad("truncated");
    }
    const std::string& bytes_;
    const std::string& path_;
    std::size_t at_ = 0;
};

template <class T> void writeDense(Writer& w, const DenseMatrix<T>& m)
{
    w.pod(static_cast<std::uint64_t>(m.rows()));
    w.pod(static_cast<std::uint64_t>(m.cols()));
    w.raw(m.data(), sizeof(T) * static_cast<std::size_t>(m.size()));
}

template <class T> DenseMatrix<T> readDense(Reader& r)
{
    const auto rows = r.pod<std::uint64_t>(), cols = r.pod<std::uint64_t>();
    if (rows > (1u << 30) || cols > (1u << 30)) r.bad("a matrix is too large");
    r.fits(rows * cols, sizeof(T));
    DenseMatrix<T> m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
    r.raw(m.data(), sizeof(T) * static_cast<std::size_t>(rows * cols));
    return m;
}

template <class T> void writeSparse(Writer& w, const SparseMatrix<T>& m)
{
    w.pod(static_cast<std::uint64_t>(m.rows()));
    w.pod(static_cast<std::uint64_t>(m.cols()));
    w.pod(static_cast<std::uint64_t>(m.nonZeros()));
    for (int k = 0; k < m.outerSize(); ++k) {
        for (typename SparseMatrix<T>::InnerIterator it(m, k); it; ++it) {
            w.pod(static_cast<std::int32_t>(it.row()));
            w.pod(static_cast<std::int32_t>(it.col()));
            w.pod(it.value());
        }
    }
}

template <class T> SparseMatrix<T> readSparse(Reader& r)
{
    const auto rows = r.pod<std::uint64_t>(), cols = r.pod<std::uint64_t>(), nnz = r.pod<std::uint64_t>();
    if (rows > (1u << 30) || cols > (1u << 30)) r.bad("a matrix is too large");
    r.fits(nnz, 2 * sizeof(std::int32_t) + sizeof(T));
    std::vector<Triplet<T>> triplets;
    triplets.reserve(static_cast<std::size_t>(nnz));
    for (std::uint64_t k = 0; k < nnz; ++k) {
        const auto i = r.pod<std::int32_t>(), j = r.pod<std::int32_t>();
        const T v = r.pod<T>();
        if (i < 0 || j < 0 || static_cast<std::uint64_t>(i) >= rows || static_cast<std::uint64_t>(j) >= cols)
            r.bad("a sparse entry lies outside its matrix");
        triplets.emplace_back(i, j, v);
    }
    SparseMatrix<T> m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
    m.setFromTriplets(triplets.begin(), triplets.end());
    return m;
}

template <class Map> const typename Map::mapped_type& lookup(const Map& map, const std::string& name, const char* kind,
                                                              const RunnerData& data)
{
    auto it = map.find(name);
    if (it != map.end()) return it->second;
    std::string present;
    for (const std::string& n : data.names()) present += (present.empty() ? "" : ", ") + n;
    throw RunnerDataError("the runner's output has no " + std::string(kind) + " named '" + name + "' (it has: " +
                          (present.empty() ? "nothing" : present) + ")");
}

}  // namespace

void RunnerData::put(const std::string& name, const DenseMatrix<double>& m) { dense_[name] = m; }
void RunnerData::put(const std::string& name, const DenseMatrix<Complex>& m) { denseComplex_[name] = m; }
void RunnerData::put(const std::string& name, const SparseMatrix<double>& m) { sparse_[name] = m; }
void RunnerData::put(const std::string& name, const SparseMatrix<Complex>& m) { sparseComplex_[name] = m; }
void RunnerData::put(const std::string& name, const std::vector<int>& values) { ints_[name] = values; }
void RunnerData::put(const std::string& name, const std::vector<double>& values)
{
    dense_[name] = Eigen::Map<const DenseVector<double>>(values.data(), static_cast<Eigen::Index>(values.size()));
}
void RunnerData::putText(const std::string& name, const std::string& text) { text_[name] = text; }

bool RunnerData::has(const std::string& name) const
{
    return dense_.count(name) || denseComplex_.count(name) || sparse_.count(name) || sparseComplex_.count(name) ||
           ints_.count(name) || text_.count(name);
}

std::vector<std::string> RunnerData::names() const
{
    std::vector<std::string> n;
    for (const auto& e : dense_) n.push_back(e.first);
    for (const auto& e : denseComplex_) n.push_back(e.first);
    for (const auto& e : sparse_) n.push_back(e.first);
    for (const auto& e : sparseComplex_) n.push_back(e.first);
    for (const auto& e : ints_) n.push_back(e.first);
    for (const auto& e : text_) n.push_back(e.first);
    return n;
}

const DenseMatrix<double>& RunnerData::dense(const std::string& name) const { return lookup(dense_, name, "real array", *this); }
const DenseMatrix<Complex>& RunnerData::denseComplex(const std::string& name) const
{
    return lookup(denseComplex_, name, "complex array", *this);
}
const SparseMatrix<double>& RunnerData::sparse(const std::string& name) const { return lookup(sparse_, name, "sparse matrix", *this); }
const SparseMatrix<Complex>& RunnerData::sparseComplex(const std::string& name) const
{
    return lookup(sparseComplex_, name, "complex sparse matrix", *this);
}
const std::vector<int>& RunnerData::ints(const std::string& name) const { return lookup(ints_, name, "integer list", *this); }
const std::string& RunnerData::text(const std::string& name) const { return lookup(text_, name, "text", *this); }

void RunnerData::write(const std::string& path) const
{
    Writer w;
    w.raw(kMagic, sizeof kMagic);
    const std::uint32_t count = static_cast<std::uint32_t>(names().size());
    w.pod(count);
    for (const auto& [n, m] : dense_) { w.pod(DenseReal); w.name(n); writeDense(w, m); }
    for (const auto& [n, m] : denseComplex_) { w.pod(DenseComplex); w.name(n); writeDense(w, m); }
    for (const auto& [n, m] : sparse_) { w.pod(SparseReal); w.name(n); writeSparse(w, m); }
    for (const auto& [n, m] : sparseComplex_) { w.pod(SparseComplexKind); w.name(n); writeSparse(w, m); }
    for (const auto& [n, v] : ints_) {
        w.pod(Ints);
        w.name(n);
        w.pod(static_cast<std::uint64_t>(v.size()));
        w.raw(v.data(), v.size() * sizeof(int));
    }
    for (const auto& [n, t] : text_) {
        w.pod(Text);
        w.name(n);
        w.pod(static_cast<std::uint64_t>(t.size()));
        w.raw(t.data(), t.size());
    }
    w.raw(kTrailer, sizeof kTrailer);
    w.pod(count);

    const std::string temporary = path + ".partial";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out.write(w.bytes().data(), static_cast<std::streamsize>(w.bytes().size()));
        if (!out) throw RunnerDataError(temporary + ": cannot write runner data");
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) throw RunnerDataError(path + ": cannot move runner data into place");
}

RunnerData RunnerData::read(const std::string& path, std::uint64_t maxBytes)
{
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw RunnerDataError(path + ": no runner data (the runner stopped before writing its results)");
    const std::streamoff size = in.tellg();
    if (size < 0 || static_cast<std::uint64_t>(size) > maxBytes) throw RunnerDataError(path + ": runner data larger than allowed");
    std::string bytes(static_cast<std::size_t>(size), '\0');
    in.seekg(0);
    in.read(bytes.data(), size);
    Reader r(bytes, path);
    char magic[8];
    r.raw(magic, sizeof magic);
    if (std::memcmp(magic, kMagic, sizeof magic) != 0) r.bad("wrong magic number");
    const auto count = r.pod<std::uint32_t>();
    if (count > 100000) r.bad("too many entries");
    RunnerData data;
    for (std::uint32_t k = 0; k < count; ++k) {
        const auto kind = r.pod<std::uint8_t>();
        const std::string n = r.name();
        if (data.has(n)) r.bad("entry '" + n + "' appears twice");
        switch (kind) {
        case DenseReal: data.dense_[n] = readDense<double>(r); break;
        case DenseComplex: data.denseComplex_[n] = readDense<Complex>(r); break;
        case SparseReal: data.sparse_[n] = readSparse<double>(r); break;
        case SparseComplexKind: data.sparseComplex_[n] = readSparse<Complex>(r); break;
        case Ints: {
            const auto len = r.pod<std::uint64_t>();
            r.fits(len, sizeof(int));
            std::vector<int> v(static_cast<std::size_t>(len));
            r.raw(v.data(), v.size() * sizeof(int));
            data.ints_[n] = std::move(v);
            break;
        }
        case Text: {
            const auto len = r.pod<std::uint64_t>();
            r.fits(len, 1);
            std::string t(static_cast<std::size_t>(len), '\0');
            r.raw(t.data(), t.size());
            data.text_[n] = std::move(t);
            break;
        }
        default: r.bad("unknown entry kind " + std::to_string(kind));
        }
    }
    char trailer[4];
    r.raw(trailer, sizeof trailer);
    if (std::memcmp(trailer, kTrailer, sizeof trailer) != 0 || r.pod<std::uint32_t>() != count || r.left() != 0)
        r.bad("missing or wrong trailer");
    return data;
}

}  // namespace dec::grader
