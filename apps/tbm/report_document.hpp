#pragma once
// A report as a list of sections (text, tables, figures), rendered the same way to
// Markdown and to HTML: one generator, so the two never say different things.

#include <string>
#include <vector>

namespace tbmdem::app {

struct ReportTable {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

struct ReportFigure {
  std::string file;  ///< relative to the report's folder
  std::string caption;
};

struct ReportSection {
  std::string title;
  std::vector<std::string> paragraphs;
  std::string preformatted;  ///< shown as is (e.g. a TOML table), may be empty
  std::vector<ReportTable> tables;
  std::vector<ReportFigure> figures;
};

struct ReportDocument {
  std::string title;
  std::vector<ReportSection> sections;
};

std::string render_markdown(const ReportDocument& doc);
/// A standalone page (inline style, relative links only): opens from disk.
std::string render_html(const ReportDocument& doc);

}  // namespace tbmdem::app
