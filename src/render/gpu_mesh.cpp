// GpuMesh: VAO + VBO (+ index buffer for wide lines).
#include "render/gpu_mesh.h"

#include <cstddef>
#include <cstdint>
#include <initializer_list>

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

struct Attribute {
    GLuint index;
    GLint components;    // floats
    std::size_t offset;  // bytes into the vertex
};

// A new vertex array over one new buffer holding `vertices` (static, unindexed), with these
// float attributes; nothing left bound.
template <typename Vertex>
void fillStaticVertexArray(GLuint& vertexArray, GLuint& buffer, const std::vector<Vertex>& vertices,
                           std::initializer_list<Attribute> attributes) {
    glGenVertexArrays(1, &vertexArray);
    glGenBuffers(1, &buffer);
    glBindVertexArray(vertexArray);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, bytes(vertices), vertices.data(), GL_STATIC_DRAW);
    for (const Attribute& a : attributes) {
        attribute(a.index, a.components, static_cast<GLsizei>(sizeof(Vertex)), a.offset);
    }
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

}  // namespace

GpuMesh::GpuMesh(const std::vector<LitVertex>& vertices) {
    fillStaticVertexArray(vertexArray_, buffer_, vertices,
                          {{0, 3, offsetof(LitVertex, position)},
                           {1, 3, offsetof(LitVertex, normal)},
                           {2, 3, offsetof(LitVertex, color)}});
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
    fillStaticVertexArray(vertexArray_, buffer_, segments,
                          {{0, 3, offsetof(LineVertex, position)}, {1, 4, offsetof(LineVertex, color)}});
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
