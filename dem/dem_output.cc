#include "dem/dem_output.h"

#include "common/errors.h"
#include "dem/dem_solver.h"
#include "dem/particle_io.h"
#include "dem/series_file.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <vector>

namespace torshear::dem
{
  DemOutput::DemOutput(const DemSolver &solver, const std::string &directory,
                       const bool restart)
    : directory_(directory)
  {
    std::error_code ec;
    std::filesystem::create_directories(directory_, ec);
    if (ec)
      throw InputError("cannot create the output directory '" + directory_ +
                       "': " + ec.message());
    open_series(
      energies_, directory_ + "/energies.csv",
      "# time [s], kinetic_translational [J], kinetic_rotational [J], elastic "
      "[J], gravitational [J], dissipated [J], total [J], contacts [-]\n"
      "time,kinetic_translational,kinetic_rotational,elastic,gravitational,"
      "dissipated,total,contacts\n",
      restart, solver.time());
    for (const auto id : solver.parameters().tracked_ids)
      {
        tracked_.push_back(std::make_unique<std::ofstream>());
        open_series(
          *tracked_.back(),
          directory_ + "/particle_" + std::to_string(id) + ".csv",
          "# particle " + std::to_string(id) +
            "; time [s], x,y,z [m], vx,vy,vz [m/s], wx,wy,wz [rad/s], "
            "fx,fy,fz [N]\ntime,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz\n",
          restart, solver.time());
      }
    start_ = last_print_ = std::chrono::steady_clock::now();
    start_step_ = solver.n_steps();
    start_time_ = solver.time();
  }

  void DemOutput::write_row(const DemSolver &solver)
  {
    const EnergyState e = solver.energies();
    energies_ << solver.time() << ',' << e.kinetic_translational << ','
              << e.kinetic_rotational << ',' << e.elastic << ','
              << e.gravitational << ',' << e.dissipated << ',' << e.total()
              << ',' << solver.last_tally().n_contacts << '\n';
    const auto &p = solver.particles();
    const auto &ids = solver.parameters().tracked_ids;
    for (std::size_t k = 0; k < ids.size(); ++k)
      {
        const unsigned int i = solver.index_of(ids[k]);
        *tracked_[k] << solver.time() << ',' << p.x[i] << ',' << p.y[i] << ','
                     << p.z[i] << ',' << p.vx[i] << ',' << p.vy[i] << ','
                     << p.vz[i] << ',' << p.wx[i] << ',' << p.wy[i] << ','
                     << p.wz[i] << ',' << p.fx[i] << ',' << p.fy[i] << ','
                     << p.fz[i] << '\n';
      }
  }

  void DemOutput::flush()
  {
    energies_.flush();
    for (auto &f : tracked_)
      f->flush();
  }

  void DemOutput::write_final(const DemSolver &solver) const
  {
    write_particle_csv(directory_ + "/final_state.csv", solver.materials(),
                       solver.particles());
  }

  void DemOutput::progress(const DemSolver &solver, const std::string &phase,
                           const double end_time, const double interval,
                           std::ostream &out)
  {
    const auto now = std::chrono::steady_clock::now();
    const double since_print =
      std::chrono::duration<double>(now - last_print_).count();
    const bool done = solver.time() >= end_time;
    if (since_print < interval && !done)
      return;
    last_print_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double steps = static_cast<double>(solver.n_steps() - start_step_);
    const double rate =
      elapsed > 0.0 ? steps * solver.particles().n_local / elapsed : 0.0;
    // of this run: from where it started (0, a restart, or the end of the
    // stage it continues) to end_time
    const double span = end_time - start_time_;
    const double fraction =
      span > 0.0 ? std::min(1.0, (solver.time() - start_time_) / span) : 1.0;
    const double eta =
      fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    char line[256];
    std::snprintf(line, sizeof line,
                  "[%s] t = %.6g s  %5.1f %%  %.3g particle-steps/s  "
                  "ETA %.0f s",
                  phase.c_str(), solver.time(), 100.0 * fraction, rate, eta);
    out << line << std::endl;
  }
} // namespace torshear::dem
