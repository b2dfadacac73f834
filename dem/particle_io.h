#ifndef TORSHEAR_DEM_PARTICLE_IO_H
#define TORSHEAR_DEM_PARTICLE_IO_H

#include <string>

namespace torshear::dem
{
  struct ParticleArrays;
  class MaterialTable;

  /** Header of the particle CSV format (SI units). */
  inline constexpr const char *particle_csv_header =
    "x,y,z,vx,vy,vz,wx,wy,wz,radius,material";

  /**
   * @brief Reads particles from a CSV file with the header above; global
   * ids are the 0-based data row numbers. Throws InputError naming the
   * file and line for a missing file, a wrong header, a short row, a
   * non-numeric or non-finite value, a non-positive radius or an unknown
   * material. Nothing is added to p on error.
   */
  void read_particle_csv(const std::string &file_name,
                         const MaterialTable &materials, ParticleArrays &p);

  /**
   * @brief Writes the local particles, sorted by global id, in the same
   * columns; written to a temporary name and renamed.
   */
  void write_particle_csv(const std::string &file_name,
                          const MaterialTable &materials,
                          const ParticleArrays &p);
} // namespace torshear::dem

#endif
