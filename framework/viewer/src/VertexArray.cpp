#include "VertexArray.h"

#include <cstdint>

namespace dec::viewer {

VertexArray::VertexArray(std::vector<int> attributeSizes)
{
    for (int s : attributeSizes) floatsPerVertex_ += s;
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glGenBuffers(2, indexBuffers_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    std::uintptr_t offset = 0;
    for (std::size_t i = 0; i < attributeSizes.size(); ++i) {
        glEnableVertexAttribArray(static_cast<GLuint>(i));
        glVertexAttribPointer(static_cast<GLuint>(i), attributeSizes[i], GL_FLOAT, GL_FALSE,
                              floatsPerVertex_ * static_cast<GLsizei>(sizeof(float)), reinterpret_cast<const void*>(offset));
        offset += static_cast<std::uintptr_t>(attributeSizes[i]) * sizeof(float);
    }
    glBindVertexArray(0);
}

VertexArray::~VertexArray()
{
    glDeleteBuffers(2, indexBuffers_);
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
}

void VertexArray::upload(const std::vector<float>& interleaved)
{
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)), interleaved.data(), GL_STATIC_DRAW);
    count_ = static_cast<int>(interleaved.size()) / floatsPerVertex_;
}

void VertexArray::uploadIndices(int list, const std::vector<unsigned>& indices)
{
    glBindVertexArray(vao_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffers_[list]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(unsigned)), indices.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    indexCounts_[list] = static_cast<int>(indices.size());
}

void VertexArray::draw(GLenum primitive) const
{
    if (count_ == 0) return;
    glBindVertexArray(vao_);
    glDrawArrays(primitive, 0, count_);
    glBindVertexArray(0);
}

void VertexArray::drawIndexed(int list, GLenum primitive) const
{
    if (count_ == 0 || indexCounts_[list] == 0) return;
    glBindVertexArray(vao_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffers_[list]);
    glDrawElements(primitive, indexCounts_[list], GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
}

}  // namespace dec::viewer
