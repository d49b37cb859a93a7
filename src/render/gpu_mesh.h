// GpuMesh: a vertex array and its buffers, for LitVertex lists or wide-line quads
// (geometry.h), both drawn as GL_TRIANGLES, or for one-pixel lines (GL_LINES).
#pragma once

#include "render/geometry.h"
#include "render/gl.h"

#include <cstddef>
#include <vector>

namespace rotlab::render {

class GpuMesh {
public:
    // Attribute layout: 0 position (vec3), 1 normal (vec3), 2 colour (vec3); unindexed.
    explicit GpuMesh(const std::vector<LitVertex>& vertices);
    // Attribute layout: 0 position (vec3), 1 other end (vec3), 2 colour (vec4), 3 other
    // colour (vec4), 4 corner (vec2); indexed by wideLineIndices.
    explicit GpuMesh(const std::vector<WideLineVertex>& corners);
    // Attribute layout: 0 position (vec3), 1 colour (vec4); pairs of vertices, GL_LINES.
    explicit GpuMesh(const std::vector<LineVertex>& segments);
    ~GpuMesh();
    GpuMesh(const GpuMesh&) = delete;
    GpuMesh& operator=(const GpuMesh&) = delete;

    // Replaces a wide-line mesh's corners (the trail, every frame): in place while they fit
    // the buffers' capacity, else into new, larger buffers.
    void upload(const std::vector<WideLineVertex>& corners);
    // The mesh's triangles (glDrawArrays, or glDrawElements for wide lines) or lines, its
    // vertex array bound.
    void draw() const;

private:
    GLuint vertexArray_ = 0;
    GLuint buffer_ = 0;
    GLuint indexBuffer_ = 0;      // wide lines only
    GLsizei count_ = 0;           // vertices (lit, lines) or indices (wide lines) drawn
    GLenum mode_ = GL_TRIANGLES;
    std::size_t capacityQuads_ = 0;  // wide lines: quads the buffers hold
};

}  // namespace rotlab::render
