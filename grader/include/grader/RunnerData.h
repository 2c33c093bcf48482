#pragma once
// The data a runner hands back to the judge: named matrices, vectors, integer lists and strings,
// in one binary file written when a task has finished. The judge reads it defensively (sizes
// are bounded and checked, a truncated or forged file is an error, never a crash): the file only
// says what the student's code computed, never whether it is right.

#include <dec/LinearAlgebra.h>

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace dec::grader {

// A file that is missing, truncated, malformed or lacks an expected entry.
class RunnerDataError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class RunnerData {
public:
    void put(const std::string& name, const DenseMatrix<double>& m);
    void put(const std::string& name, const DenseMatrix<Complex>& m);
    void put(const std::string& name, const SparseMatrix<double>& m);
    void put(const std::string& name, const SparseMatrix<Complex>& m);
    void put(const std::string& name, const std::vector<int>& values);
    void put(const std::string& name, const std::vector<double>& values);  // stored as a column
    void putText(const std::string& name, const std::string& text);

    bool has(const std::string& name) const;
    std::vector<std::string> names() const;

    // Accessors throw RunnerDataError naming the entry when it is missing or of another kind.
    const DenseMatrix<double>& dense(const std::string& name) const;
    const DenseMatrix<Complex>& denseComplex(const std::string& name) const;
    const SparseMatrix<double>& sparse(const std::string& name) const;
    const SparseMatrix<Complex>& sparseComplex(const std::string& name) const;
    const std::vector<int>& ints(const std::string& name) const;
    const std::string& text(const std::string& name) const;

    // Binary form. write() is atomic (temporary file, then rename).
    void write(const std::string& path) const;
    static RunnerData read(const std::string& path, std::uint64_t maxBytes = 1ull << 30);

private:
    std::map<std::string, DenseMatrix<double>> dense_;
    std::map<std::string, DenseMatrix<Complex>> denseComplex_;
    std::map<std::string, SparseMatrix<double>> sparse_;
    std::map<std::string, SparseMatrix<Complex>> sparseComplex_;
    std::map<std::string, std::vector<int>> ints_;
    std::map<std::string, std::string> text_;
};

}  // namespace dec::grader
