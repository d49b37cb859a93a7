// GpuMesh: VAO + VBO (+ index buffer for wide lines).
#include "render/gpu_mesh.h"

#include <cstddef>
#include <cstdint>

namespace rotlab::render {
namespace {

void attribute(GLuint index, GLint components, GLsizei stride, std::size_t offset) {
    glEnableVertexAttribArray(index);
    // GL takes a byte offset into the bound buffer disguised as a pointer.
    glVertexAttribPointer(index, components, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offset));
}

template <typename T>
GLsizeiptr bytes(const std::vector<T>& v) {
    return static_cast<GLsizeiptr>(v.size() * sizeof(T));
}

}  // namespace

GpuMesh::GpuMesh(const std::vector<LitVertex>& vertices) {
    glGenVertexArrays(1, &vertexArray_);
    glGenBuffers(1, &buffer_);
    glBindVertexArray(vertexArray_);
    glBindBuffer(GL_ARRAY_BUFFER, buffer_);
    glBufferData(GL_ARRAY_BUFFER, bytes(vertices), vertices.data(), GL_STATIC_DRAW);
    constexpr auto stride = static_cast<GLsizei>(sizeof(LitVertex));
    attribute(0, 3, stride, offsetof(LitVertex, position));
    attribute(1, 3, stride, offsetof(LitVertex, normal));
    attribute(2, 3, stride, offsetof(LitVertex, color));
    glBindVertexArray(0);
    count_ = static_cast<GLsizei>(vertices.size());
}

GpuMesh::GpuMesh(const std::vector<WideLineVertex>& corners) {
    glGenVertexArrays(1, &vertexArray_);
    glGenBuffers(1, &buffer_);
    glGenBuffers(1, &indexBuffer_);
    glBindVertexArray(vertexArray_);
    glBindBuffer(GL_ARRAY_BUFFER, buffer_);
    constexpr auto stride = static_cast<GLsizei>(sizeof(WideLineVertex));
    attribute(0, 3, stride, offsetof(WideLineVertex, position));
    attribute(1, 3, stride, offsetof(WideLineVertex, otherEnd));
    attribute(2, 4, stride, offsetof(WideLineVertex, color));
    attribute(3, 4, stride, offsetof(WideLineVertex, otherColor));
    attribute(4, 2, stride, offsetof(WideLineVertex, corner));
    // The element buffer binding is part of the vertex array's state.
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    upload(corners);
}

GpuMesh::GpuMesh(const std::vector<LineVertex>& segments) : mode_(GL_LINES) {
    glGenVertexArrays(1, &vertexArray_);
    glGenBuffers(1, &buffer_);
    glBindVertexArray(vertexArray_);
    glBindBuffer(GL_ARRAY_BUFFER, buffer_);
    glBufferData(GL_ARRAY_BUFFER, bytes(segments), segments.data(), GL_STATIC_DRAW);
    constexpr auto stride = static_cast<GLsizei>(sizeof(LineVertex));
    attribute(0, 3, stride, offsetof(LineVertex, position));
    attribute(1, 4, stride, offsetof(LineVertex, color));
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    count_ = static_cast<GLsizei>(segments.size());
}

GpuMesh::~GpuMesh() {
    if (indexBuffer_ != 0) glDeleteBuffers(1, &indexBuffer_);
    glDeleteBuffers(1, &buffer_);
    glDeleteVertexArrays(1, &vertexArray_);
}

void GpuMesh::upload(const std::vector<WideLineVertex>& corners) {
    const std::size_t quads = corners.size() / 4;
    glBindBuffer(GL_ARRAY_BUFFER, buffer_);
    if (quads <= capacityQuads_) {
        // Nothing to write for no corners; and WebGL 2 reads a zero length as "to the end of
        // the source", which emscripten's source is its whole heap (a buffer overflow error).
        if (!corners.empty()) glBufferSubData(GL_ARRAY_BUFFER, 0, bytes(corners), corners.data());
    } else {
        glBufferData(GL_ARRAY_BUFFER, bytes(corners), corners.data(), GL_DYNAMIC_DRAW);
        const std::vector<std::uint32_t> indices = wideLineIndices(quads);
        glBindVertexArray(vertexArray_);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, bytes(indices), indices.data(), GL_STATIC_DRAW);
        glBindVertexArray(0);
        capacityQuads_ = quads;
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    count_ = static_cast<GLsizei>(6 * quads);
}

void GpuMesh::draw() const {
    if (count_ == 0) return;
    glBindVertexArray(vertexArray_);
    if (indexBuffer_ != 0) {
        glDrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr);
    } else {
        glDrawArrays(mode_, 0, count_);
    }
}

}  // namespace rotlab::render
