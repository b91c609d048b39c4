#include "cograsp/quality/input.h"

#include <cmath>
#include <stdexcept>

namespace cograsp {

namespace {

using nlohmann::json;

[[noreturn]] void Fail(const std::string& field, const std::string& problem) {
  throw std::invalid_argument(field + ": " + problem);
}

const json& Require(const json& object, const std::string& key, const std::string& field) {
  const auto it = object.find(key);
  if (it == object.end()) Fail(field, "missing");
  return *it;
}

double ReadNumber(const json& value, const std::string& field) {
  if (!value.is_number()) Fail(field, "expected a number");
  const double number = value.get<double>();
  if (!std::isfinite(number)) Fail(field, "not a finite number");
  return number;
}

int ReadInteger(const json& value, const std::string& field) {
  if (!value.is_number_integer()) Fail(field, "expected an integer");
  const auto number = value.get<long long>();
  if (number < 1 || number > 1000) Fail(field, "must be between 1 and 1000");
  return static_cast<int>(number);
}

Eigen::VectorXd ReadVector(const json& value, int size, const std::string& field) {
  if (!value.is_array() || static_cast<int>(value.size()) != size) {
    Fail(field, "expected a list of " + std::to_string(size) + " numbers");
  }
  Eigen::VectorXd vector(size);
  for (int i = 0; i < size; ++i) {
    vector(i) = ReadNumber(value[i], field + "[" + std::to_string(i) + "]");
  }
  return vector;
}

double ReadFriction(const json& value, const std::string& field) {
  const double friction = ReadNumber(value, field);
  if (friction < 0.0) Fail(field, "must be >= 0");
  return friction;
}

Contact ReadContact(const json& value, const Contact& defaults, const std::string& field) {
  if (!value.is_object()) Fail(field, "expected an object");
  Contact contact = defaults;
  contact.position = ReadVector(Require(value, "position", field + ".position"), 3,
                                field + ".position");
  const Eigen::Vector3d normal =
      ReadVector(Require(value, "normal", field + ".normal"), 3, field + ".normal");
  if (!(normal.norm() > 1e-12)) Fail(field + ".normal", "zero vector");
  contact.normal = normal.normalized();
  if (value.contains("friction")) {
    contact.friction = ReadFriction(value["friction"], field + ".friction");
  }
  if (value.contains("cone_edges")) {
    contact.cone_edges = ReadInteger(value["cone_edges"], field + ".cone_edges");
  }
  if (value.contains("tangent")) {
    const Eigen::Vector3d tangent = ReadVector(value["tangent"], 3, field + ".tangent");
    if (!((tangent - tangent.dot(contact.normal) * contact.normal).norm() > 1e-9)) {
      Fail(field + ".tangent", "zero or parallel to the normal");
    }
    contact.tangent = tangent;
  }
  return contact;
}

Task ReadCustomTask(const std::string& name, const json& value, const std::string& field) {
  if (!value.is_object()) Fail(field, "expected an object");
  const double background =
      ReadNumber(Require(value, "background", field + ".background"), field + ".background");
  if (background <= 0.0) Fail(field + ".background", "must be > 0");
  const json& list = Require(value, "wrenches", field + ".wrenches");
  if (!list.is_array()) Fail(field + ".wrenches", "expected a list of 6-vectors");
  WrenchMatrix wrenches(6, static_cast<Eigen::Index>(list.size()));
  for (std::size_t k = 0; k < list.size(); ++k) {
    wrenches.col(k) = ReadVector(list[k], 6, field + ".wrenches[" + std::to_string(k) + "]");
  }
  return MakeCustomTask(name, wrenches, background);
}

std::vector<Task> ReadTasks(const json& input, const std::function<TaskLibrary()>& load) {
  const auto it = input.find("tasks");
  if (it == input.end()) return load();
  const json& tasks = *it;
  std::vector<Task> result;
  if (tasks.is_array()) {
    if (tasks.empty()) Fail("tasks", "empty list");
    const TaskLibrary library = load();
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      const std::string field = "tasks[" + std::to_string(i) + "]";
      if (!tasks[i].is_string()) Fail(field, "expected a task name");
      const std::string name = tasks[i].get<std::string>();
      try {
        result.push_back(FindTask(library, name));
      } catch (const std::out_of_range&) {
        Fail(field, "unknown task '" + name + "'");
      }
    }
  } else if (tasks.is_object()) {
    if (tasks.empty()) Fail("tasks", "empty object");
    for (const auto& [name, value] : tasks.items()) {
      result.push_back(ReadCustomTask(name, value, "tasks." + name));
    }
  } else {
    Fail("tasks", "expected a list of names or an object of custom tasks");
  }
  return result;
}

}  // namespace

QualityInput ParseQualityInput(const json& input, const std::function<TaskLibrary()>& load) {
  if (!input.is_object()) Fail("input", "expected a JSON object");
  QualityInput parsed;
  Contact defaults;
  defaults.friction = ReadFriction(Require(input, "friction", "friction"), "friction");
  defaults.cone_edges = ReadInteger(Require(input, "cone_edges", "cone_edges"), "cone_edges");
  parsed.frame.max_radius = ReadNumber(Require(input, "max_radius", "max_radius"), "max_radius");
  if (parsed.frame.max_radius <= 0.0) Fail("max_radius", "must be > 0");
  if (input.contains("center")) parsed.frame.center = ReadVector(input["center"], 3, "center");
  const json& contacts = Require(input, "contacts", "contacts");
  if (!contacts.is_array()) Fail("contacts", "expected a list");
  if (contacts.empty()) Fail("contacts", "no contacts");
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    parsed.contacts.push_back(
        ReadContact(contacts[i], defaults, "contacts[" + std::to_string(i) + "]"));
  }
  parsed.tasks = ReadTasks(input, load);
  return parsed;
}

}  // namespace cograsp
