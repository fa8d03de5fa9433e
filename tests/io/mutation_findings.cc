// What the mutation campaigns of contrib/faults/mutate.py found (doc/extremes.md), kept as
// tests: each input is refused at start with exit status 1, exactly one line on stderr
// ('frost: error: ...', no deal.II banner about timers left running) and nothing written.
//   - prm seed 1, cases 652 and 712: a 'Material points/Region' that holds no point (the run
//     stopped at the probes, after the output directory was made);
//   - checkpoint seed 1: a rank file with its checksum and length repaired but its contents
//     malformed (the refusal came with deal.II's TimerOutput banner);
//   - packing: a state file, checksum repaired, with a grain position that is not finite or a
//     radius that is negative (was loaded and run);
//   - checkpoint seed 1 on two ranks, case 762: a header, checksum repaired, with a carriage
//     return in the scene's parameters, which the refusal quoted as it was (now \x0d).
#include <frost/dem/state_file.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <iostream>
#include <string>
#include <utility>

namespace
{
  namespace fs = std::filesystem;

  const std::string frost_bin = FROST_EXECUTABLE;

  /// A 2 x 2 grid of 16-grain RVEs, 10 steps, a checkpoint at step 5 in the binary format (whose
  /// framing the findings are about).
  std::string
  scene(const std::string &directory, const std::string &extra)
  {
    return "set Scene = mpm\n"
           "subsection Simulation control\n  set End time = 5e-3\n  set Time step = 5e-4\nend\n"
           "subsection Grid\n  set Upper corner = 1, 1\n  set Cells = 2, 2\nend\n"
           "subsection Material points\n  set Points per cell direction = 1\n"
           "  set Initial effective stress = -100e3, -100e3, 0\nend\n"
           "subsection Material\n  set Effective stress model = DEM RVE\nend\n"
           "subsection Mechanics\n  set Enabled = true\n"
           "  set Solid velocity = bottom: x = 0, y = 0; left: x = 0; right: x = 0\n"
           "  set Traction = top: 0, -100e3\nend\n"
           "subsection DEM RVE\n  subsection Packing\n    set Number of grains = 16\n  end\nend\n"
           "subsection Checkpoint\n  set Interval = 5\n  set Format = binary\nend\n"
           "subsection Output\n  set Directory = " +
           directory +
           "\n  set Overwrite = true\n  set Output interval = 0\n  set Progress = false\n"
           "  set Timer summary = false\nend\n" +
           extra;
  }

  /// Returns what the run wrote to stderr.
  std::string
  expect_refused(const std::string &label,
                 const std::string &prm_text,
                 const std::string &directory,
                 const bool         directory_existed)
  {
    const std::string prm = "finding.prm";
    std::ofstream(prm) << prm_text;
    std::size_t before = 0;
    if (fs::exists(directory))
      before = std::distance(fs::directory_iterator(directory), fs::directory_iterator());
    // stderr alone
    const auto r = frost_tests::run_command("{ " + frost_bin + " " + prm + " >/dev/null; }");
    std::cout << "[" << label << "] " << r.output;
    std::size_t lines = 0;
    for (const char c : r.output)
      lines += c == '\n';
    frost_tests::check(r.status == 1, label + ": exit status 1");
    frost_tests::check(lines == 1 && r.output.rfind("frost: error: ", 0) == 0,
                       label + ": exactly one line on stderr, the message");
    const bool exists = fs::exists(directory);
    const auto after =
        exists ? std::distance(fs::directory_iterator(directory), fs::directory_iterator()) : 0;
    frost_tests::check(exists == directory_existed && std::size_t(after) == before,
                       label + ": nothing written");
    return r.output;
  }

  std::uint64_t
  get_u64(const std::string &bytes, const std::size_t pos)
  {
    std::uint64_t v;
    std::memcpy(&v, bytes.data() + pos, sizeof(v));
    return v;
  }

  void
  put_u64(std::string &bytes, const std::size_t pos, const std::uint64_t v)
  {
    std::memcpy(bytes.data() + pos, &v, sizeof(v));
  }

  void
  write(const std::string &file, const std::string &bytes)
  {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  }
} // namespace


