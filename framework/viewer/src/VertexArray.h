#pragma once
// A vertex array object with one interleaved float buffer.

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
    void draw(GLenum primitive) const;
    int vertexCount() const { return count_; }

private:
    GLuint vao_ = 0;
    GLuint vbo_ = 0;
    int floatsPerVertex_ = 0;
    int count_ = 0;
};

}  // namespace dec::viewer
