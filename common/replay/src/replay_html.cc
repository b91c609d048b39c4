// The replay page: a fixed HTML shell with the viewer bundle and the scene JSON inlined.
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "cograsp/replay/replay.h"

namespace cograsp {
namespace replay_bundle {
extern const bool kScriptAvailable;
extern const char kScript[];
extern const std::size_t kScriptSize;
}  // namespace replay_bundle

namespace {

// "</" inside a <script> element would end it early; JSON allows "<\/".
std::string EscapeForScript(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += '\\';
  }
  return out;
}

}  // namespace

std::string EscapeHtml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

bool ReplayViewerAvailable() { return replay_bundle::kScriptAvailable; }

std::string ReplayHtml(const nlohmann::json& scene) {
  if (!ReplayViewerAvailable()) {
    throw std::runtime_error("replay: this build has no viewer bundle (npm was not found)");
  }
  std::string title = "cograsp replay";
  if (scene.contains("record") && scene["record"].is_object()) {
    title += ": " + scene["record"].value("trial", std::string());
  }
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  // The page fetches nothing: no network source is allowed at all.
  html += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
          "script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data: blob:\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<title>" + EscapeHtml(title) + "</title>\n</head>\n<body>\n";
  html += "<script type=\"application/json\" id=\"cograsp-scene\">";
  html += EscapeForScript(scene.dump());
  html += "</script>\n<script>\n";
  html.append(replay_bundle::kScript, replay_bundle::kScriptSize);
  html += "\n</script>\n</body>\n</html>\n";
  return html;
}

void WriteReplayHtml(const std::string& path, const nlohmann::json& scene) {
  const std::string html = ReplayHtml(scene);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot write");
    out.write(html.data(), static_cast<std::streamsize>(html.size()));
    if (!out) throw std::runtime_error(path + ": write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename " + tmp);
  }
}

}  // namespace cograsp
