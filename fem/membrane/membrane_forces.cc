// The explicit membrane kernel: internal and pressure forces from flat
// arrays, one pass over the cells, no deal.II object in the loop.
#include "fem/membrane/membrane_forces.h"

#include <cmath>

namespace torshear::fem
{
  namespace
  {
    struct QPoint
    {
      double F[9]; ///< deformation gradient (row-major)
      double E[9]; ///< Green-Lagrange strain
      double S[9]; ///< second Piola-Kirchhoff stress
    };

    void deformation_gradient(const MembraneKernelData &k, const unsigned int c,
                              const unsigned int q, const NodalVectors &x,
                              double *F)
    {
      const auto &g = k.gradient[c * k.q_per_cell + q];
      for (unsigned int i = 0; i < 9; ++i)
        F[i] = 0.0;
      for (unsigned int a = 0; a < 4; ++a)
        {
          const unsigned int n = k.cells[c][a];
          const double p[3] = {x.x[n], x.y[n], x.z[n]};
          for (unsigned int i = 0; i < 3; ++i)
            for (unsigned int j = 0; j < 3; ++j)
              F[3 * i + j] += p[i] * g[3 * a + j];
        }
    }

    void evaluate(const MembraneKernelData &k, const SvkMembraneMaterial &m,
                  const unsigned int c, const unsigned int q,
                  const NodalVectors &x, QPoint &s)
    {
      deformation_gradient(k, c, q, x, s.F);
      const double *n = &k.frame[c * k.q_per_cell + q][6];
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          {
            double cij = 0.0;
            for (unsigned int l = 0; l < 3; ++l)
              cij += s.F[3 * l + i] * s.F[3 * l + j];
            const double pij = (i == j ? 1.0 : 0.0) - n[i] * n[j];
            s.E[3 * i + j] = 0.5 * (cij - pij);
          }
      m.stress(s.E, n, s.S);
    }

    // a1 x a2 with a_i = F T_i: the deformed area vector per reference area
    void area_vector(const double *F, const double *frame, double *na)
    {
      double a[2][3];
      for (unsigned int t = 0; t < 2; ++t)
        for (unsigned int i = 0; i < 3; ++i)
          a[t][i] = F[3 * i] * frame[3 * t] + F[3 * i + 1] * frame[3 * t + 1] +
                    F[3 * i + 2] * frame[3 * t + 2];
      na[0] = a[0][1] * a[1][2] - a[0][2] * a[1][1];
      na[1] = a[0][2] * a[1][0] - a[0][0] * a[1][2];
      na[2] = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    }
  } // namespace

  void add_internal_forces(const MembraneKernelData &k,
                           const SvkMembraneMaterial &m, const NodalVectors &x,
                           NodalVectors &f)
  {
    QPoint s;
    const unsigned int n_cells = static_cast<unsigned int>(k.cells.size());
    for (unsigned int c = 0; c < n_cells; ++c)
      for (unsigned int q = 0; q < k.q_per_cell; ++q)
        {
          evaluate(k, m, c, q, x, s);
          const unsigned int iq = c * k.q_per_cell + q;
          double P[9]; // first Piola-Kirchhoff F S, times t JxW
          const double w = m.thickness * k.jxw[iq];
          for (unsigned int i = 0; i < 3; ++i)
            for (unsigned int j = 0; j < 3; ++j)
              P[3 * i + j] =
                w * (s.F[3 * i] * s.S[j] + s.F[3 * i + 1] * s.S[3 + j] +
                     s.F[3 * i + 2] * s.S[6 + j]);
          const auto &g = k.gradient[iq];
          for (unsigned int a = 0; a < 4; ++a)
            {
              const unsigned int n = k.cells[c][a];
              const double *ga = &g[3 * a];
              f.x[n] -= P[0] * ga[0] + P[1] * ga[1] + P[2] * ga[2];
              f.y[n] -= P[3] * ga[0] + P[4] * ga[1] + P[5] * ga[2];
              f.z[n] -= P[6] * ga[0] + P[7] * ga[1] + P[8] * ga[2];
            }
        }
  }

  void add_pressure_forces(const MembraneKernelData &k, const double pressure,
                           const NodalVectors &x, NodalVectors &f)
  {
    double F[9], na[3];
    const unsigned int n_cells = static_cast<unsigned int>(k.cells.size());
    for (unsigned int c = 0; c < n_cells; ++c)
      for (unsigned int q = 0; q < k.q_per_cell; ++q)
        {
          const unsigned int iq = c * k.q_per_cell + q;
          deformation_gradient(k, c, q, x, F);
          area_vector(F, k.frame[iq].data(), na);
          const double w = pressure * k.jxw[iq];
          for (unsigned int a = 0; a < 4; ++a)
            {
              const unsigned int n = k.cells[c][a];
              const double s = w * k.shape[iq][a];
              f.x[n] -= s * na[0];
              f.y[n] -= s * na[1];
              f.z[n] -= s * na[2];
            }
        }
  }

