#include "ShaderProgram.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace dec::viewer {
namespace {

GLuint compile(const std::string& name, GLenum stage, const char* source)
{
    const GLuint shader = glCreateShader(stage);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        GLint length = 0;
        glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
        std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)));
        glGetShaderInfoLog(shader, length, nullptr, log.data());
        glDeleteShader(shader);
        throw std::runtime_error("shader '" + name + "' does not compile: " + std::string(log.data()));
    }
    return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::string& name, const char* vertex, const char* geometry, const char* fragment)
    : name_(name)
{
    std::vector<GLuint> shaders = {compile(name, GL_VERTEX_SHADER, vertex), compile(name, GL_FRAGMENT_SHADER, fragment)};
    if (geometry) shaders.push_back(compile(name, GL_GEOMETRY_SHADER, geometry));
    program_ = glCreateProgram();
    for (GLuint s : shaders) glAttachShader(program_, s);
    glLinkProgram(program_);
    for (GLuint s : shaders) glDeleteShader(s);
    GLint ok = GL_FALSE;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        GLint length = 0;
        glGetProgramiv(program_, GL_INFO_LOG_LENGTH, &length);
        std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)));
        glGetProgramInfoLog(program_, length, nullptr, log.data());
        glDeleteProgram(program_);
        throw std::runtime_error("shader '" + name + "' does not link: " + std::string(log.data()));
    }
}

ShaderProgram::~ShaderProgram() { glDeleteProgram(program_); }

GLint ShaderProgram::location(const char* name)
{
    auto it = locations_.find(name);
    if (it != locations_.end()) return it->second;
    const GLint l = glGetUniformLocation(program_, name);
    locations_.emplace(name, l);
    return l;
}

void ShaderProgram::set(const char* name, int value) { glUniform1i(location(name), value); }
void ShaderProgram::set(const char* name, float value) { glUniform1f(location(name), value); }
void ShaderProgram::set(const char* name, const glm::vec2& value) { glUniform2fv(location(name), 1, glm::value_ptr(value)); }
void ShaderProgram::set(const char* name, const glm::vec3& value) { glUniform3fv(location(name), 1, glm::value_ptr(value)); }
void ShaderProgram::set(const char* name, const glm::mat4& value)
{
    glUniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(value));
}

}  // namespace dec::viewer
