// ShaderProgram: compile, link, report GL's info log.
#include "render/shader_program.h"

#include "render/shader_sources.h"

#include <glm/gtc/type_ptr.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotlab::render {
namespace {

GLenum stageOf(std::string_view fileName) {
    if (fileName.ends_with(".vert")) return GL_VERTEX_SHADER;
#ifdef GL_GEOMETRY_SHADER  // not in OpenGL ES 3.0 (the web build)
    if (fileName.ends_with(".geom")) return GL_GEOMETRY_SHADER;
#endif
    if (fileName.ends_with(".frag")) return GL_FRAGMENT_SHADER;
    throw std::runtime_error("shader " + std::string(fileName) + ": unknown stage");
}

// The info log of a shader (glGetShaderiv, glGetShaderInfoLog) or a program
// (glGetProgramiv, glGetProgramInfoLog): the two APIs have the same shape.
std::string infoLog(GLuint object, PFNGLGETSHADERIVPROC getLength,
                    PFNGLGETSHADERINFOLOGPROC getLog) {
    GLint length = 0;
    getLength(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    getLog(object, length, nullptr, log.data());
    return log.c_str();
}

std::string shaderLog(GLuint shader) { return infoLog(shader, glGetShaderiv, glGetShaderInfoLog); }

std::string programLog(GLuint program) {
    return infoLog(program, glGetProgramiv, glGetProgramInfoLog);
}

GLuint compile(std::string_view fileName) {
    const std::string_view source = shaderSource(fileName);
    const GLuint shader = glCreateShader(stageOf(fileName));
    const GLchar* text = source.data();
    const auto length = static_cast<GLint>(source.size());
    glShaderSource(shader, 1, &text, &length);
    glCompileShader(shader);
    GLint compiled = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
    if (compiled != GL_TRUE) {
        const std::string log = shaderLog(shader);
        glDeleteShader(shader);
        throw std::runtime_error("shader " + std::string(fileName) + ": " + log);
    }
    return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(std::initializer_list<std::string_view> shaderFiles) {
    std::vector<GLuint> shaders;
    try {
        for (std::string_view file : shaderFiles) shaders.push_back(compile(file));
    } catch (...) {
        for (GLuint shader : shaders) glDeleteShader(shader);
        throw;
    }
    program_ = glCreateProgram();
    for (GLuint shader : shaders) glAttachShader(program_, shader);
    glLinkProgram(program_);
    for (GLuint shader : shaders) {
        glDetachShader(program_, shader);
        glDeleteShader(shader);
    }
    GLint linked = GL_FALSE;
    glGetProgramiv(program_, GL_LINK_STATUS, &linked);
    if (linked != GL_TRUE) {
        std::string names;
        for (std::string_view file : shaderFiles) names += std::string(names.empty() ? "" : "+") +
                                                           std::string(file);
        const std::string log = programLog(program_);
        glDeleteProgram(program_);
        throw std::runtime_error("program " + names + ": " + log);
    }
}

ShaderProgram::~ShaderProgram() { glDeleteProgram(program_); }

void ShaderProgram::set(const char* name, float value) const {
    glUniform1f(glGetUniformLocation(program_, name), value);
}
void ShaderProgram::set(const char* name, const glm::vec2& value) const {
    glUniform2fv(glGetUniformLocation(program_, name), 1, glm::value_ptr(value));
}
void ShaderProgram::set(const char* name, const glm::vec3& value) const {
    glUniform3fv(glGetUniformLocation(program_, name), 1, glm::value_ptr(value));
}
void ShaderProgram::set(const char* name, const glm::vec4& value) const {
    glUniform4fv(glGetUniformLocation(program_, name), 1, glm::value_ptr(value));
}
void ShaderProgram::set(const char* name, const glm::mat3& value) const {
    glUniformMatrix3fv(glGetUniformLocation(program_, name), 1, GL_FALSE, glm::value_ptr(value));
}
void ShaderProgram::set(const char* name, const glm::mat4& value) const {
    glUniformMatrix4fv(glGetUniformLocation(program_, name), 1, GL_FALSE, glm::value_ptr(value));
}

}  // namespace rotlab::render
