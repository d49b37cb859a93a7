// ShaderProgram: one linked GL program built from embedded shaders/ files.
#pragma once

#include "render/gl.h"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <initializer_list>
#include <string_view>

namespace rotlab::render {

class ShaderProgram {
public:
    // Compiles the named shaders/ files (stage from the extension: .vert, .geom, .frag) and
    // links them. Throws std::runtime_error with the file name and GL's info log on failure.
    explicit ShaderProgram(std::initializer_list<std::string_view> shaderFiles);
    ~ShaderProgram();
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    void use() const { glUseProgram(program_); }
    // Uniform setters for the program in use (a name the linker removed is ignored by GL).
    void set(const char* name, float value) const;
    void set(const char* name, const glm::vec2& value) const;
    void set(const char* name, const glm::vec3& value) const;
    void set(const char* name, const glm::vec4& value) const;
    void set(const char* name, const glm::mat3& value) const;
    void set(const char* name, const glm::mat4& value) const;

private:
    GLuint program_ = 0;
};

}  // namespace rotlab::render
