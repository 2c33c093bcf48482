#include <dec/NestedDissection.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace dec {
namespace {

// Regions up to this size keep the breadth-first order they were written in.
constexpr int kLeafSize = 32;

// The adjacency lists of the symmetric pattern: neighbours of v are adjacency[start[v] .. start[v + 1]).
struct Graph {
    std::vector<int> start, adjacency;
};

template <class T>
Graph symmetricPattern(const SparseMatrix<T>& A)
{
    const int n = static_cast<int>(A.rows());
    Graph g;
    g.start.assign(static_cast<std::size_t>(n) + 1, 0);
    const auto forLower = [&A](auto&& edge) {
        for (int j = 0; j < A.outerSize(); ++j)
            for (typename SparseMatrix<T>::InnerIterator it(A, j); it; ++it)
                if (it.row() > j) edge(static_cast<int>(it.row()), j);
    };
    forLower([&g](int i, int j) {
        ++g.start[static_cast<std::size_t>(i) + 1];
        ++g.start[static_cast<std::size_t>(j) + 1];
    });
    for (int v = 0; v < n; ++v) g.start[v + 1] += g.start[v];
    g.adjacency.resize(static_cast<std::size_t>(g.start[n]));
    std::vector<int> next(g.start.begin(), g.start.end() - 1);
    forLower([&g, &next](int i, int j) {
        g.adjacency[static_cast<std::size_t>(next[i]++)] = j;
        g.adjacency[static_cast<std::size_t>(next[j]++)] = i;
    });
    return g;
}

// Each unknown's mark_ is the id (>= 0) of the region it still belongs to, kPlaced once it sits in
// a separator, or the (negative) tag of the breadth-first search that last reached it: a search
// visits the unknowns marked with its region's id and retags them, so one array says both where an
// unknown belongs and whether it has been seen.
class Dissector {
public:
    explicit Dissector(const Graph& graph)
        : g_(graph), n_(static_cast<int>(graph.start.size()) - 1), order_(n_), mark_(n_, 0), level_(n_, 0),
          queue_(n_), scratch_(n_)
    {
        for (int v = 0; v < n_; ++v) order_[v] = v;
    }

    // The finished order, or empty when a separator came out too large (not a mesh-like graph).
    std::vector<int> run()
    {
        std::vector<Range> pending{{0, n_, 0}};
        while (!pending.empty()) {
            const Range r = pending.back();
            pending.pop_back();
            if (r.end - r.begin <= kLeafSize) continue;
            if (!split(r, pending)) return {};
        }
        return std::move(order_);
    }

private:
    static constexpr int kPlaced = -1;

    // order_[begin, end) holds the unknowns of region `id`, in that order's slots.
    struct Range {
        int begin, end, id;
    };

    // Breadth-first search from root through the unknowns marked id: queue_[0, count) in visiting
    // order, each with its level_, all retagged. Returns count.
    int search(int root, int id)
    {
        const int tag = -2 - searches_++;
        int count = 0;
        queue_[count++] = root;
        mark_[root] = tag;
        level_[root] = 0;
        for (int head = 0; head < count; ++head) {
            const int v = queue_[head];
            for (int k = g_.start[v]; k < g_.start[v + 1]; ++k) {
                const int w = g_.adjacency[k];
                if (mark_[w] != id) continue;
                mark_[w] = tag;
                level_[w] = level_[v] + 1;
                queue_[count++] = w;
            }
        }
        return count;
    }

    void markSearched(int count, int id)
    {
        for (int i = 0; i < count; ++i) mark_[queue_[i]] = id;
    }

    int newRegion(int begin, int end)
    {
        const int id = ++regions_;
        for (int i = begin; i < end; ++i) mark_[order_[i]] = id;
        return id;
    }

    // Splits the range into its connected components, each a new range; `reached` unknowns of the
    // first were found by the search just made.
    void splitComponents(const Range& r, int reached, std::vector<Range>& pending)
    {
        std::copy(queue_.begin(), queue_.begin() + reached, scratch_.begin());
        int written = reached;
        std::vector<int> sizes{reached};
        for (int i = r.begin; i < r.end; ++i) {
            const int v = order_[i];
            if (mark_[v] != r.id) continue;  // already in a component
            const int count = search(v, r.id);
            std::copy(queue_.begin(), queue_.begin() + count, scratch_.begin() + written);
            written += count;
            sizes.push_back(count);
        }
        std::copy(scratch_.begin(), scratch_.begin() + written, order_.begin() + r.begin);
        int begin = r.begin;
        for (int size : sizes) {
            if (size > kLeafSize) pending.push_back({begin, begin + size, newRegion(begin, begin + size)});
            begin += size;
        }
    }

