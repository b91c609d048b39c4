#include "cograsp/experiment/paper_reference.h"

#include <set>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "cograsp/config/config_reader.h"
#include "cograsp/experiment/experiment.h"

namespace cograsp {
namespace {

[[noreturn]] void ThrowReferenceError(const std::string& message) {
  throw ExperimentError(message);
}

const std::vector<std::string> kTasks = {"T1", "T2", "T3", "T4", "T5", "T6"};
const std::set<std::string> kTaskKeys = {"T1", "T2", "T3", "T4", "T5", "T6", "avg"};
const std::set<std::string> kMethodKeys = {"DI", "DA", "DE"};
const std::set<std::string> kApproaches = {"GO", "DI", "DA", "DE"};

// {T1: %, ..., avg: %} at @p key.
std::map<std::string, double> TaskValues(const ConfigReader& r, const YAML::Node& node,
                                         const std::string& key) {
  r.RequireMap(node, key);
  r.CheckKeys(node, key, kTaskKeys);
  std::map<std::string, double> values;
  for (const auto& t : kTaskKeys) {
    if (node[t]) values[t] = r.Number(node[t], JoinKey(key, t));
  }
  return values;
}

// The objects of a table: a map of object name -> @p parse(node, key).
template <typename T, typename Parse>
std::map<std::string, T> Objects(const ConfigReader& r, const YAML::Node& root,
                                 const std::string& table, const Parse& parse) {
  const YAML::Node node = root[table];
  if (!node) r.Fail(table, "missing");
  r.RequireMap(node, table);
  std::map<std::string, T> out;
  for (const auto& item : node) {
    const std::string object = r.Scalar<std::string>(item.first, table);
    out[object] = parse(item.second, JoinKey(table, object));
  }
  return out;
}

PaperDetailCase DetailCase(const ConfigReader& r, const YAML::Node& node, const std::string& key) {
  r.RequireMap(node, key);
  std::set<std::string> keys = kApproaches;
  keys.insert("task");
  r.CheckKeys(node, key, keys);
  PaperDetailCase c;
  c.task = r.Choice(node["task"], JoinKey(key, "task"), "task", kTasks);
  for (const auto& a : kApproaches) {
    if (!node[a]) continue;
    const std::string row_key = JoinKey(key, a);
    const YAML::Node row = node[a];
    r.RequireMap(row, row_key);
    r.CheckKeys(row, row_key, {"epsilon", "rho_ts", "rho_nts"});
    PaperDetailRow values;
    values.epsilon = r.Number(row["epsilon"], JoinKey(row_key, "epsilon"));
    values.rho_ts = r.Number(row["rho_ts"], JoinKey(row_key, "rho_ts"));
    values.rho_nts = r.Number(row["rho_nts"], JoinKey(row_key, "rho_nts"));
    c.approaches[a] = values;
  }
  return c;
}

}  // namespace

std::optional<double> PaperReference::TableI(const std::string& object,
                                             const std::string& task) const {
  const auto o = table1.find(object);
  if (o == table1.end()) return std::nullopt;
  const auto t = o->second.find(task);
  if (t == o->second.end()) return std::nullopt;
  return t->second;
}

std::optional<double> PaperReference::TableIV(const std::string& object, const std::string& method,
                                              const std::string& task) const {
  const auto o = table4.find(object);
  if (o == table4.end()) return std::nullopt;
  const auto m = o->second.find(method);
  if (m == o->second.end()) return std::nullopt;
  const auto t = m->second.find(task);
  if (t == m->second.end()) return std::nullopt;
  return t->second;
}

std::optional<PaperDetailRow> PaperReference::Row(
    const std::map<std::string, PaperDetailCase>& table, const std::string& object,
    const std::string& approach) {
  const auto o = table.find(object);
  if (o == table.end()) return std::nullopt;
  const auto a = o->second.approaches.find(approach);
  if (a == o->second.approaches.end()) return std::nullopt;
  return a->second;
}

PaperReference ParsePaperReference(const std::string& yaml_text, const std::string& source) {
  const ConfigReader r(source, ThrowReferenceError);
  const YAML::Node root = r.Parse(yaml_text);
  r.RequireMap(root, "");
  r.CheckKeys(root, "", {"table1", "table2", "table3", "table4"});
  PaperReference ref;
  ref.source = source;
  ref.table1 = Objects<std::map<std::string, double>>(
      r, root, "table1",
      [&](const YAML::Node& n, const std::string& key) { return TaskValues(r, n, key); });
  ref.table4 = Objects<std::map<std::string, std::map<std::string, double>>>(
      r, root, "table4", [&](const YAML::Node& n, const std::string& key) {
        r.RequireMap(n, key);
        r.CheckKeys(n, key, kMethodKeys);
        std::map<std::string, std::map<std::string, double>> methods;
        for (const auto& m : kMethodKeys) {
          if (n[m]) methods[m] = TaskValues(r, n[m], JoinKey(key, m));
        }
        return methods;
      });
  for (const char* table : {"table2", "table3"}) {
    auto cases = Objects<PaperDetailCase>(
        r, root, table,
        [&](const YAML::Node& n, const std::string& key) { return DetailCase(r, n, key); });
    (std::string(table) == "table2" ? ref.table2 : ref.table3) = std::move(cases);
  }
  return ref;
}

PaperReference LoadPaperReference(const std::string& path) {
  return ParsePaperReference(ConfigReader(path, ThrowReferenceError).ReadText(), path);
}

}  // namespace cograsp
