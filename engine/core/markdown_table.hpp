#pragma once
// A Markdown (GitHub) table, for the .md reports next to every JSON report:
//
//   MarkdownTable t({{"marker"}, {"3D [m]", MarkdownTable::Right}});
//   t.row({"M100", "0.012"});
//   out << t.str();   // | marker | 3D [m] |\n|---|---:|\n| M100 | 0.012 |\n
//
// Cells are text; the caller formats numbers (fmt) so that each report keeps its digits.

#include <string>
#include <vector>

namespace adit::core {

class MarkdownTable {
 public:
  enum Align { Left, Right };
  struct Column {
    std::string title;
    Align align = Left;
  };

  explicit MarkdownTable(std::vector<Column> columns);
  /// A row with as many cells as columns (missing cells are empty, extra ones an error).
  MarkdownTable& row(std::vector<std::string> cells);
  std::size_t rows() const { return rows_.size(); }
  std::string str() const;

 private:
  std::vector<Column> columns_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace adit::core