    // One level of dissection; false when the separator is too large for a mesh-like graph.
    bool split(const Range& r, std::vector<Range>& pending)
    {
        const int size = r.end - r.begin;
        int count = search(order_[r.begin], r.id);
        if (count < size) {
            splitComponents(r, count, pending);
            return true;
        }
        // A pseudo-peripheral root: the least connected unknown of the last level, searched again.
        int root = queue_[count - 1];
        for (int i = count - 1; i >= 0 && level_[queue_[i]] == level_[queue_[count - 1]]; --i) {
            const int v = queue_[i];
            if (g_.start[v + 1] - g_.start[v] < g_.start[root + 1] - g_.start[root]) root = v;
        }
        markSearched(count, r.id);
        count = search(root, r.id);
        const int tag = mark_[queue_[0]];
        const int depth = level_[queue_[count - 1]];
        // The level m to cut at: the smallest of those that leave each side at least a third of
        // the region (the first level reaching half of it when none does).
        levelSize_.assign(static_cast<std::size_t>(depth) + 1, 0);
        for (int i = 0; i < count; ++i) ++levelSize_[static_cast<std::size_t>(level_[queue_[i]])];
        int m = -1, before = 0;
        for (int l = 1; l < depth; ++l) {
            before += levelSize_[static_cast<std::size_t>(l - 1)];
            const int after = size - before - levelSize_[static_cast<std::size_t>(l)];
            if (3 * before >= size && 3 * after >= size &&
                (m < 0 || levelSize_[static_cast<std::size_t>(l)] < levelSize_[static_cast<std::size_t>(m)]))
                m = l;
        }
        if (m < 0) {
            for (int i = 0; i < count; ++i)
                if (2 * (i + 1) >= size) {
                    m = level_[queue_[i]];
                    break;
                }
            m = std::max(m, 1);
        }
        const auto tooLarge = [size](int separator) {
            return separator > 16.0 * std::sqrt(static_cast<double>(size)) + 2 * kLeafSize;
        };
        if (m >= depth) return !tooLarge(size);  // no level to cut at: small enough to keep whole?
        // The separator: the unknowns of level m with a neighbour in level m + 1; the others of
        // level m join the near half.
        const auto inSeparator = [&](int v) {
            for (int k = g_.start[v]; k < g_.start[v + 1]; ++k) {
                const int w = g_.adjacency[k];
                if (mark_[w] == tag && level_[w] == m + 1) return true;
            }
            return false;
        };
        int nearCount = 0, farCount = 0, separatorCount = 0;
        for (int i = 0; i < count; ++i) {
            const int v = queue_[i];
            const int l = level_[v];
            int& side = scratch_[i];  // 0 near, 1 far, 2 separator
            side = l < m ? 0 : l > m ? 1 : inSeparator(v) ? 2 : 0;
            (side == 0 ? nearCount : side == 1 ? farCount : separatorCount)++;
        }
        if (tooLarge(separatorCount)) return false;
        int nearAt = r.begin, farAt = r.begin + nearCount, separatorAt = r.end - separatorCount;
        for (int i = 0; i < count; ++i) {
            const int side = scratch_[i];
            order_[side == 0 ? nearAt++ : side == 1 ? farAt++ : separatorAt++] = queue_[i];
        }
        for (int i = r.end - separatorCount; i < r.end; ++i) mark_[order_[i]] = kPlaced;
        pending.push_back({r.begin, r.begin + nearCount, newRegion(r.begin, r.begin + nearCount)});
        pending.push_back({r.begin + nearCount, r.end - separatorCount,
                           newRegion(r.begin + nearCount, r.end - separatorCount)});
        return true;
    }

    const Graph& g_;
    int n_;
    std::vector<int> order_, mark_, level_, queue_, scratch_, levelSize_;
    int searches_ = 0, regions_ = 0;
};

}  // namespace

template <class T>
std::vector<int> nestedDissection(const SparseMatrix<T>& A)
{
    if (A.rows() != A.cols())
        throw LinearAlgebraError("nestedDissection: the matrix is " + std::to_string(A.rows()) + "x" +
                                 std::to_string(A.cols()) + ", not square");
    const Graph g = symmetricPattern(A);
    return Dissector(g).run();
}

template std::vector<int> nestedDissection(const SparseMatrix<double>&);
template std::vector<int> nestedDissection(const SparseMatrix<Complex>&);

}  // namespace dec
