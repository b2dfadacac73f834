#include "coupling/torsion/fe_cap.h"

#include "fem/elastic_torsion_3d.h"

#include <cmath>

namespace torshear::coupling
{
  FeCapStiffness fe_cap_stiffness(const dem::FeCapInputs &cap,
                                  const double radius)
  {
    const double g = cap.young_modulus / (2.0 * (1.0 + cap.poisson_ratio));
    const double theta = 1.0e-3; // linear: any angle gives the same K
    const auto r =
      fem::elastic_torsion_3d(radius, cap.height, g, cap.poisson_ratio, theta,
                              cap.degree, cap.refinements, MPI_COMM_SELF);
    FeCapStiffness k;
    k.stiffness = r.torque / theta;
    k.analytic = g * M_PI * std::pow(radius, 4) / 2.0 / cap.height;
    k.n_dofs = r.n_dofs;
    return k;
  }

  dem::SpecimenParameters with_fe_cap(const dem::SpecimenParameters &specimen,
                                      const double radius, std::ostream &log)
  {
    dem::SpecimenParameters s = specimen;
    if (s.cap_kind != dem::CapKind::fe)
      return s;
    const FeCapStiffness k = fe_cap_stiffness(s.fe_cap, radius);
    s.fe_cap.torsional_stiffness = k.stiffness;
    log << "FE cap: R = " << radius << " m, height " << s.fe_cap.height
        << " m, E = " << s.fe_cap.young_modulus
        << " Pa, nu = " << s.fe_cap.poisson_ratio << "; " << k.n_dofs
        << " dofs; torsional stiffness " << k.stiffness
        << " N m/rad (G J / L = " << k.analytic << " N m/rad)" << std::endl;
    return s;
  }
} // namespace torshear::coupling
