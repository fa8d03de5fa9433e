// The MPM step runs its point loops on threads (issue 18, item 7): the results must not depend on
// the number of threads. The quickstart (examples/quickstart) with a linear thermo-elastic law and
// 0.1 s of freezing: heat with phase change, hydraulics and mechanics, GIMP and APIC, 864 points
// (several tasks per loop), run on one thread and on two:
// - with exact sums (the default), probes.csv and the particle snapshot are byte-identical;
// - without them ('Grid/Rank-independent results = false', where the order of the terms matters
//   and the particle-to-grid sums stay on one thread), byte-identical as well.
#include <frost/scene/scene.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>
#include <deal.II/base/parameter_handler.h>

#include <filesystem>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <iostream>
#include <sstream>
#include <tbb/global_control.h>

namespace
{
  const std::string snapshot = "/particles_t=0.1.csv";

  /// Runs the scene on @p n_threads threads into @p directory; returns the threads TBB allows.
  int
  run(const std::string &directory, const unsigned int n_threads, const std::string &text)
  {
    dealii::MultithreadInfo::set_thread_limit(n_threads);
    const int available = static_cast<int>(
        tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
    dealii::ParameterHandler prm;
    prm.declare_entry("Scene", "mpm");
    frost::Scene<2>::declare_parameters(prm);
    prm.parse_input(std::string(FROST_SOURCE_DIR) + "/examples/quickstart/quickstart.prm");
    prm.parse_input_from_string(
        "subsection Simulation control\n  set End time = 0.1\nend\n"
        "subsection Material\n  set Effective stress model = linear thermo-elastic\nend\n"
        "subsection Output\n  set Directory = " +
        directory +
        "\n  set Output interval = 0\n  set Progress = false\n  set Timer summary = false\n"
        "  set Snapshot times = 0.1\nend\n" +
        text);
    std::ostringstream log;
    auto              *previous = std::cout.rdbuf(log.rdbuf());
    frost::Scene<2>(prm, MPI_COMM_WORLD).run();
    std::cout.rdbuf(previous);
    return available;
  }

  bool
  same(const std::string &a, const std::string &b, const std::string &file)
  {
    const std::string x = frost_tests::read_file(a + file);
    return x.size() > 1000 && x == frost_tests::read_file(b + file);
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const char *dir : {"one", "two", "plain_one", "plain_two"})
    std::filesystem::remove_all(dir);
  const std::string plain = "subsection Grid\n  set Rank-independent results = false\nend\n";

  const int one = run("one", 1, "");
  const int two = run("two", 2, "");
  run("plain_one", 1, plain);
  run("plain_two", 2, plain);
  frost_tests::check(one == 1 && two == 2, "the runs had 1 and 2 threads");
  frost_tests::check(same("one", "two", "/probes.csv") && same("one", "two", snapshot),
                     "exact sums: probes.csv and the snapshot of 1 and 2 threads are "
                     "byte-identical");
  frost_tests::check(same("plain_one", "plain_two", "/probes.csv") &&
                         same("plain_one", "plain_two", snapshot),
                     "without exact sums: probes.csv and the snapshot of 1 and 2 threads are "
                     "byte-identical");
  return frost_tests::finish();
}
