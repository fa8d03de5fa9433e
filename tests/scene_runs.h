// Scenes run inside a test, from parameter text: the scene's log (which holds wall times) kept
// out of the compared output, the refusal of bad input checked, and an example's parameter file
// read as a scene's text.
#pragma once

#include <frost/base/input_error.h>
#include <frost/scene/scene.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <frost_test_paths.h>
#include <frost_tests.h>
#include <iostream>
#include <sstream>
#include <string>

namespace frost_tests
{
  /// Runs the 2D scene of @p text on @p comm; returns what it printed instead of printing it.
  inline std::string
  run_scene(const std::string &text, MPI_Comm comm)
  {
    dealii::ParameterHandler prm;
    frost::Scene<2>::declare_parameters(prm);
    prm.parse_input_from_string(text);
    std::ostringstream log;
    auto              *previous = std::cout.rdbuf(log.rdbuf());
    try
    {
      frost::Scene<2>(prm, comm).run();
    }
    catch (...)
    {
      std::cout.rdbuf(previous);
      throw;
    }
    std::cout.rdbuf(previous);
    return log.str();
  }

  /// The first line of @p log that starts with @p prefix, without its newline ("" if none).
  inline std::string
  line_starting(const std::string &log, const std::string &prefix)
  {
    const auto at = log.find(prefix);
    return at == std::string::npos ? std::string() : log.substr(at, log.find('\n', at) - at);
  }

  /// @p text without its 'set Scene' line, which belongs to the executable.
  inline std::string
  without_scene_line(std::string text)
  {
    const auto scene = text.find("set Scene");
    if (scene != std::string::npos)
      text.erase(scene, text.find('\n', scene) + 1 - scene);
    return text;
  }

  /// The text of examples/@p file without its 'set Scene' line.
  inline std::string
  example_scene(const std::string &file)
  {
    return without_scene_line(read_file(std::string(FROST_SOURCE_DIR) + "/examples/" + file));
  }

  /// Runs @p text expecting a frost::InputError whose message contains @p reason; rank 0 prints
  /// the message and checks it.
  inline void
  expect_scene_refused(const std::string &text,
                       const std::string &reason,
                       const std::string &what,
                       MPI_Comm           comm)
  {
    std::string message;
    try
    {
      run_scene(text, comm);
    }
    catch (const frost::InputError &e)
    {
      message = e.what();
    }
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
    {
      std::cout << "Message: " << message << std::endl;
      check(message.find(reason) != std::string::npos, what + " is refused (" + reason + ")");
    }
  }
} // namespace frost_tests
