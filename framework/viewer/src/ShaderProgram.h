#pragma once
// A linked GLSL program with uniform setters. Compile and link errors throw std::runtime_error
// carrying the driver's log.

#include "GL.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <string>
#include <unordered_map>

namespace dec::viewer {

class ShaderProgram {
public:
    ShaderProgram(const std::string& name, const char* vertex, const char* geometry, const char* fragment);
    ~ShaderProgram();
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    void use() const { glUseProgram(program_); }
    void set(const char* name, int value);
    void set(const char* name, float value);
    void set(const char* name, const glm::vec2& value);
    void set(const char* name, const glm::vec3& value);
    void set(const char* name, const glm::mat4& value);

private:
    GLint location(const char* name);

    std::string name_;
    GLuint program_ = 0;
    std::unordered_map<std::string, GLint> locations_;
};

}  // namespace dec::viewer
