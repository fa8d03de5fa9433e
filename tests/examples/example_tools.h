// Support for the cookbook tests: a CSV reader that keeps text cells (as NaN) so that the RVE
// laboratory's rve_test.csv, whose first column names the stage, can be read by column.
#pragma once

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace example_tools
{
  /// A CSV file by column: every cell as a number (NaN if it is not one) and as text.
  struct Table
  {
    std::map<std::string, std::vector<double>>      number;
    std::map<std::string, std::vector<std::string>> text;

    std::vector<double> &
    operator[](const std::string &name)
    {
      return number[name];
    }
  };

  /// The columns of @p file by their header names.
  inline Table
  read_table(const std::string &file)
  {
    Table                    columns;
    std::ifstream            in(file);
    std::string              line, cell;
    std::vector<std::string> names;
    std::getline(in, line);
    for (std::istringstream s(line); std::getline(s, cell, ',');)
      names.push_back(cell);
    while (std::getline(in, line))
    {
      std::istringstream s(line);
      for (const auto &name : names)
      {
        std::getline(s, cell, ',');
        char        *end   = nullptr;
        const double value = std::strtod(cell.c_str(), &end);
        columns.number[name].push_back(end != cell.c_str() ? value : std::nan(""));
        columns.text[name].push_back(cell);
      }
    }
    return columns;
  }
} // namespace example_tools
