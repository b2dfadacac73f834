#ifndef TORSHEAR_DEM_DEM_SNAPSHOT_H
#define TORSHEAR_DEM_DEM_SNAPSHOT_H

#include <string>
#include <utility>
#include <vector>

namespace torshear::dem
{
  class DemSolver;

  /**
   * @brief HDF5 snapshots of the particles and the contact network, one
   * dataset per field with a `units` attribute, each file written to a
   * temporary name and renamed; an XDMF index (`snapshots.xmf`) lists them
   * as a temporal collection so ParaView opens them directly.
   */
  class DemSnapshot
  {
  public:
    explicit DemSnapshot(const std::string &directory);

    /**
     * @brief On a restart from a checkpoint at time `restart_time` [s]:
     * takes over the snapshots of the directory's earlier run up to that
     * time (their numbers and index entries), removes the later ones (the
     * run writes them again), so that the numbering and snapshots.xmf
     * continue as if the run had not stopped.
     */
    DemSnapshot(const std::string &directory, double restart_time);

    /** @brief Writes snapshot_NNNNN.h5 and rewrites snapshots.xmf. */
    void write(const DemSolver &solver);

    unsigned int n_written() const
    {
      return static_cast<unsigned int>(entries_.size());
    }

  private:
    struct Entry
    {
      double time;
      std::string file;
      unsigned int n_particles, n_contacts;
    };
    void write_index() const;
    void take_over(double restart_time);

    std::string directory_;
    std::vector<Entry> entries_;
  };
} // namespace torshear::dem

#endif
