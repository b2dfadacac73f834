#ifndef TORSHEAR_DEM_CONTACT_TALLY_H
#define TORSHEAR_DEM_CONTACT_TALLY_H

#include <cstdint>

namespace torshear::dem
{
  /** @brief Sums over the contacts of one force evaluation. */
  struct ContactTally
  {
    double elastic_energy = 0.0;      ///< stored in contacts [J]
    double dissipated_energy = 0.0;   ///< dissipated during the step [J]
    std::uint64_t n_contacts = 0;     ///< touching pairs [-]
    double worst_overlap_ratio = 0.0; ///< max delta / min(r_i, r_j) [-]
    std::uint32_t worst_i = 0, worst_j = 0;

    void add(const ContactTally &o)
    {
      elastic_energy += o.elastic_energy;
      dissipated_energy += o.dissipated_energy;
      n_contacts += o.n_contacts;
      if (o.worst_overlap_ratio > worst_overlap_ratio)
        {
          worst_overlap_ratio = o.worst_overlap_ratio;
          worst_i = o.worst_i;
          worst_j = o.worst_j;
        }
    }
  };
} // namespace torshear::dem

#endif
