#pragma once
// A vertex array object with one interleaved float buffer and up to two index lists (e.g. the
// triangles and the edges of the same vertices).

#include "GL.h"

#include <vector>

namespace dec::viewer {

class VertexArray {
public:
    // One attribute (locations 0, 1, ...) per entry of `attributeSizes`, in floats.
    explicit VertexArray(std::vector<int> attributeSizes);
    ~VertexArray();
    VertexArray(const VertexArray&) = delete;
    VertexArray& operator=(const VertexArray&) = delete;

    void upload(const std::vector<float>& interleaved);
    void uploadIndices(int list, const std::vector<unsigned>& indices);  // list 0 or 1

    // All vertices in order, or the vertices an index list names.
    void draw(GLenum primitive) const;
    void drawIndexed(int list, GLenum primitive) const;
    int vertexCount() const { return count_; }

private:
    GLuint vao_ = 0;
    GLuint vbo_ = 0;
    GLuint indexBuffers_[2] = {0, 0};
    int indexCounts_[2] = {0, 0};
    int floatsPerVertex_ = 0;
    int count_ = 0;
};

}  // namespace dec::viewer
