#pragma once

#include <deal.II/base/function_parser.h>

#include <memory>
#include <string>

namespace frost
{
  /**
   * A scalar muparser expression of the coordinates and time (x, y, t in 2D; x, y, z, t in 3D),
   * as used for boundary values, sources and initial fields. The constant pi is defined.
   *
   * The expression is checked when it is parsed: a syntax error or an unknown variable gives a
   * frost::InputError naming the entry, the expression and what is allowed.
   */
  template <int dim>
  class Expression
  {
  public:
    /// The variable names for this dimension, e.g. "x,y,t".
    static std::string
    variables();

    /// Parses @p expression; @p where names the entry for messages, e.g. "Initial conditions/T".
    Expression(const std::string &expression, const std::string &where);

    double
    value(const dealii::Point<dim> &p, const double time) const;

    const std::string &
    text() const
    {
      return expression;
    }

  private:
    std::string                                  expression;
    std::unique_ptr<dealii::FunctionParser<dim>> function;
  };
} // namespace frost
