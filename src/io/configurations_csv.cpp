#include "mcdpr/io/configurations_csv.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "mcdpr/io/scenario_loader.h"
#include "mcdpr/model/configuration.h"

namespace mcdpr::io {

std::vector<Eigen::VectorXd> ReadConfigurationsCsv(const std::string& path, int num_bases) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path + ": cannot read configurations: no such file");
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
    const std::string where = path + ":" + std::to_string(number) + ": ";
    const int columns = static_cast<int>(cells.size());
    if (columns != plain && columns != full) {
      throw ScenarioError(where + "expected " + std::to_string(plain) +
                          " columns (px,py,pz then x,y of " + std::to_string(num_bases) +
                          " bases) or " + std::to_string(full) +
                          " (x,y,heading of each base), got " + std::to_string(cells.size()));
    }
    Eigen::VectorXd row(columns);
    bool header = false;
    for (int c = 0; c < columns; ++c) {
      try {
        std::size_t used = 0;
        row[c] = std::stod(cells[c], &used);
        if (cells[c].find_first_not_of(" \t", used) != std::string::npos) {
          throw std::invalid_argument(cells[c]);
        }
      } catch (const std::exception&) {
        header = true;
      }
      if (!header && !std::isfinite(row[c])) {
        throw ScenarioError(where + "column " + std::to_string(c + 1) + ": not a finite number");
      }
    }
    if (header) {
      if (rows.empty() && number == 1) continue;  // a header row is allowed first
      throw ScenarioError(where + "not a row of numbers");
    }
    if (columns == full) {
      rows.push_back(row);
      continue;
    }
    Eigen::VectorXd x = Eigen::VectorXd::Zero(full);
    x.head<3>() = row.head<3>();
    for (int j = 0; j < num_bases; ++j) Config::BaseOf(x, j) = row.segment<2>(3 + 2 * j);
    rows.push_back(x);
  }
  return rows;
}

}  // namespace mcdpr::io
