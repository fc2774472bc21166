#include "py_scenario.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <toml++/toml.h>

#include <sstream>

#include "common/input_error.hpp"
#include "scenario/scenario_file.hpp"
#include "scenario/shipped_scenarios.hpp"

namespace divesim::python {
namespace {

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  for (const auto& p : parts)
    if (p.empty()) throw py::key_error("'" + key + "': an empty part in the dotted key");
  return parts;
}

bool is_index(const std::string& part) {
  return !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
}

// The node of parts[0..n) under root, or nullptr.
toml::node* find_node(toml::table& root, const std::vector<std::string>& parts, std::size_t n) {
  toml::node* node = &root;
  for (std::size_t i = 0; i < n && node; ++i) {
    if (auto* t = node->as_table()) {
      node = t->get(parts[i]);
    } else if (auto* a = node->as_array(); a && is_index(parts[i])) {
      node = a->get(std::stoul(parts[i]));
    } else {
      node = nullptr;
    }
  }
  return node;
}

py::object to_python(const toml::node& node) {
  if (const auto* t = node.as_table()) {
    py::dict d;
    for (const auto& [k, v] : *t) d[py::str(std::string(k.str()))] = to_python(v);
    return d;
  }
  if (const auto* a = node.as_array()) {
    py::list l;
    for (const auto& v : *a) l.append(to_python(v));
    return l;
  }
  if (const auto* v = node.as_floating_point()) return py::float_(v->get());
  if (const auto* v = node.as_integer()) return py::int_(v->get());
  if (const auto* v = node.as_boolean()) return py::bool_(v->get());
  if (const auto* v = node.as_string()) return py::str(v->get());
  return py::none();  // dates and times: no DiveSim file has them
}

void insert_value(toml::table& t, const std::string& key, const py::handle& value);

toml::array to_array(const py::handle& value) {
  toml::array a;
  for (const py::handle item : value) {
    if (py::isinstance<py::dict>(item)) {
      toml::table t;
      for (const auto& [k, v] : py::reinterpret_borrow<py::dict>(item)) insert_value(t, py::str(k), v);
      a.push_back(std::move(t));
    } else if (py::isinstance<py::bool_>(item)) {
      a.push_back(item.cast<bool>());
    } else if (py::isinstance<py::int_>(item)) {
      a.push_back(item.cast<std::int64_t>());
    } else if (py::isinstance<py::str>(item)) {
      a.push_back(item.cast<std::string>());
    } else if (py::isinstance<py::list>(item) || py::isinstance<py::tuple>(item)) {
      a.push_back(to_array(item));
    } else {
      a.push_back(item.cast<double>());
    }
  }
  return a;
}

// A Python value as a TOML node under t[key]: bool, int, float (or anything float() takes), str,
// list/tuple (of dicts: an array of tables), dict (a table).
void insert_value(toml::table& t, const std::string& key, const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) {
    t.insert_or_assign(key, value.cast<bool>());
  } else if (py::isinstance<py::int_>(value)) {
    t.insert_or_assign(key, value.cast<std::int64_t>());
  } else if (py::isinstance<py::str>(value)) {
    t.insert_or_assign(key, value.cast<std::string>());
  } else if (py::isinstance<py::dict>(value)) {
    toml::table sub;
    for (const auto& [k, v] : py::reinterpret_borrow<py::dict>(value)) insert_value(sub, py::str(k), v);
    t.insert_or_assign(key, std::move(sub));
  } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    t.insert_or_assign(key, to_array(value));
  } else {
    try {
      t.insert_or_assign(key, py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>());
    } catch (const py::error_already_set&) {
      throw py::type_error("key '" + key + "': cannot write a " +
                           py::str(py::type::of(value).attr("__name__")).cast<std::string>() +
                           " to a scenario");
    }
  }
}

toml::table parse_text(const std::string& text) {
  try {
    return toml::parse(text);
  } catch (const toml::parse_error& e) {
    throw std::logic_error(std::string("divesim: the scenario's own TOML does not parse: ") + e.what());
  }
}

std::string write_text(const toml::table& t) {
  std::ostringstream out;
  out << t;
  return out.str();
}

}  // namespace

ScenarioHandle::ScenarioHandle(scenario::Scenario parsed, std::filesystem::path base_dir)
    : scenario_(std::move(parsed)),
      text_(scenario::scenario_to_toml(scenario_)),
      base_dir_(std::move(base_dir)) {}

ScenarioHandle ScenarioHandle::load(const std::string& name_or_path) {
  try {
    const std::filesystem::path path = scenario::resolve_scenario_argument(name_or_path);
    return ScenarioHandle(scenario::load_scenario(path), path.parent_path());
  } catch (const common::InputError& e) {
    throw py::value_error(e.what());
  }
}

