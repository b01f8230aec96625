// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/io/configurations_csv.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>

#include "mcdpr/io/input_file.h"
#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/model/configuration.h"
#include "mcdpr/model/validation.h"

namespace mcdpr::io {

namespace {

// The number a CSV field holds, or none when the field is not a number (spaces around allowed).
std::optional<double> NumberIn(const std::string& cell) {
  const std::size_t first = cell.find_first_not_of(" \t");
  if (first == std::string::npos) return std::nullopt;
  const char* begin = cell.c_str() + first;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end == begin) return std::nullopt;
  if (std::string(end).find_first_not_of(" \t") != std::string::npos) return std::nullopt;
  return v;
}

}  // namespace

std::vector<Eigen::VectorXd> ReadConfigurationsCsv(const std::string& path, int num_bases) {
  std::istringstream in(ReadInputFile(path, "configurations", kMaxConfigurationBytes));
  // Rows without headings (px,py,pz then x,y per base) have the bases parallel to F0.
  const int plain = 3 + 2 * num_bases, full = Config::Size(num_bases);
  std::vector<Eigen::VectorXd> rows;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    const std::string where = path + ":" + std::to_string(number) + ": ";
    const int columns = static_cast<int>(cells.size());
    if (columns != plain && columns != full) {
      throw ScenarioError(where + "expected " + std::to_string(plain) +
                          " columns (px,py,pz then x,y of " + std::to_string(num_bases) +
                          " bases) or " + std::to_string(full) +
                          " (x,y,heading of each base), got " + std::to_string(cells.size()));
    }
    std::vector<std::optional<double>> values(columns);
    int numbers = 0;
    for (int c = 0; c < columns; ++c) numbers += (values[c] = NumberIn(cells[c])).has_value();
    // A header names every column: a first line with no number in it. Any other line is data,
    // and each of its fields must be a finite number.
    if (numbers == 0 && rows.empty() && number == 1) continue;
    Eigen::VectorXd row(columns);
    for (int c = 0; c < columns; ++c) {
      const std::string column = "column " + std::to_string(c + 1) + ": ";
      if (!values[c]) throw ScenarioError(where + column + "'" + cells[c] + "' is not a number");
      if (!std::isfinite(*values[c])) {
        throw ScenarioError(where + column + "'" + cells[c] + "' is not a finite number");
      }
      row[c] = *values[c];
    }
    if (rows.size() >= kMaxConfigurations) {
      throw ScenarioError(where + "more than " + std::to_string(kMaxConfigurations) +
                          " configurations: split the file");
    }
    Eigen::VectorXd x = row;
    if (columns != full) {
      x = Eigen::VectorXd::Zero(full);
      x.head<3>() = row.head<3>();
      for (int j = 0; j < num_bases; ++j) Config::BaseOf(x, j) = row.segment<2>(3 + 2 * j);
    }
    if (const std::string problem = ConfigurationProblem(x); !problem.empty())
      throw ScenarioError(where + problem);
    rows.push_back(x);
  }
  return rows;
}

}  // namespace mcdpr::io
