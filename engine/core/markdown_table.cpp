#include "engine/core/markdown_table.hpp"

#include <stdexcept>

namespace adit::core {
namespace {

// A '|' inside a cell would end it; Markdown escapes it.
std::string escaped(const std::string& cell) {
  std::string out;
  for (char c : cell) {
    if (c == '|') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out;
}

}  // namespace

MarkdownTable::MarkdownTable(std::vector<Column> columns) : columns_(std::move(columns)) {}

MarkdownTable& MarkdownTable::row(std::vector<std::string> cells) {
  if (cells.size() > columns_.size())
    throw std::invalid_argument("MarkdownTable: a row of " + std::to_string(cells.size()) + " cells for " +
                                std::to_string(columns_.size()) + " columns");
  cells.resize(columns_.size());
  rows_.push_back(std::move(cells));
  return *this;
}

std::string MarkdownTable::str() const {
  std::string out = "|";
  for (const Column& c : columns_) out += " " + escaped(c.title) + " |";
  out += "\n|";
  for (const Column& c : columns_) out += c.align == Right ? "---:|" : "---|";
  out += "\n";
  for (const auto& r : rows_) {
    out += "|";
    for (const std::string& cell : r) out += " " + escaped(cell) + " |";
    out += "\n";
  }
  return out;
}

}  // namespace adit::core
