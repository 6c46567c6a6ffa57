#include "report_html/report_page.h"

#include "report/atomic_write.h"
#include "report/xml_escape.h"
#include "report_html/page_assets.h"

namespace ukemi {
namespace {

/// Runs before the libraries: every error and console.error of the page is kept in
/// window.ukemiErrors and shown in <pre id="ukemi-errors"> (the browser tests read it).
constexpr const char* kErrorCapture = R"(window.ukemiErrors = [];
(function () {
  function keep(message) {
    window.ukemiErrors.push(String(message));
    const out = document.getElementById('ukemi-errors');
    if (out) { out.textContent = window.ukemiErrors.join('\n'); out.hidden = false; }
  }
  window.addEventListener('error', function (e) { keep(e.message + ' (' + e.filename + ':' + e.lineno + ')'); });
  window.addEventListener('unhandledrejection', function (e) { keep('unhandled rejection: ' + e.reason); });
  const error = console.error;
  console.error = function () { keep(Array.prototype.join.call(arguments, ' ')); error.apply(console, arguments); };
})();
)";

/// `text` safe inside a <script> element: "</" cannot close it.
std::string ScriptSafe(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += '\\';
  }
  return out;
}

/// The page of `data` ({"title", "runs"} or {"title", "sweep"}), page.js drawing it.
std::string PageHtml(const std::string& title, const nlohmann::ordered_json& data) {
  const PageAssets& assets = EmbeddedPageAssets();
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"generator\" content=\"ukemi\">\n";
  html += "<title>" + XmlEscape(title) + "</title>\n<style>\n";
  html += assets.page_css;
  html += "</style>\n<script>\n";
  html += kErrorCapture;
  html +=
      "</script>\n</head>\n<body>\n<pre id=\"ukemi-errors\" hidden></pre>\n<div "
      "id=\"app\"></div>\n";
  html += "<script type=\"application/json\" id=\"ukemi-data\">";
  html += ScriptSafe(data.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace));
  html += "</script>\n";
  for (std::string_view js : {assets.three, assets.orbit_controls, assets.chart, assets.page_js}) {
    html += "<script>\n";
    html += js;
    html += "\n</script>\n";
  }
  html += "</body>\n</html>\n";
  return html;
}

}  // namespace

std::string ReportPageHtml(const std::string& title, const std::vector<PageRun>& runs) {
  nlohmann::ordered_json data{{"title", title}, {"runs", nlohmann::ordered_json::array()}};
  for (const PageRun& run : runs) data["runs"].push_back(RunPageData(run));
  return PageHtml(title, data);
}

std::string SweepPageHtml(const std::string& title, const nlohmann::ordered_json& sweep) {
  return PageHtml(title, {{"title", title}, {"sweep", sweep}});
}

void WriteSweepPage(const std::string& path, const std::string& title,
                    const nlohmann::ordered_json& sweep) {
  WriteFileAtomically(path, SweepPageHtml(title, sweep));
}

void WriteReportPage(const std::string& path, const std::string& title,
                     const std::vector<PageRun>& runs) {
  WriteFileAtomically(path, ReportPageHtml(title, runs));
}

}  // namespace ukemi
