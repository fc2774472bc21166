// A linked GLSL program built from files under shaders/ (found with sim::data_path at run time). Each
// stage may be several files, concatenated after one "#version 330 core" line, so shared functions
// (shaders/water.glsl) live in one place.
#pragma once

#include <Eigen/Core>
#include <initializer_list>
#include <string>
#include <string_view>

namespace divesim::render {

class ShaderProgram {
 public:
  // Throws std::runtime_error naming the file and the GLSL log when a stage does not compile or link.
  ShaderProgram(std::initializer_list<std::string_view> vertex_files,
                std::initializer_list<std::string_view> fragment_files);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const;
  unsigned id() const { return program_; }

  void set(const char* name, float value) const;
  void set(const char* name, int value) const;
  void set(const char* name, const Eigen::Vector2f& value) const;
  void set(const char* name, const Eigen::Vector3f& value) const;
  void set(const char* name, const Eigen::Vector4f& value) const;
  void set(const char* name, const Eigen::Matrix3f& value) const;
  void set(const char* name, const Eigen::Matrix4f& value) const;

 private:
  int location(const char* name) const;
  unsigned program_ = 0;
};

}  // namespace divesim::render
