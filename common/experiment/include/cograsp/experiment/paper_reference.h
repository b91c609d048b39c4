#pragma once
/// @file The paper's published Tables I-IV (config/experiments/paper_reference.yaml),
/// read into typed values before the report compares anything with them.
///
/// File layout (every table required; objects are file stems, tasks T1-T6):
///   table1: {OBJECT: {T1: %, ..., T6: %, avg: %}}
///   table4: {OBJECT: {DI|DA|DE: {T1: %, ..., avg: %}}}
///   table2, table3: {OBJECT: {task: Tk, GO|DI|DA|DE: {epsilon: x, rho_ts: x, rho_nts: x}}}
/// The four tables are required; inside them tasks, methods and approaches may be left
/// out, but a case of Table II/III needs its task and each row its three numbers. Unknown
/// keys and non-numbers are errors.

#include <map>
#include <optional>
#include <string>

namespace cograsp {

/// One approach's row of the paper's Table II or III.
struct PaperDetailRow {
  double epsilon = 0.0;  ///< "No task": ε of the grasp the approach planned with ε.
  double rho_ts = 0.0;   ///< "ρ / TS": ρ_T of the grasp it planned with task T.
  double rho_nts = 0.0;  ///< "ρ / NTS": ρ_T of the grasp it planned with ε.
};

/// One object's case of the paper's Table II (largest Table I increase) or III (smallest).
struct PaperDetailCase {
  std::string task;                                  ///< "T3", ...
  std::map<std::string, PaperDetailRow> approaches;  ///< "GO", "DI", "DA", "DE".
};

/// The paper's tables.
struct PaperReference {
  std::string source;  ///< the file.
  /// Table I: object -> task (or "avg") -> increase (%).
  std::map<std::string, std::map<std::string, double>> table1;
  /// Table IV: object -> method -> task (or "avg") -> decrease from GO (%).
  std::map<std::string, std::map<std::string, std::map<std::string, double>>> table4;
  /// Tables II and III: object -> its case.
  std::map<std::string, PaperDetailCase> table2, table3;

  std::optional<double> TableI(const std::string& object, const std::string& task) const;
  std::optional<double> TableIV(const std::string& object, const std::string& method,
                                const std::string& task) const;
  /// The row of @p approach in @p table (table2 or table3) for @p object, if printed.
  static std::optional<PaperDetailRow> Row(const std::map<std::string, PaperDetailCase>& table,
                                           const std::string& object, const std::string& approach);
};

/// Reads @p path. @throws ExperimentError "FILE: key: problem" (one line).
PaperReference LoadPaperReference(const std::string& path);

/// Parses @p yaml_text; @p source names the file in errors.
PaperReference ParsePaperReference(const std::string& yaml_text, const std::string& source);

}  // namespace cograsp
