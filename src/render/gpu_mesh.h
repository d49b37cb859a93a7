// GpuMesh: a vertex array and its buffer, for LitVertex or LineVertex lists (geometry.h).
#pragma once

#include "render/geometry.h"
#include "render/gl.h"

#include <vector>

namespace rotlab::render {

class GpuMesh {
public:
    // Attribute layout: 0 position (vec3), 1 normal (vec3), 2 colour (vec3).
    explicit GpuMesh(const std::vector<LitVertex>& vertices);
    // Attribute layout: 0 position (vec3), 1 colour (vec4).
    explicit GpuMesh(const std::vector<LineVertex>& vertices);
    ~GpuMesh();
    GpuMesh(const GpuMesh&) = delete;
    GpuMesh& operator=(const GpuMesh&) = delete;

    // Replaces a line mesh's vertices (the trail, every frame).
    void upload(const std::vector<LineVertex>& vertices);
    // glDrawArrays(primitive, 0, all vertices) with this mesh's vertex array bound.
    void draw(GLenum primitive) const;

private:
    GLuint vertexArray_ = 0;
    GLuint buffer_ = 0;
    GLsizei count_ = 0;
};

}  // namespace rotlab::render