ScenarioHandle ScenarioHandle::from_toml(const std::string& text, const std::filesystem::path& base_dir) {
  try {
    return ScenarioHandle(scenario::parse_scenario(text, "<toml>", base_dir), base_dir);
  } catch (const common::InputError& e) {
    throw py::value_error(e.what());
  }
}

void ScenarioHandle::reparse(const std::string& text) {
  try {
    scenario_ = scenario::parse_scenario(text, "scenario '" + scenario_.name + "' as edited", base_dir_);
  } catch (const common::InputError& e) {
    throw py::value_error(e.what());
  }
  text_ = text;
}

py::object ScenarioHandle::get(const std::string& key) const {
  toml::table root = parse_text(text_);
  const auto parts = split_key(key);
  const toml::node* node = find_node(root, parts, parts.size());
  if (!node) throw py::key_error("'" + key + "': no such key in scenario '" + scenario_.name + "'");
  return to_python(*node);
}

bool ScenarioHandle::contains(const std::string& key) const {
  toml::table root = parse_text(text_);
  const auto parts = split_key(key);
  return find_node(root, parts, parts.size()) != nullptr;
}

void ScenarioHandle::set(const std::string& key, const py::handle& value) {
  toml::table root = parse_text(text_);
  const auto parts = split_key(key);
  toml::node* parent = &root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    toml::node* next = find_node(root, parts, i + 1);
    if (!next) {
      auto* t = parent->as_table();
      if (!t) throw py::key_error("'" + key + "': '" + parts[i] + "' is not a table");
      t->insert_or_assign(parts[i], toml::table{});
      next = t->get(parts[i]);
    }
    parent = next;
  }
  if (auto* t = parent->as_table()) {
    insert_value(*t, parts.back(), value);
  } else if (auto* a = parent->as_array();
             a && is_index(parts.back()) && std::stoul(parts.back()) < a->size()) {
    toml::table holder;
    insert_value(holder, "v", value);
    a->replace(a->cbegin() + static_cast<std::ptrdiff_t>(std::stoul(parts.back())),
               std::move(*holder.get("v")));
  } else {
    throw py::key_error("'" + key + "': its parent is not a table");
  }
  reparse(write_text(root));
}

void ScenarioHandle::unset(const std::string& key) {
  toml::table root = parse_text(text_);
  const auto parts = split_key(key);
  toml::node* parent = find_node(root, parts, parts.size() - 1);
  toml::table* t = parent ? parent->as_table() : nullptr;
  if (!t || !t->contains(parts.back()))
    throw py::key_error("'" + key + "': no such key in scenario '" + scenario_.name + "'");
  t->erase(parts.back());
  reparse(write_text(root));
}

std::string ScenarioHandle::to_toml() const {
  return scenario::scenario_to_toml(scenario_);
}

void bind_scenario(py::module_& m) {
  py::class_<ScenarioHandle>(m, "_Scenario")
      .def_static("load", &ScenarioHandle::load, py::arg("name_or_path"))
      .def_static("from_toml", &ScenarioHandle::from_toml, py::arg("text"), py::arg("base_dir"))
      .def("get", &ScenarioHandle::get, py::arg("key"))
      .def("set", &ScenarioHandle::set, py::arg("key"), py::arg("value"))
      .def("unset", &ScenarioHandle::unset, py::arg("key"))
      .def("contains", &ScenarioHandle::contains, py::arg("key"))
      .def("to_toml", &ScenarioHandle::to_toml)
      .def("copy", [](const ScenarioHandle& s) { return ScenarioHandle(s); })
      .def_property_readonly("name", [](const ScenarioHandle& s) { return s.scenario().name; })
      .def_property_readonly("description", [](const ScenarioHandle& s) { return s.scenario().description; })
      .def_property_readonly("source", [](const ScenarioHandle& s) { return s.scenario().source; })
      .def_property_readonly("duration", [](const ScenarioHandle& s) { return s.scenario().duration; })
      .def_property_readonly("seed", [](const ScenarioHandle& s) { return s.scenario().seed; })
      .def_property_readonly("closed_loop",
                             [](const ScenarioHandle& s) { return s.scenario().control.has_value(); })
      .def_property_readonly("controller",
                             [](const ScenarioHandle& s) -> py::object {
                               if (!s.scenario().control) return py::none();
                               return py::str(s.scenario().control->controller);
                             })
      .def_property_readonly("params",
                             [](const ScenarioHandle& s) {
                               return s.scenario().control ? s.scenario().control->params
                                                           : std::map<std::string, double>{};
                             })
      .def_property_readonly("control_rate",
                             [](const ScenarioHandle& s) { return s.scenario().physics.control_rate; });
  m.def("_shipped_scenarios", [] {
    std::vector<std::string> paths;
    for (const auto& p : scenario::shipped_scenarios()) paths.push_back(p.string());
    return paths;
  });
}

}  // namespace divesim::python
