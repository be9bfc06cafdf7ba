#include "harness/formats/csv.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "config/input_file.h"

namespace hallway::harness {
namespace {

std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> cells(1);
  for (const char c : line) {
    if (c == ',')
      cells.emplace_back();
    else
      cells.back() += c;
  }
  return cells;  // "a,,b" has 3 cells and "a," 2: an empty last cell is kept
}

}  // namespace

std::optional<double> whole_number(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v) || (errno == ERANGE && std::abs(v) > 1.0))
    return std::nullopt;
  return v;
}

CsvTable read_csv(const std::filesystem::path& path) {
  std::string problem;
  std::istringstream in(config::read_input_file(path, config::kMaxInputFileBytes, "a CSV file", problem));
  if (!problem.empty()) throw std::runtime_error(problem);
  CsvTable t;
  t.path = path;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path.string() + ":1: empty file (expected a header row)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  t.columns = cells_of(line);
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<std::string> cells = cells_of(line);
    if (cells.size() != t.columns.size())
      throw std::runtime_error(path.string() + ":" + std::to_string(number) + ": expected " +
                               std::to_string(t.columns.size()) + " cells (the header's), got " +
                               std::to_string(cells.size()));
    t.rows.push_back(std::move(cells));
  }
  return t;
}

std::size_t csv_column(const CsvTable& table, const std::string& name) {
  for (std::size_t c = 0; c < table.columns.size(); ++c)
    if (table.columns[c] == name) return c;
  throw std::runtime_error(table.path.string() + ":1: no column '" + name + "'");
}

double csv_number(const CsvTable& table, std::size_t row, std::size_t column) {
  const std::string& cell = table.rows.at(row).at(column);
  if (const std::optional<double> v = whole_number(cell)) return *v;
  throw std::runtime_error(table.path.string() + ":" + std::to_string(table.line_of(row)) + ": column " +
                           std::to_string(column + 1) + " (" + table.columns.at(column) +
                           "): expected a number, got '" + cell.substr(0, 40) + "'");
}

std::optional<double> csv_optional_number(const CsvTable& table, std::size_t row, std::size_t column) {
  if (table.rows.at(row).at(column).empty()) return std::nullopt;
  return csv_number(table, row, column);
}

}  // namespace hallway::harness
