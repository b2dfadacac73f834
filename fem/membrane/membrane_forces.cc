// The explicit membrane kernel: internal and pressure forces from flat
// arrays, one pass over the cells, no deal.II object in the loop.
#include "fem/membrane/membrane_forces.h"

#include <cmath>

namespace torshear::fem
{
  namespace
  {
    // The kinematics of one quadrature point in the reference tangent
    // basis T1, T2 (docs/theory/membrane.md, eq. 2): the deformed tangents
    // a_alpha = F T_alpha = sum_a x_a G_a,alpha, the Green-Lagrange strain
    // E_ab = (a_a . a_b - delta_ab) / 2 and the stress S_ab.
    struct QPoint
    {
      double a[2][3];
      double E[3]; ///< E_11, E_22, E_12
      double S[3]; ///< S_11, S_22, S_12
    };

    void tangents(const MembraneKernelData &k, const unsigned int c,
                  const unsigned int iq, const NodalVectors &x, QPoint &s)
    {
      const auto &g = k.gradient[iq];
      for (unsigned int t = 0; t < 2; ++t)
        s.a[t][0] = s.a[t][1] = s.a[t][2] = 0.0;
      for (unsigned int a = 0; a < 4; ++a)
        {
          const unsigned int n = k.cells[c][a];
          const double px = x.x[n], py = x.y[n], pz = x.z[n];
          for (unsigned int t = 0; t < 2; ++t)
            {
              const double w = g[2 * a + t];
              s.a[t][0] += w * px;
              s.a[t][1] += w * py;
              s.a[t][2] += w * pz;
            }
        }
    }

    double dot(const double *u, const double *v)
    {
      return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    }

    void evaluate(const MembraneKernelData &k, const SvkMembraneMaterial &m,
                  const unsigned int c, const unsigned int iq,
                  const NodalVectors &x, QPoint &s)
    {
      tangents(k, c, iq, x, s);
      s.E[0] = 0.5 * (dot(s.a[0], s.a[0]) - 1.0);
      s.E[1] = 0.5 * (dot(s.a[1], s.a[1]) - 1.0);
      s.E[2] = 0.5 * dot(s.a[0], s.a[1]);
      m.stress(s.E, s.S);
    }

    // a1 x a2: the deformed area vector per reference area
    void area_vector(const QPoint &s, double *na)
    {
      const double *u = s.a[0], *v = s.a[1];
      na[0] = u[1] * v[2] - u[2] * v[1];
      na[1] = u[2] * v[0] - u[0] * v[2];
      na[2] = u[0] * v[1] - u[1] * v[0];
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
          const unsigned int iq = c * k.q_per_cell + q;
          evaluate(k, m, c, iq, x, s);
          // f_a -= t JxW sum_ab S_ab G_a,b a_a (P g_a in the tangent basis)
          const double w = m.thickness * k.jxw[iq];
          const auto &g = k.gradient[iq];
          for (unsigned int a = 0; a < 4; ++a)
            {
              const double g1 = g[2 * a], g2 = g[2 * a + 1];
              const double c1 = w * (s.S[0] * g1 + s.S[2] * g2),
                           c2 = w * (s.S[2] * g1 + s.S[1] * g2);
              const unsigned int n = k.cells[c][a];
              f.x[n] -= c1 * s.a[0][0] + c2 * s.a[1][0];
              f.y[n] -= c1 * s.a[0][1] + c2 * s.a[1][1];
              f.z[n] -= c1 * s.a[0][2] + c2 * s.a[1][2];
            }
        }
  }

  void add_pressure_forces(const MembraneKernelData &k, const double pressure,
                           const NodalVectors &x, NodalVectors &f)
  {
    QPoint s;
    double na[3];
    const unsigned int n_cells = static_cast<unsigned int>(k.cells.size());
    for (unsigned int c = 0; c < n_cells; ++c)
      for (unsigned int q = 0; q < k.q_per_cell; ++q)
        {
          const unsigned int iq = c * k.q_per_cell + q;
          tangents(k, c, iq, x, s);
          area_vector(s, na);
          const double w = pressure * k.jxw[iq];
          for (unsigned int a = 0; a < 4; ++a)
            {
              const unsigned int n = k.cells[c][a];
              const double sa = w * k.shape[iq][a];
              f.x[n] -= sa * na[0];
              f.y[n] -= sa * na[1];
              f.z[n] -= sa * na[2];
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
          const unsigned int iq = c * k.q_per_cell + q;
          evaluate(k, m, c, iq, x, s);
          double na[3];
          area_vector(s, na);
          const double J = std::sqrt(dot(na, na));
          double px = 0.0, py = 0.0; // the deformed point, for the axes
          for (unsigned int a = 0; a < 4; ++a)
            {
              px += k.shape[iq][a] * x.x[k.cells[c][a]];
              py += k.shape[iq][a] * x.y[k.cells[c][a]];
            }
          const double r = std::hypot(px, py);
          const double e_phi[3] = {-py / r, px / r, 0.0},
                       e_z[3] = {0.0, 0.0, 1.0};
          // n = t/J sum_ab S_ab a_a (x) a_b, projected on u and v
          auto project = [&](const double *u, const double *v) {
            const double u1 = dot(u, s.a[0]), u2 = dot(u, s.a[1]),
                         v1 = dot(v, s.a[0]), v2 = dot(v, s.a[1]);
            const double sum = s.S[0] * u1 * v1 + s.S[1] * u2 * v2 +
                               s.S[2] * (u1 * v2 + u2 * v1);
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
    double volume = 0.0, na[3];
    QPoint s;
    for (unsigned int c = 0; c < k.cells.size(); ++c)
      for (unsigned int q = 0; q < k.q_per_cell; ++q)
        {
          const unsigned int iq = c * k.q_per_cell + q;
          tangents(k, c, iq, x, s);
          area_vector(s, na);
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
          const unsigned int iq = c * k.q_per_cell + q;
          evaluate(k, m, c, iq, x, s);
          const double se =
            s.S[0] * s.E[0] + s.S[1] * s.E[1] + 2.0 * s.S[2] * s.E[2];
          energy += 0.5 * m.thickness * se * k.jxw[iq];
        }
    return energy;
  }
} // namespace torshear::fem
