// The comma-separated files hallway writes and reads back (per_scan.csv, kidnaps.csv,
// keyframes.csv): a header row naming the columns, then rows of exactly as many cells. Every read
// is strict: a short or long row, or a cell that is not wholly a finite number where one is
// expected, is an error naming the file, the line and the column.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hallway::harness {

struct CsvTable {
  std::filesystem::path path;
  std::vector<std::string> columns;            // the header's names
  std::vector<std::vector<std::string>> rows;  // the cells of line 2, 3, ...
  std::size_t line_of(std::size_t row) const { return row + 2; }
};

// Throws std::runtime_error "PATH: cannot open file" or "PATH:LINE: expected N cells, got M".
CsvTable read_csv(const std::filesystem::path& path);

// The index of the column named `name`; throws "PATH:1: no column 'NAME'".
std::size_t csv_column(const CsvTable& table, const std::string& name);

// The number in a cell: the whole cell, finite. Throws "PATH:LINE: column C (NAME): expected a
// number, got 'TEXT'".
double csv_number(const CsvTable& table, std::size_t row, std::size_t column);
// The same, but an empty cell is nullopt (never, not yet).
std::optional<double> csv_optional_number(const CsvTable& table, std::size_t row, std::size_t column);

// A whole string as a finite number (nothing before or after it); nullopt otherwise. For readers
// of other layouts (TUM's space-separated lines).
std::optional<double> whole_number(const std::string& text);

}  // namespace hallway::harness
