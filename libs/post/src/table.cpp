#include "sfrc/post/table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sfrc::post {

void Table::add_row(std::vector<std::string> row) {
  row.resize(header_.size());
  rows_.push_back(std::move(row));
}

namespace {
// Display width of UTF-8 text (code points).
std::size_t width(const std::string& s) {
  std::size_t w = 0;
  for (unsigned char c : s)
    if ((c & 0xC0) != 0x80) ++w;
  return w;
}
std::string pad(const std::string& s, std::size_t w, bool right) {
  const std::size_t n = width(s) >= w ? 0 : w - width(s);
  return right ? std::string(n, ' ') + s : s + std::string(n, ' ');
}
}  // namespace

std::string Table::text() const {
  std::vector<std::size_t> w(header_.size());
  for (std::size_t j = 0; j < header_.size(); ++j) {
    w[j] = width(header_[j]);
    for (const auto& r : rows_) w[j] = std::max(w[j], width(r[j]));
  }
  std::string out;
  auto line = [&](const std::vector<std::string>& r) {
    for (std::size_t j = 0; j < r.size(); ++j) out += (j ? "  " : "") + pad(r[j], w[j], j > 0);
    while (!out.empty() && out.back() == ' ') out.pop_back();
    out += '\n';
  };
  line(header_);
  std::size_t total = 0;
  for (auto x : w) total += x + 2;
  out += std::string(total > 2 ? total - 2 : 0, '-') + '\n';
  for (const auto& r : rows_) line(r);
  return out;
}

std::string Table::markdown() const {
  std::string out = "|";
  for (const auto& h : header_) out += " " + h + " |";
  out += "\n|";
  for (std::size_t j = 0; j < header_.size(); ++j) out += j == 0 ? "---|" : "---:|";
  out += '\n';
  for (const auto& r : rows_) {
    out += "|";
    for (const auto& c : r) out += " " + c + " |";
    out += '\n';
  }
  return out;
}

std::string Table::csv() const {
  auto cell = [](const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  std::string out;
  auto line = [&](const std::vector<std::string>& r) {
    for (std::size_t j = 0; j < r.size(); ++j) out += (j ? "," : "") + cell(r[j]);
    out += '\n';
  };
  line(header_);
  for (const auto& r : rows_) line(r);
  return out;
}

std::string fixed(double x, int decimals) {
  if (!std::isfinite(x)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  return buf;
}

std::string percent_difference(double value, double reference, int decimals) {
  if (!std::isfinite(value) || !std::isfinite(reference) || reference == 0) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%+.*f %%", decimals, 100.0 * (value - reference) / std::abs(reference));
  return buf;
}

std::string csv_number(double x) {
  if (!std::isfinite(x)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

}  // namespace sfrc::post
