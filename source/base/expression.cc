#include <frost/base/expression.h>
#include <frost/base/input_error.h>

#include <deal.II/base/exceptions.h>

#include <cmath>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>

namespace frost
{
  template <int dim>
  std::string
  Expression<dim>::variables()
  {
    return dim == 2 ? "x,y,t" : "x,y,z,t";
  }


  template <int dim>
  Expression<dim>::Expression(const std::string &expr, const std::string &where)
      : expression(expr)
      , function(std::make_unique<dealii::FunctionParser<dim>>(1))
  {
    const std::map<std::string, double> constants{{"pi", M_PI}};
    std::string                         reason;
    // deal.II's muparser wrapper writes its own report to std::cerr (on every rank) before it
    // throws; silence it so the user sees the one message below.
    std::ostringstream silenced;
    std::streambuf    *cerr_buffer = std::cerr.rdbuf(silenced.rdbuf());
    try
    {
      function->initialize(variables(), expression, constants, /*time_dependent=*/true);
      // muparser reports unknown variables and some syntax errors only on evaluation.
      const double v = function->value(dealii::Point<dim>(), 0.0);
      (void)v;
    }
    catch (const dealii::ExceptionBase &e)
    {
      std::ostringstream info;
      e.print_info(info);
      reason = std::regex_replace(info.str(), std::regex("[ \t\r\n]+"), " ");
    }
    catch (const std::exception &e)
    {
      reason = e.what();
    }
    std::cerr.rdbuf(cerr_buffer);
    if (!reason.empty())
    {
      while (!reason.empty() && reason.back() == ' ')
        reason.pop_back();
      while (!reason.empty() && reason.front() == ' ')
        reason.erase(reason.begin());
      throw InputError("Invalid expression '" + expression + "' for entry '" + where +
                       "': " + reason + (reason.back() == '.' ? "" : ".") +
                       " Allowed: a muparser expression of " + variables() +
                       " and the constant pi.");
    }
  }


  template <int dim>
  double
  Expression<dim>::value(const dealii::Point<dim> &p, const double time) const
  {
    function->set_time(time);
    return function->value(p);
  }


  template class Expression<2>;
  template class Expression<3>;
} // namespace frost
