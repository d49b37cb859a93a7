// GpuMesh: VAO + VBO.
#include "render/gpu_mesh.h"

#include <cstddef>

namespace rotlab::render {
namespace {

void attribute(GLuint index, GLint components, GLsizei stride, std::size_t offset) {
    glEnableVertexAttribArray(index);
    // GL takes a byte offset into the bound buffer disguised as a pointer.
    glVertexAttribPointer(index, components, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offset));
}

}  // namespace

GpuMesh::GpuMesh(const std::vector<LitVertex>& vertices) {
    glGenVertexArrays(1, &vertexArray_);
    glGenBuffers(1, &buffer_);
    glBindVertexArray(vertexArray_);
    glBindBuffer(GL_ARRAY_BUFFER, buffer_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(LitVertex)),
                 vertices.data(), GL_STATIC_DRAW);
    constexpr auto stride = static_cast<GLsizei>(sizeof(LitVertex));
    attribute(0, 3, stride, offsetof(LitVertex, position));
    attribute(1, 3, stride, offsetof(LitVertex, normal));
    attribute(2, 3, stride, offsetof(LitVertex, color));
    glBindVertexArray(0);
    count_ = static_cast<GLsizei>(vertices.size());
}

GpuMesh::GpuMesh(const std::vector<LineVertex>& vertices) {
    glGenVertexArrays(1, &vertexArray_);
    glGenBuffers(1, &buffer_);
    glBindVertexArray(vertexArray_);
    glBindBuffer(GL_ARRAY_BUFFER, buffer_);
    constexpr auto stride = static_cast<GLsizei>(sizeof(LineVertex));
    attribute(0, 3, stride, offsetof(LineVertex, position));
    attribute(1, 4, stride, offsetof(LineVertex, color));
    glBindVertexArray(0);
    upload(vertices);
}

GpuMesh::~GpuMesh() {
    glDeleteBuffers(1, &buffer_);
    glDeleteVertexArrays(1, &vertexArray_);
}

void GpuMesh::upload(const std::vector<LineVertex>& vertices) {
    glBindBuffer(GL_ARRAY_BUFFER, buffer_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(LineVertex)),
                 vertices.data(), GL_DYNAMIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    count_ = static_cast<GLsizei>(vertices.size());
}

void GpuMesh::draw(GLenum primitive) const {
    if (count_ == 0) return;
    glBindVertexArray(vertexArray_);
    glDrawArrays(primitive, 0, count_);
}

}  // namespace rotlab::render