  std::vector<double> lumped_masses(const MembraneKernelData &k,
                                    const SvkMembraneMaterial &m)
  {
    std::vector<double> mass(k.n_nodes, 0.0);
    for (unsigned int c = 0; c < k.cells.size(); ++c)
      for (unsigned int q = 0; q < k.q_per_cell; ++q)
        {
          const unsigned int iq = c * k.q_per_cell + q;
          for (unsigned int a = 0; a < 4; ++a)
            mass[k.cells[c][a]] +=
              m.density * m.thickness * k.shape[iq][a] * k.jxw[iq];
        }
    return mass;
  }

  std::vector<CellMembraneForce>
  cell_membrane_forces(const MembraneKernelData &k,
                       const SvkMembraneMaterial &m, const NodalVectors &x)
  {
    std::vector<CellMembraneForce> out(k.cells.size(), {0.0, 0.0, 0.0});
    QPoint s;
    for (unsigned int c = 0; c < k.cells.size(); ++c)
      for (unsigned int q = 0; q < k.q_per_cell; ++q)
        {
          evaluate(k, m, c, q, x, s);
          const unsigned int iq = c * k.q_per_cell + q;
          double na[3];
          area_vector(s.F, k.frame[iq].data(), na);
          const double J =
            std::sqrt(na[0] * na[0] + na[1] * na[1] + na[2] * na[2]);
          // the deformed position of the point, for the cylindrical axes
          double p[3] = {0.0, 0.0, 0.0};
          for (unsigned int a = 0; a < 4; ++a)
            {
              const unsigned int n = k.cells[c][a];
              p[0] += k.shape[iq][a] * x.x[n];
              p[1] += k.shape[iq][a] * x.y[n];
            }
          const double r = std::hypot(p[0], p[1]);
          const double e_phi[3] = {-p[1] / r, p[0] / r, 0.0};
          const double e_z[3] = {0.0, 0.0, 1.0};
          // n = t/J F S F^T, projected: e_i . F S F^T . e_j
          auto project = [&](const double *u, const double *v) {
            double Fu[3] = {0, 0, 0}, Fv[3] = {0, 0, 0};
            for (unsigned int i = 0; i < 3; ++i)
              for (unsigned int j = 0; j < 3; ++j)
                {
                  Fu[j] += u[i] * s.F[3 * i + j];
                  Fv[j] += v[i] * s.F[3 * i + j];
                }
            double sum = 0.0;
            for (unsigned int i = 0; i < 3; ++i)
              for (unsigned int j = 0; j < 3; ++j)
                sum += Fu[i] * s.S[3 * i + j] * Fv[j];
            return m.thickness / J * sum / k.q_per_cell;
          };
          out[c].hoop += project(e_phi, e_phi);
          out[c].axial += project(e_z, e_z);
          out[c].shear += project(e_phi, e_z);
        }
    return out;
  }

  double enclosed_volume(const MembraneKernelData &k, const NodalVectors &x)
  {
    double volume = 0.0, F[9], na[3];
    for (unsigned int c = 0; c < k.cells.size(); ++c)
      for (unsigned int q = 0; q < k.q_per_cell; ++q)
        {
          const unsigned int iq = c * k.q_per_cell + q;
          deformation_gradient(k, c, q, x, F);
          area_vector(F, k.frame[iq].data(), na);
          double px = 0.0, py = 0.0;
          for (unsigned int a = 0; a < 4; ++a)
            {
              px += k.shape[iq][a] * x.x[k.cells[c][a]];
              py += k.shape[iq][a] * x.y[k.cells[c][a]];
            }
          volume += 0.5 * (px * na[0] + py * na[1]) * k.jxw[iq];
        }
    return volume;
  }

  double strain_energy(const MembraneKernelData &k,
                       const SvkMembraneMaterial &m, const NodalVectors &x)
  {
    double energy = 0.0;
    QPoint s;
    for (unsigned int c = 0; c < k.cells.size(); ++c)
      for (unsigned int q = 0; q < k.q_per_cell; ++q)
        {
          evaluate(k, m, c, q, x, s);
          double se = 0.0;
          for (unsigned int i = 0; i < 9; ++i)
            se += s.S[i] * s.E[i];
          energy += 0.5 * m.thickness * se * k.jxw[c * k.q_per_cell + q];
        }
    return energy;
  }
} // namespace torshear::fem
