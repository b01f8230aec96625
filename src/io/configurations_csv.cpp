#include "mcdpr/io/configurations_csv.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "mcdpr/io/scenario_loader.h"

namespace mcdpr::io {

std::vector<Eigen::VectorXd> ReadConfigurationsCsv(const std::string& path, int num_bases) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path + ": cannot read configurations: no such file");
  const int columns = 3 + 2 * num_bases;
  std::vector<Eigen::VectorXd> rows;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (static_cast<int>(cells.size()) != columns) {
      throw ScenarioError(where + "expected " + std::to_string(columns) +
                          " columns (px,py,pz then x,y of " + std::to_string(num_bases) +
                          " bases), got " + std::to_string(cells.size()));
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
    rows.push_back(row);
  }
  return rows;
}

}  // namespace mcdpr::io
