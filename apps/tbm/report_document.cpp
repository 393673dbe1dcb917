#include "report_document.hpp"

#include <sstream>

namespace tbmdem::app {

namespace {

std::string escape_html(const std::string& text) {
  std::string out;
  for (const char c : text) {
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

std::string escape_cell(const std::string& text) {
  std::string out;
  for (const char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

std::string render_markdown(const ReportDocument& doc) {
  std::ostringstream md;
  md << "# " << doc.title << "\n\n";
  for (const auto& s : doc.sections) {
    md << "## " << s.title << "\n\n";
    for (const auto& p : s.paragraphs) md << p << "\n\n";
    if (!s.preformatted.empty())
      md << "```\n" << s.preformatted << (s.preformatted.back() == '\n' ? "" : "\n") << "```\n\n";
    for (const auto& t : s.tables) {
      if (!t.title.empty()) md << "**" << t.title << "**\n\n";
      md << "|";
      for (const auto& h : t.header) md << " " << escape_cell(h) << " |";
      md << "\n|";
      for (std::size_t i = 0; i < t.header.size(); ++i) md << (i == 0 ? " --- |" : " ---: |");
      md << "\n";
      for (const auto& row : t.rows) {
        md << "|";
        for (const auto& cell : row) md << " " << escape_cell(cell) << " |";
        md << "\n";
      }
      md << "\n";
    }
    for (const auto& f : s.figures) md << "![" << f.caption << "](" << f.file << ")\n\n*" << f.caption << "*\n\n";
  }
  return md.str();
}

std::string render_html(const ReportDocument& doc) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << escape_html(doc.title)
    << "</title>\n<style>\n"
       "body{font-family:sans-serif;max-width:70em;margin:2em auto;padding:0 1em;color:#222}\n"
       "table{border-collapse:collapse;margin:0.5em 0 1.5em}\n"
       "th,td{border:1px solid #bbb;padding:0.2em 0.6em;text-align:right}\n"
       "th:first-child,td:first-child{text-align:left}\nth{background:#eee}\n"
       "figure{margin:1em 0}\nfigure img{max-width:100%;border:1px solid #ddd}\n"
       "pre{background:#f6f6f6;padding:0.6em;overflow-x:auto}\n"
       "</style>\n</head>\n<body>\n<h1>"
    << escape_html(doc.title) << "</h1>\n";
  for (const auto& s : doc.sections) {
    h << "<h2>" << escape_html(s.title) << "</h2>\n";
    for (const auto& p : s.paragraphs) h << "<p>" << escape_html(p) << "</p>\n";
    if (!s.preformatted.empty()) h << "<pre>" << escape_html(s.preformatted) << "</pre>\n";
    for (const auto& t : s.tables) {
      h << "<table>\n";
      if (!t.title.empty()) h << "<caption><b>" << escape_html(t.title) << "</b></caption>\n";
      h << "<tr>";
      for (const auto& c : t.header) h << "<th>" << escape_html(c) << "</th>";
      h << "</tr>\n";
      for (const auto& row : t.rows) {
        h << "<tr>";
        for (const auto& c : row) h << "<td>" << escape_html(c) << "</td>";
        h << "</tr>\n";
      }
      h << "</table>\n";
    }
    for (const auto& f : s.figures)
      h << "<figure><a href=\"" << escape_html(f.file) << "\"><img src=\"" << escape_html(f.file) << "\" alt=\""
        << escape_html(f.caption) << "\"></a><figcaption>" << escape_html(f.caption) << "</figcaption></figure>\n";
  }
  h << "</body>\n</html>\n";
  return h.str();
}

}  // namespace tbmdem::app
