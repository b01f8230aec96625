// SPDX-License-Identifier: BSD-3-Clause
// What the end-to-end tests of the program read and write: the bundled examples, a quick plan,
// text and CSV helpers, and the figures' check.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.h"
#include "image_check.h"

inline const std::string kExamples = MCDPR_EXAMPLES_DIR;

// A quick plan of scenario 2 into `out`: the greedy planner's nodes, no repairs, plus `extra`.
// Its motion breaks limits between the nodes (a base's tracking error, a speed): the plan is
// written, `infeasible`, and the command exits with this code.
inline constexpr int kGreedyExit = 3;

inline Result PlanGreedyScenarioTwo(const std::string& out, const std::string& extra = "") {
  return RunCli("plan " + kExamples + "/mopick_scenario2.yaml -o " + out +
                " --planner greedy --repairs 0 -q" + extra);
}

inline std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

inline std::string Slurp(const std::string& path) {
  FILE* f = fopen(path.c_str(), "rb");
  if (!f) return "";
  std::string s;
  std::array<char, 4096> buf;
  for (size_t n; (n = fread(buf.data(), 1, buf.size(), f)) > 0;) s.append(buf.data(), n);
  fclose(f);
  return s;
}

inline void WriteText(const std::string& path, const std::string& text) {
  FILE* f = fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  fputs(text.c_str(), f);
  fclose(f);
}

inline std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Lines of a text, the last one without its newline counted.
inline int Lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// A table of a CSV file with a header row: its columns by name.
inline std::map<std::string, std::vector<double>> CsvColumns(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::istringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) names.push_back(cell);
  std::map<std::string, std::vector<double>> out;
  while (std::getline(in, line)) {
    std::istringstream cells(line);
    std::size_t c = 0;
    for (std::string cell; std::getline(cells, cell, ','); ++c)
      out[names[c]].push_back(std::stod(cell));
  }
  return out;
}

#ifdef MCDPR_WITH_PLOTS
// Both files of each figure exist and are valid images of a figure's size.
inline void ExpectFigures(const std::string& dir, const std::vector<std::string>& stems) {
  for (const std::string& stem : stems) {
    const std::string png = Slurp(dir + "/" + stem + ".png");
    EXPECT_TRUE(mcdpr::test::ReadPngInfo(png).valid) << dir << "/" << stem << ".png";
    EXPECT_GT(png.size(), mcdpr::test::kMinFigurePngBytes) << stem;
    const std::string svg = Slurp(dir + "/" + stem + ".svg");
    EXPECT_TRUE(mcdpr::test::LooksLikeSvg(svg)) << dir << "/" << stem << ".svg";
    EXPECT_GT(svg.size(), mcdpr::test::kMinFigureSvgBytes) << stem;
  }
}
#endif

inline std::vector<std::vector<double>> ReadCsvNumbers(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) {
      row.push_back(cell.empty() ? std::nan("") : std::stod(cell));  // evaluate leaves some empty
    }
    rows.push_back(row);
  }
  return rows;
}