int
main()
{
  for (const char *d : {"finding-out", "finding-saved", "finding-good"})
    fs::remove_all(d);

  // A region without points.
  expect_refused("region without points",
                 scene("finding-out", "subsection Material points\n  set Region = y < -1.0\nend\n"),
                 "finding-out",
                 false);

  // A checkpoint whose rank file has 8 bytes more payload, with its length and checksum
  // repaired (the frame: magic 8, version 4, ranks 4, rank 4, step 8, length 8, payload,
  // FNV-1a 8).
  {
    std::ofstream("finding.prm") << scene("finding-good", "");
    const auto run = frost_tests::run_command(frost_bin + " finding.prm");
    frost_tests::check(run.status == 0, "the scene that writes the checkpoint runs");
    fs::copy("finding-good/checkpoint", "finding-saved");
    std::string       bytes = frost_tests::read_file("finding-saved/rank-0000.bin");
    const std::size_t head  = 8 + 3 * 4 + 2 * 8;
    bytes.insert(bytes.size() - 8, std::string(8, '\x5a'));
    put_u64(bytes, head - 8, get_u64(bytes, head - 8) + 8);
    put_u64(bytes, bytes.size() - 8, frost::dem::fnv1a(bytes.data(), bytes.size() - 8));
    write("finding-saved/rank-0000.bin", bytes);
    expect_refused("checkpoint with a malformed part",
                   scene("finding-good",
                         "subsection Checkpoint\n  set Restart from = "
                         "finding-saved\nend\n"),
                   "finding-good",
                   true);
  }

  // A checkpoint whose header (checksum repaired) has a carriage return in the scene's
  // parameters: the refusal quotes the entry, and must stay one line (checkpoint seed 1 on two
  // ranks, case 762: the terminal showed the line overwritten from its start).
  {
    fs::remove_all("finding-saved");
    fs::copy("finding-good/checkpoint", "finding-saved");
    std::string       bytes = frost_tests::read_file("finding-saved/header.bin");
    const std::string entry = "Where needed/Drive strain per increment = 1e-5";
    const std::size_t at    = bytes.find(entry);
    frost_tests::check(at != std::string::npos, "the header holds the scene's parameters");
    bytes[at + entry.size() - 2] = '\r';
    put_u64(bytes, bytes.size() - 8, frost::dem::fnv1a(bytes.data(), bytes.size() - 8));
    write("finding-saved/header.bin", bytes);
    const std::string message = expect_refused("checkpoint header with a control character",
                                               scene("finding-good",
                                                     "subsection Checkpoint\n  set Restart from = "
                                                     "finding-saved\nend\n"),
                                               "finding-good",
                                               true);
    frost_tests::check(message.find('\r') == std::string::npos &&
                           message.find("1e\\x0d5") != std::string::npos,
                       "checkpoint header with a control character: the message shows it as "
                       "\\x0d, not as a carriage return");
  }

  // Packing files, written with a valid checksum, with a value no run writes.
  {
    std::ofstream("finding-lab.prm")
        << "set Scene = rve laboratory\nsubsection RVE laboratory\n  set Test = none\n"
           "  set Snapshots = false\nend\nsubsection DEM RVE\n  subsection Packing\n"
           "    set Number of grains = 16\n    set Save packing to = packing.state\n  end\nend\n"
           "subsection Output\n  set Directory = finding-good\n  set Overwrite = true\n"
           "  set Progress = false\n  set Timer summary = false\nend\n";
    const auto run = frost_tests::run_command(frost_bin + " finding-lab.prm");
    frost_tests::check(run.status == 0, "the laboratory that writes the packing runs");
    const auto        packing = frost::dem::load_state("finding-good/packing.state");
    const std::string use =
        "subsection DEM RVE\n  subsection Packing\n    set Packing file = bad.state\n  end\nend\n";
    const std::pair<const char *, void (*)(frost::dem::RveState &)> mutations[] = {
        {"packing with a position that is not finite",
         [](frost::dem::RveState &p) { p.grains.sx[3] = std::nan(""); }},
        {"packing with a negative radius",
         [](frost::dem::RveState &p) { p.grains.r[5] = -p.grains.r[5]; }},
        {"packing with a folded cell", [](frost::dem::RveState &p) { p.cell.xx = -p.cell.xx; }}};
    for (const auto &[label, mutate] : mutations)
    {
      auto bad = packing;
      mutate(bad);
      frost::dem::save_state(bad, "bad.state");
      expect_refused(label, scene("finding-out", use), "finding-out", false);
    }
  }
  return 0;
}
