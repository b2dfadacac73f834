#ifndef TORSHEAR_DEM_DEM_OUTPUT_H
#define TORSHEAR_DEM_DEM_OUTPUT_H

#include <chrono>
#include <fstream>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace torshear::dem
{
  class DemSolver;

  /**
   * @brief Writes a DEM run's files (energies.csv, particle_<id>.csv,
   * final_state.csv) and prints progress lines with an ETA.
   */
  class DemOutput
  {
  public:
    /**
     * @brief Creates the directory and opens the time series files. On a
     * restart the existing series are kept up to the solver's time (rows
     * written after the checkpoint are dropped) and appended to.
     */
    DemOutput(const DemSolver &solver, const std::string &directory,
              bool restart = false);

    /** @brief Appends one row to every time series. */
    void write_row(const DemSolver &solver);

    /** @brief Flushes the time series (before every checkpoint). */
    void flush();

    /** @brief Writes the final state CSV (temporary name, renamed). */
    void write_final(const DemSolver &solver) const;

    /**
     * @brief Prints "phase, simulated time, fraction, particle-steps/s,
     * ETA" when at least `interval` wall seconds passed since the last line.
     */
    void progress(const DemSolver &solver, const std::string &phase,
                  double end_time, double interval, std::ostream &out);

    const std::string &directory() const { return directory_; }

  private:
    std::string directory_;
    std::ofstream energies_;
    std::vector<std::unique_ptr<std::ofstream>> tracked_;
    std::chrono::steady_clock::time_point start_, last_print_;
    unsigned long start_step_ = 0;
    double start_time_ = 0.0; ///< simulated time when this output began [s]
  };
} // namespace torshear::dem

#endif
