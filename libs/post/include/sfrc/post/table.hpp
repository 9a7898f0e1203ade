#pragma once
// Tables rendered as aligned text (terminal), Markdown (docs) or CSV (spreadsheets, plots).
#include <string>
#include <vector>

namespace sfrc::post {

class Table {
 public:
  explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}
  void add_row(std::vector<std::string> row);
  std::string text() const;
  std::string markdown() const;
  std::string csv() const;
  const std::vector<std::vector<std::string>>& rows() const { return rows_; }

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

// "%.*g"-style formatting that leaves blanks for NaN.
std::string fixed(double x, int decimals);
std::string percent_difference(double value, double reference, int decimals = 1);
// A number for CSV cells and scripts: 10 significant digits, blank for NaN and infinities.
std::string csv_number(double x);

}  // namespace sfrc::post
