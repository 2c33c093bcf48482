#pragma once
// Element-keyed containers: one value per vertex, edge, face or halfedge, indexed by handle.
// Chapters keep their results (densities, potentials, 1-forms, directions ...) in these
// instead of adding members to the shared element classes.

#include <dec/Elements.h>

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace dec {

template <class Element, class T>
class MeshData {
public:
    MeshData() = default;
    explicit MeshData(std::size_t size, const T& initial = T()) : values_(size, initial) {}

    T& operator[](Element e) { return values_[static_cast<std::size_t>(e.index())]; }
    const T& operator[](Element e) const { return values_[static_cast<std::size_t>(e.index())]; }
    T& operator[](std::size_t i) { return values_[i]; }
    const T& operator[](std::size_t i) const { return values_[i]; }

    std::size_t size() const { return values_.size(); }
    void fill(const T& value) { values_.assign(values_.size(), value); }
    std::vector<T>& raw() { return values_; }
    const std::vector<T>& raw() const { return values_; }

    auto begin() { return values_.begin(); }
    auto end() { return values_.end(); }
    auto begin() const { return values_.begin(); }
    auto end() const { return values_.end(); }

private:
    std::vector<T> values_;
};

template <class T> using VertexData = MeshData<Vertex, T>;
template <class T> using EdgeData = MeshData<Edge, T>;
template <class T> using FaceData = MeshData<Face, T>;
template <class T> using HalfEdgeData = MeshData<HalfEdge, T>;

// Copies scalar element data into a column vector, entry i for element i, and back.
template <class Element, class T>
Eigen::Matrix<T, Eigen::Dynamic, 1> toVector(const MeshData<Element, T>& data)
{
    Eigen::Matrix<T, Eigen::Dynamic, 1> x(static_cast<Eigen::Index>(data.size()));
    for (std::size_t i = 0; i < data.size(); ++i) x[static_cast<Eigen::Index>(i)] = data[i];
    return x;
}

template <class Element, class T, class Derived>
void fromVector(const Eigen::MatrixBase<Derived>& x, MeshData<Element, T>& data)
{
    for (std::size_t i = 0; i < data.size(); ++i) data[i] = x(static_cast<Eigen::Index>(i));
}

}  // namespace dec
