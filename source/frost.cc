// The frost executable: reads a parameter file, builds the scene it describes and runs it.
#include <frost/base/input_error.h>
#include <frost/io/hdf5_file.h>
#include <frost/io/parameter_file.h>
#include <frost/io/parameter_reference.h>
#include <frost/scene/rve_laboratory.h>
#include <frost/scene/scene.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <iostream>
#include <new>
#include <string>

namespace
{
  constexpr int dim = 2;

  void
  print_usage(std::ostream &out)
  {
    out << "Usage: frost FILE.prm           run the scene described by FILE.prm\n"
           "       frost --validate FILE.prm only parse and check FILE.prm\n"
           "       frost --print-parameters [prm|markdown]\n"
           "                                 write every parameter with its default, what it\n"
           "                                 allows and its documentation (prm: a valid\n"
           "                                 parameter file; markdown: the reference page)\n"
           "       frost --help              this text\n";
  }

  /// A message as one printable line: a line break or tab becomes a space, any other control
  /// character (a carriage return of a file edited elsewhere, a byte of a damaged checkpoint that
  /// a message quotes) is written as \xNN, so that the terminal shows what the file holds.
  std::string
  one_line(const char *message)
  {
    std::string out;
    for (const char *c = message; *c != '\0'; ++c)
    {
      const auto b = static_cast<unsigned char>(*c);
      if (b == '\n' || b == '\t')
        out += ' ';
      else if (b < 0x20 || b == 0x7f)
      {
        const char hex[] = "0123456789abcdef";
        out += "\\x";
        out += hex[b >> 4];
        out += hex[b & 15];
      }
      else
        out += *c;
    }
    out.erase(out.find_last_not_of(' ') + 1);
    return out;
  }
} // namespace


int
main(int argc, char **argv)
{
  // Threads: deal.II divides the cores of a node among its MPI processes (the RVE pool runs on
  // them; one rank on two cores uses both).
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, dealii::numbers::invalid_unsigned_int);
  // Destroyed before mpi: HDF5 closes what a failed write left open while MPI is still up.
  struct Hdf5Closer
  {
    ~Hdf5Closer() { frost::hdf5::close_library(); }
  } hdf5_closer;
  const MPI_Comm comm    = MPI_COMM_WORLD;
  const bool     is_root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;

  try
  {
    const std::string first = argc > 1 ? argv[1] : "";
    if (argc == 2 && (first == "--help" || first == "-h"))
    {
      if (is_root)
        print_usage(std::cout);
      return 0;
    }

    dealii::ParameterHandler prm;
    prm.declare_entry("Scene",
                      "mpm",
                      dealii::Patterns::Selection("mpm|rve laboratory"),
                      "What the file describes: an MPM scene on a background grid (mpm), or "
                      "element tests of one DEM RVE (rve laboratory).");
    frost::Scene<dim>::declare_parameters(prm);
    frost::RveLaboratory::declare_parameters(prm);

    if ((argc == 2 || argc == 3) && first == "--print-parameters")
    {
      const std::string format = argc == 3 ? argv[2] : "prm";
      if (format != "prm" && format != "markdown")
        throw frost::InputError("Unknown format '" + format +
                                "' for --print-parameters; allowed: prm, markdown.");
      if (is_root)
        frost::print_parameter_reference(prm,
                                         std::cout,
                                         format == "prm" ? frost::ReferenceFormat::prm
                                                         : frost::ReferenceFormat::markdown);
      return 0;
    }

    std::string filename;
    bool        validate_only = false;
    if (argc == 3 && first == "--validate")
    {
      filename      = argv[2];
      validate_only = true;
    }
    else if (argc == 2 && !first.empty() && first[0] != '-')
      filename = first;
    else
    {
      if (is_root)
      {
        std::cerr << "frost: error: invalid command line.\n";
        print_usage(std::cerr);
      }
      return 1;
    }

    frost::parse_parameter_file(prm, filename, comm);
    const auto run_or_validate = [&](auto &scene)
    {
      if (!validate_only)
        scene.run();
      else if (is_root)
        std::cout << filename << ": valid\n";
    };
    if (prm.get("Scene") == "rve laboratory")
    {
      frost::RveLaboratory laboratory(prm, comm);
      run_or_validate(laboratory);
    }
    else
    {
      frost::Scene<dim> scene(prm, comm);
      run_or_validate(scene);
    }
  }
  catch (const frost::InputError &e)
  {
    if (is_root)
      std::cerr << "frost: error: " << one_line(e.what()) << std::endl;
    return 1;
  }
  catch (const frost::RunStopped &e)
  {
    if (is_root)
      std::cerr << "frost: stopped: " << one_line(e.what()) << std::endl;
    return e.exit_code;
  }
  catch (const frost::WriteError &e)
  {
    // Thrown on every rank (what rank 0 alone writes is checked collectively).
    if (is_root)
      std::cerr << "frost: stopped: " << one_line(e.what()) << "." << std::endl;
    return 5;
  }
  catch (const std::bad_alloc &)
  {
    std::cerr << "frost: stopped: out of memory on rank "
              << dealii::Utilities::MPI::this_mpi_process(comm)
              << ". Use fewer cells, points or grains per rank, or more ranks." << std::endl;
    if (dealii::Utilities::MPI::n_mpi_processes(comm) > 1)
      MPI_Abort(comm, 6);
    return 6;
  }
  catch (const std::exception &e)
  {
    std::cerr << "frost: internal error on rank " << dealii::Utilities::MPI::this_mpi_process(comm)
              << ": " << one_line(e.what()) << std::endl;
    MPI_Abort(comm, 2);
  }
  return 0;
}
