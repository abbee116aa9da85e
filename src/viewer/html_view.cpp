#include "viewer/html_view.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

#include "core/atomic_file.h"
#include "viewer/base64.h"
#include "viewer/page_assets.h"

#ifndef FLYPATH_VERSION
#define FLYPATH_VERSION "unknown"
#endif

namespace flypath::viewer {

namespace {

std::string escapeHtml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Text inside a <script> element ends at the first "</": JSON strings write it "<\/" instead
// (the same string to a JSON reader).
std::string scriptSafe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (std::size_t i = 0; i < json.size(); ++i) {
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += json[i];
    }
  }
  return out;
}

}  // namespace

bool isHtmlViewPath(const std::string& file) {
  std::string ext = std::filesystem::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".html" || ext == ".htm";
}

std::string htmlViewPage(const ViewData& data, const std::string& title) {
  // The template's @NAME@ slots, each filled once, in one pass (nothing filled in is scanned
  // again, so the scripts may contain anything).
  const std::string_view page = kViewHtml;
  std::string out;
  out.reserve(page.size() + kThreeJs.size() + kOrbitControlsJs.size() + kViewJs.size() +
              data.json.size() + data.meshBytes.size() * 4 / 3 + 1024);
  std::size_t at = 0;
  while (true) {
    const std::size_t open = page.find('@', at);
    if (open == std::string_view::npos) break;
    const std::size_t close = page.find('@', open + 1);
    if (close == std::string_view::npos) break;
    const std::string_view name = page.substr(open + 1, close - open - 1);
    const bool slot = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
      return std::isupper(static_cast<unsigned char>(c)) || c == '_';
    });
    if (!slot) {
      out.append(page.substr(at, close - at));
      at = close;
      continue;
    }
    out.append(page.substr(at, open - at));
    if (name == "TITLE")
      out += escapeHtml(title);
    else if (name == "VERSION")
      out += FLYPATH_VERSION;
    else if (name == "STYLE")
      out.append(kViewCss);
    else if (name == "DATA")
      out += scriptSafe(data.json);
    else if (name == "MESHES")
      out += base64Encode(data.meshBytes);
    else if (name == "THREE")
      out.append(kThreeJs);
    else if (name == "ORBIT_CONTROLS")
      out.append(kOrbitControlsJs);
    else if (name == "SCRIPT")
      out.append(kViewJs);
    else
      throw std::logic_error("view.html: unknown slot @" + std::string(name) + "@");
    at = close + 1;
  }
  out.append(page.substr(at));
  return out;
}

HtmlViewReport writeHtmlView(const std::string& file, const ViewInput& input,
                             const ViewOptions& options) {
  const ViewData data = buildViewData(input, options);
  std::string title = input.pathFile;
  if (!input.sceneFile.empty()) title += " in " + input.sceneFile;
  const std::string page = htmlViewPage(data, title + " - flypath");
  AtomicFile out(file, true);
  out.stream().write(page.data(), static_cast<std::streamsize>(page.size()));
  out.commit();
  HtmlViewReport report;
  report.bytes = page.size();
  report.inputTriangles = data.inputTriangles;
  report.outputTriangles = data.outputTriangles;
  report.errorEstimate = data.errorEstimate;
  report.clusteredObjects = data.clusteredObjects;
  report.gazeEvery = data.gazeEvery;
  report.tickEvery = data.tickEvery;
  return report;
}

}  // namespace flypath::viewer
