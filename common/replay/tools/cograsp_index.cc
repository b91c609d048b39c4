// cograsp-index [--log-level LEVEL] OUT: writes OUT/index.html, the page of an experiment's output
// directory: the report and its figures, and one row per trial of
// OUT/results.jsonl linking the trial's replay page (OUT/<trial>/replay.html)
// when there is one.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "cograsp/logging/cli.h"
#include "cograsp/replay/replay.h"

namespace {

namespace fs = std::filesystem;

std::string Number(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || !j[key].is_number()) return "";
  std::ostringstream s;
  s.precision(4);
  s << j[key].get<double>();
  return s.str();
}

// Files directly under OUT/sub with extension ext, sorted, as paths relative to OUT.
std::vector<std::string> Listed(const fs::path& out, const std::string& sub, const std::string& ext) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(out / sub, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ext) {
      files.push_back((fs::path(sub) / entry.path().filename()).generic_string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

int main(int argc, char** argv) {
  cograsp::ConfigureLogging("cograsp-index");
  CLI::App app{"cograsp-index: write OUT/index.html, the page of an experiment's output directory"};
  std::string out_dir, log_level;
  app.add_option("out", out_dir, "output directory (holds results.jsonl)")->required();
  cograsp::AddLogLevelOption(app, &log_level);
  if (const auto code = cograsp::ParseCommandLine(app, argc, argv, log_level)) return *code;
  const fs::path out = out_dir;
  std::ifstream jsonl(out / "results.jsonl");
  if (!jsonl) {
    spdlog::error("{}: cannot read", (out / "results.jsonl").string());
    return 2;
  }
  std::ostringstream rows;
  int trials = 0, pages = 0;
  std::string line;
  for (int number = 1; std::getline(jsonl, line); ++number) {
    if (line.empty()) continue;
    nlohmann::json r;
    try {
      r = nlohmann::json::parse(line);
    } catch (const std::exception& e) {
      spdlog::warn("results.jsonl:{}: skipped: {}", number, e.what());
      continue;
    }
    const std::string trial = r.value("trial", std::string("?"));
    const std::string page = trial + "/replay.html";
    const bool has_page = fs::exists(out / page);
    ++trials;
    pages += has_page ? 1 : 0;
    rows << "<tr><td>" << cograsp::EscapeHtml(trial) << "</td><td>" << cograsp::EscapeHtml(r.value("status", std::string()))
         << (r.contains("reason") ? " (" + cograsp::EscapeHtml(r.value("reason", std::string())) + ")" : "")
         << "</td><td>" << cograsp::EscapeHtml(r.value("method", std::string())) << "</td><td>"
         << cograsp::EscapeHtml(r.value("metric", std::string())) << "</td><td>"
         << cograsp::EscapeHtml(r.value("object", std::string())) << "</td><td>" << Number(r, "go_quality")
         << "</td><td>" << Number(r, "achieved_quality") << "</td><td>"
         << Number(r, "percent_from_go") << "</td><td>"
         << (has_page ? "<a href=\"" + cograsp::EscapeHtml(page) + "\">replay</a>" : "–") << "</td></tr>\n";
  }
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>cograsp results: "
       << cograsp::EscapeHtml(out.filename().string()) << "</title>\n<style>body{font:14px system-ui,sans-serif;"
       << "margin:16px}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 8px}"
       << "th{background:#eee}img{max-width:480px;margin:4px;border:1px solid #ddd}</style></head>"
       << "<body>\n<h1>cograsp results: " << cograsp::EscapeHtml(out.filename().string()) << "</h1>\n";
  if (fs::exists(out / "report.md")) html << "<p><a href=\"report.md\">report.md</a> (tables)</p>\n";
  const std::vector<std::string> figures = Listed(out, "figures", ".png");
  if (!figures.empty()) {
    html << "<h2>Figures</h2>\n";
    for (const std::string& f : figures) {
      html << "<a href=\"" << cograsp::EscapeHtml(f) << "\"><img src=\"" << cograsp::EscapeHtml(f) << "\" alt=\"" << cograsp::EscapeHtml(f)
           << "\"></a>\n";
    }
  }
  const std::vector<std::string> scenes = Listed(out, "scenes", ".glb");
  if (!scenes.empty()) {
    html << "<h2>Scenes (.glb)</h2>\n<ul>\n";
    for (const std::string& s : scenes) html << "<li><a href=\"" << cograsp::EscapeHtml(s) << "\">" << cograsp::EscapeHtml(s) << "</a></li>\n";
    html << "</ul>\n";
  }
  html << "<h2>Trials (" << trials << ", " << pages << " with a replay page)</h2>\n<table>\n"
       << "<tr><th>trial</th><th>status</th><th>method</th><th>metric</th><th>object</th>"
       << "<th>GO</th><th>achieved</th><th>% from GO</th><th>page</th></tr>\n"
       << rows.str() << "</table>\n</body></html>\n";
  const fs::path path = out / "index.html";
  {
    std::ofstream file(path.string() + ".tmp", std::ios::trunc);
    file << html.str();
    if (!file) {
      spdlog::error("{}: cannot write", path.string());
      return 1;
    }
  }
  fs::rename(path.string() + ".tmp", path);
  spdlog::info("{} ({} trials, {} replay pages)", fs::absolute(path).string(), trials, pages);
  return 0;
}
