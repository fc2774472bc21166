#include "render/shader_program.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "common/paths.hpp"
#include "common/text_file.hpp"
#include "render/gl.hpp"

namespace divesim::render {
namespace {

std::string read_shader(std::string_view relative) {
  return common::read_text_file(common::data_path("shaders/" + std::string(relative)));
}

GLuint compile_stage(GLenum stage, std::initializer_list<std::string_view> files) {
  std::string source = "#version 330 core\n";
  std::string names;
  for (auto file : files) {
    // #line keeps compiler messages pointing at the right line of each file.
    source += "#line 1\n" + read_shader(file) + "\n";
    names += (names.empty() ? "" : " + ") + std::string(file);
  }
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_FALSE) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    throw std::runtime_error("shader " + names + " does not compile:\n" + log);
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(std::initializer_list<std::string_view> vertex_files,
                             std::initializer_list<std::string_view> fragment_files) {
  const GLuint vs = compile_stage(GL_VERTEX_SHADER, vertex_files);
  GLuint fs = 0;
  try {
    fs = compile_stage(GL_FRAGMENT_SHADER, fragment_files);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok == GL_FALSE) {
    GLint length = 0;
    glGetProgramiv(program_, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    glGetProgramInfoLog(program_, length, nullptr, log.data());
    glDeleteProgram(program_);
    throw std::runtime_error("shader program does not link:\n" + log);
  }
}

ShaderProgram::~ShaderProgram() {
  if (program_ != 0) glDeleteProgram(program_);
}

void ShaderProgram::use() const {
  glUseProgram(program_);
}

int ShaderProgram::location(const char* name) const {
  return glGetUniformLocation(program_, name);
}

void ShaderProgram::set(const char* name, float value) const {
  glUniform1f(location(name), value);
}
void ShaderProgram::set(const char* name, int value) const {
  glUniform1i(location(name), value);
}
void ShaderProgram::set(const char* name, const Eigen::Vector2f& value) const {
  glUniform2fv(location(name), 1, value.data());
}
void ShaderProgram::set(const char* name, const Eigen::Vector3f& value) const {
  glUniform3fv(location(name), 1, value.data());
}
void ShaderProgram::set(const char* name, const Eigen::Vector4f& value) const {
  glUniform4fv(location(name), 1, value.data());
}
void ShaderProgram::set(const char* name, const Eigen::Matrix3f& value) const {
  glUniformMatrix3fv(location(name), 1, GL_FALSE, value.data());  // Eigen is column-major, as GL expects
}
void ShaderProgram::set(const char* name, const Eigen::Matrix4f& value) const {
  glUniformMatrix4fv(location(name), 1, GL_FALSE, value.data());
}

}  // namespace divesim::render
