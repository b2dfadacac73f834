// Every reader fed mutated inputs from a fixed seed (docs/verification/
// fuzzing.md): .prm files through the check of torshear prm-check, the
// particle CSV, the lab data CSV, the series CSV of torshear loops (read and
// analysed), and the checkpoint HDF5 (bytes damaged, datasets removed,
// resized or retyped). Built with ASan and UBSan: any sanitizer report
// aborts the run. Each input must be read or rejected with an InputError
// that names the file, a line or an entry; anything else (another
// exception, a PhysicsError, a crash, more than 30 s) is a defect, and
// nothing may be left beside the input. Prints the counts; exit 1 on any
// defect.
// usage: fuzz_readers SOURCE_DIR WORK_DIR [N_PRM N_CSV N_H5]
#include "fuzz_harness.h"
#include "fuzz_seeds.h"
#include "hdf5_mutator.h"
#include "mutator.h"

#include "apps/case_check.h"
#include "common/file_checksum.h"
#include "coupling/analysis/hysteresis_loops.h"
#include "coupling/analysis/lab_data.h"
#include "dem/dem_solver.h"
#include "dem/particle_io.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>

using namespace torshear;
namespace fs = std::filesystem;

// HDF5 (not instrumented) asks malloc for absurd sizes when it reads the
// metadata of a damaged file, and handles the null it gets back; under ASan
// that request would abort the run instead, so malloc returns null as it
// does without ASan. Every other report still aborts.
extern "C" const char *__asan_default_options()
{
  return "allocator_may_return_null=1";
}

// HDF5 leaks a block of its own when it gives up on a damaged file; leaks
// from inside libhdf5 are not this project's (every other leak is reported).
extern "C" const char *__lsan_default_suppressions()
{
  return "leak:libhdf5\n";
}

namespace
{
  /** Text inputs: `n` mutations of the seeds, round robin. */
  void fuzz_text(fuzz::Harness &h, const std::string &reader,
                 const std::vector<fuzz::Seed> &seeds, const unsigned int n,
                 const std::uint64_t seed,
                 const std::function<void(const std::string &)> &read)
  {
    const auto placed = [](const fuzz::Seed &s, const std::string &text) {
      return s.directory.empty() ? text :
                                   fuzz::absolute_paths(text, s.directory);
    };
    for (const auto &s : seeds)
      h.require_read(reader, s.file_name, placed(s, s.text), read);
    fuzz::TextMutator m(seed);
    for (unsigned int k = 0; k < n; ++k)
      {
        const auto &s = seeds[k % seeds.size()];
        h.feed(reader, s.file_name, placed(s, m.mutate(s.text)), read);
      }
  }

  void fuzz_checkpoint(fuzz::Harness &h, const fuzz::CheckpointSeed &c,
                       const unsigned int n)
  {
    std::mt19937_64 rng(4);
    const auto read = [&c](const std::string &file) {
      dem::read_checkpoint_inputs(file);
      dem::read_checkpoint_motion_states(file);
      dem::ParticleArrays p;
      double t = 0.0;
      dem::read_checkpoint_particles(file, p, t);
      dem::DemSolver solver(c.parameters, &c.particles);
      solver.load_checkpoint(file);
    };
    h.require_read("checkpoint", "checkpoint.h5", c.bytes, read);
    // the structure is damaged by a writer (HDF5 on the file without its
    // checksum trailer, then checksummed again): a well-formed file with
    // wrong datasets, which the readers' own checks must refuse
    const std::size_t t = file_checksum::trailer_size;
    if (c.bytes.size() < t ||
        c.bytes.compare(c.bytes.size() - t, 15, "torshear crc32 ") != 0)
      throw std::runtime_error("the checkpoint seed has no checksum trailer");
    const std::string bare = c.bytes.substr(0, c.bytes.size() - t);
    for (unsigned int k = 0; k < n; ++k)
      if (k % 3 == 1) // the structure: datasets removed, resized, retyped
        h.feed_prepared(
          "checkpoint", "checkpoint.h5", bare,
          [&rng](const std::string &f) {
            const std::string what = fuzz::damage_structure(f, rng);
            file_checksum::append(f);
            return what;
          },
          read);
      else if (k % 3 == 2) // bytes flipped anywhere, trailer included:
        // refused by the checksum before HDF5 parses the file (HDF5 1.10.8
        // reads past a heap buffer on a flipped byte of an object header,
        // H5Aexists -> H5O__msg_iterate_real, found by this driver)
        h.feed("checkpoint", "checkpoint.h5", fuzz::flip_bytes(c.bytes, rng),
               read);
      else
        h.feed("checkpoint", "checkpoint.h5",
               fuzz::truncate_bytes(c.bytes, rng), read);
  }
} // namespace

int main(int argc, char **argv)
{
  if (argc < 3)
    {
      std::cerr << "usage: fuzz_readers SOURCE_DIR WORK_DIR [N_PRM N_CSV N_H5]"
                << std::endl;
      return 2;
    }
  const std::string source = argv[1], work = argv[2];
  const unsigned int n_prm = argc > 3 ? std::atoi(argv[3]) : 3000;
  const unsigned int n_csv = argc > 4 ? std::atoi(argv[4]) : 2000;
  const unsigned int n_h5 = argc > 5 ? std::atoi(argv[5]) : 1500;
  fuzz::Harness h(work);

  fuzz_text(h, "prm-check", fuzz::prm_seeds(source), n_prm, 1,
            [](const std::string &f) { apps::check_case_file(f); });
  const dem::MaterialTable materials = fuzz::seed_materials();
  fuzz_text(h, "particle CSV", fuzz::particle_seeds(source), n_csv, 2,
            [&materials](const std::string &f) {
              dem::ParticleArrays p;
              dem::read_particle_csv(f, materials, p);
            });
  fuzz_text(h, "lab data CSV", fuzz::lab_seeds(source), n_csv, 3,
            [](const std::string &f) { coupling::load_lab_tests(f); });
  fuzz_text(h, "loops series CSV", {fuzz::loop_seed()}, n_csv, 5,
            [](const std::string &f) {
              coupling::analyse_loops(coupling::read_loop_csv(f));
            });
  fuzz_checkpoint(h, fuzz::checkpoint_seed(work), n_h5);
  const int status = h.report(std::cout);
  std::cout << std::flush;
  return status;
}
