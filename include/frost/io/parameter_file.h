#pragma once

#include <deal.II/base/mpi.h>

#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace frost
{
  /**
   * Reads and parses a parameter file into @p prm, whose entries must already be declared.
   *
   * Rank 0 reads the file and parses it; the text (or the error message) is broadcast and the other
   * ranks parse the same text, so every rank holds the same values and an error is detected once.
   * On any error (missing or unreadable file, unknown subsection or entry, a value that does not
   * match its pattern, a malformed line) every rank throws the same frost::InputError whose message
   * names the file, the line, the entry and what is allowed.
   */
  void
  parse_parameter_file(dealii::ParameterHandler &prm, const std::string &filename, MPI_Comm comm);

  /**
   * Parses parameter text already in memory. @p source_name is used in messages.
   */
  void
  parse_parameter_text(dealii::ParameterHandler &prm,
                       const std::string        &text,
                       const std::string        &source_name);
} // namespace frost
