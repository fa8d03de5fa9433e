// Frost's own test support: checks that print a stable line and count failures, and a helper to
// run a command and capture what it prints. Every test prints what it checks with a fixed number
// of significant digits, so the output diff is stable, and exits non-zero if a check failed.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace frost_tests
{
  inline int &
  n_failures()
  {
    static int n = 0;
    return n;
  }

  /// @p value with @p digits significant digits, in scientific notation.
  inline std::string
  sig(const double value, const int digits = 6)
  {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "%.*e", digits - 1, value);
    return buffer;
  }

  /// Prints "OK: what" or "FAILED: what" and counts a failure.
  inline bool
  check(const bool ok, const std::string &what)
  {
    std::cout << (ok ? "OK: " : "FAILED: ") << what << std::endl;
    if (!ok)
      ++n_failures();
    return ok;
  }

  /// Checks |value - expected| <= tolerance * max(|expected|, floor) and prints both values
  /// rounded to @p digits significant digits.
  inline bool
  check_close(const std::string &what,
              const double       value,
              const double       expected,
              const double       tolerance,
              const double       floor  = 0.0,
              const int          digits = 6)
  {
    const double       scale = std::max(std::abs(expected), floor);
    const bool         ok = std::isfinite(value) && std::abs(value - expected) <= tolerance * scale;
    std::ostringstream s;
    s << what << " = " << sig(value, digits) << " (expected " << sig(expected, digits)
      << ", relative tolerance " << sig(tolerance, 2) << ")";
    return check(ok, s.str());
  }

  /// The exit status of a test: 0 if every check passed.
  inline int
  finish()
  {
    if (n_failures() > 0)
      std::cout << n_failures() << " check(s) FAILED" << std::endl;
    return n_failures() > 0 ? 1 : 0;
  }

  struct CommandResult
  {
    int         status = -1; ///< exit status of the command
    std::string output;      ///< what it printed on stdout and stderr
  };

  /// Runs @p command through the shell, stderr merged into stdout.
  inline CommandResult
  run_command(const std::string &command)
  {
    CommandResult result;
    FILE         *pipe = popen((command + " 2>&1").c_str(), "r");
    if (pipe == nullptr)
      return result;
    std::array<char, 4096> buffer;
    size_t                 n;
    while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
      result.output.append(buffer.data(), n);
    const int status = pclose(pipe);
    result.status    = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
  }

  /// The bytes of @p file (empty if it cannot be read), for byte-wise comparisons of outputs.
  inline std::string
  read_file(const std::string &file)
  {
    std::ifstream      in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  /// Flips one bit of byte @p at of @p file in place: a corrupted file of the same size.
  inline void
  flip_byte(const std::string &file, const std::uintmax_t at)
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(at);
    char c = 0;
    f.read(&c, 1);
    c ^= 0x10;
    f.seekp(at);
    f.write(&c, 1);
  }
} // namespace frost_tests
