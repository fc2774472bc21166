// Name-addressed access to a controller's tunable parameters and internal signals, so that each
// controller declares them once (name, unit, range, description, the member that holds the value)
// and the GUI, sweeps and scenario files reach them without per-controller code.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "control/controller.hpp"

namespace divesim::control {

class ParameterTable {
 public:
  // owner names the controller in error messages.
  explicit ParameterTable(std::string owner) : owner_(std::move(owner)) {}

  // Binds a parameter to the double that holds it. The table never owns the value; the owner must
  // outlive the table and must not move (controllers are neither copyable nor movable).
  void add(std::string name, std::string unit, std::string description, double min, double max, double* value,
           ParamKind kind = ParamKind::Real);

  std::vector<ParamInfo> infos() const;
  bool contains(std::string_view name) const;
  std::size_t size() const { return entries_.size(); }
  // Throws std::invalid_argument for an unknown name (with the closest known one).
  double get(std::string_view name) const;
  // Throws std::invalid_argument for an unknown name, a non-finite value, a value outside the range
  // or a fractional value for an integer or flag parameter; the message names all of them.
  void set(std::string_view name, double value);

 private:
  struct Entry {
    ParamInfo info;
    double* value;
  };
  const Entry& find(std::string_view name) const;

  std::string owner_;
  std::vector<Entry> entries_;
};

class SignalTable {
 public:
  // Binds a signal to the double that holds its current value (same lifetime rule as above).
  void add(std::string name, std::string unit, std::string description, const double* value);
  // Marks signals already added as the ones that explain the controller (SignalInfo::explains), or
  // as an internal 0/1 flag (SignalInfo::flag). Throws std::logic_error for a name not added.
  void explain(std::initializer_list<std::string_view> names);
  void flag(std::string_view name);

  std::vector<SignalInfo> infos() const;
  std::size_t size() const { return entries_.size(); }
  // Copies the current values in the order of infos(); throws std::invalid_argument when out has
  // the wrong size.
  void values(std::span<double> out) const;

 private:
  struct Entry {
    SignalInfo info;
    const double* value;
  };
  std::vector<Entry> entries_;
};

}  // namespace divesim::control
