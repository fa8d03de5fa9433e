#include <frost/base/input_error.h>
#include <frost/io/parameter_file.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

namespace frost
{
  namespace
  {
    /// deal.II's messages carry line breaks and deep indentation meant for its own banner; fold
    /// them into one readable paragraph.
    std::string
    fold_whitespace(const std::string &text)
    {
      std::string s = std::regex_replace(text, std::regex("[ \t\r\n]+"), " ");
      while (!s.empty() && s.back() == ' ')
        s.pop_back();
      while (!s.empty() && s.front() == ' ')
        s.erase(s.begin());
      return s;
    }
  } // namespace


  void
  parse_parameter_text(dealii::ParameterHandler &prm,
                       const std::string        &text,
                       const std::string        &source_name)
  {
    std::istringstream in(text);
    try
    {
      prm.parse_input(in, source_name, "", false);
    }
    catch (const dealii::ExceptionBase &e)
    {
      std::ostringstream info;
      e.print_info(info);
      std::string message = fold_whitespace(info.str());
      // Name the subsection of the offending line: deal.II only says "the current subsection".
      std::smatch line_match;
      if (std::regex_search(message, line_match, std::regex("Line <([0-9]+)>")))
      {
        const unsigned long      line_no = std::stoul(line_match[1]);
        std::istringstream       lines(text);
        std::string              line;
        std::vector<std::string> path;
        for (unsigned long n = 1; n < line_no && std::getline(lines, line); ++n)
        {
          std::smatch m;
          if (std::regex_match(line, m, std::regex("\\s*subsection\\s+(.*?)\\s*")))
            path.push_back(m[1]);
          else if (std::regex_match(line, std::regex("\\s*end\\s*")) && !path.empty())
            path.pop_back();
        }
        std::string where;
        for (const auto &p : path)
          where += (where.empty() ? "" : "/") + p;
        message += " (subsection: '" + (where.empty() ? std::string("top level") : where) +
                   "'; 'frost --print-parameters' lists every entry.)";
      }
      throw InputError("Error in parameter file '" + source_name + "': " + message);
    }
  }


  void
  parse_parameter_file(dealii::ParameterHandler &prm, const std::string &filename, MPI_Comm comm)
  {
    const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(comm);

    // On rank 0: read the file; the pair holds (ok, text or error message).
    std::pair<bool, std::string> content{true, ""};
    if (rank == 0)
    {
      std::ifstream file(filename, std::ios::binary);
      if (!file)
        content = {false,
                   "Cannot open parameter file '" + filename +
                       "': it does not exist or is not readable. Give the path of a .prm file, "
                       "or run 'frost --print-parameters' for a template."};
      else
      {
        std::ostringstream buffer;
        buffer << file.rdbuf();
        content.second = buffer.str();
        try
        {
          parse_parameter_text(prm, content.second, filename);
        }
        catch (const InputError &e)
        {
          content = {false, e.what()};
        }
      }
    }

    content = dealii::Utilities::MPI::broadcast(comm, content, 0);
    if (!content.first)
      throw InputError(content.second);
    if (rank != 0)
      parse_parameter_text(prm, content.second, filename);
  }
} // namespace frost
