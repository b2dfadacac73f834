#include "dem/specimen/state.h"

#include "dem/dem_solver.h"
#include "dem/specimen/builder.h"
#include "dem/specimen/measurement.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace torshear::dem
{
  namespace
  {
    bool escaped(const ParticleArrays &p, const unsigned int i,
                 const double escape_radius)
    {
      return escape_radius > 0.0 &&
             p.x[i] * p.x[i] + p.y[i] * p.y[i] > escape_radius * escape_radius;
    }
  } // namespace

  EscapedGrains escaped_grains(const DemSolver &solver,
                               const double escape_radius)
  {
    const auto &p = solver.particles();
    EscapedGrains e;
    for (unsigned int i = 0; i < p.n_local; ++i)
      if (p.group[i] == 0)
        {
          ++e.of;
          if (!escaped(p, i, escape_radius))
            continue;
          if (e.count == 0)
            e.first_id = p.id[i];
          ++e.count;
        }
    return e;
  }

  double rms_speed(const DemSolver &solver, const double escape_radius)
  {
    const auto &p = solver.particles();
    const auto &groups = solver.motion_groups();
    double sum = 0.0;
    unsigned int n = 0;
    for (unsigned int i = 0; i < p.n_local; ++i)
      {
        if (p.group[i] == 0 && !escaped(p, i, escape_radius))
          {
            sum += p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
            ++n;
          }
      }
    for (const auto &g : groups)
      if (g.kind == MotionGroup::Kind::rigid_body)
        {
          sum += g.z_velocity * g.z_velocity;
          ++n;
        }
    return n > 0 ? std::sqrt(sum / n) : 0.0;
  }

  double rigid_body_imbalance(const DemSolver &solver)
  {
    double worst = 0.0;
    for (const auto &g : solver.motion_groups())
      if (g.kind == MotionGroup::Kind::rigid_body && g.translation_free)
        {
          const double scale = std::max(std::abs(g.applied_force), 1e-30);
          worst = std::max(worst, std::abs(g.body_force) / scale);
        }
    return worst;
  }

  double membrane_servo_error(const DemSolver &solver)
  {
    double worst = 0.0;
    for (const auto &g : solver.motion_groups())
      if (g.kind == MotionGroup::Kind::tethered && g.target_contact_force > 0.0)
        worst = std::max(
          worst, std::abs(g.last_contact_force / g.target_contact_force - 1.0));
    return worst;
  }

  namespace
  {
    /** Soil spheres only (the stress of cap and membrane spheres is not the
     *  soil's), with their solid volume and top. */
    ParticleArrays soil_only(const ParticleArrays &all, const unsigned int soil,
                             double &solid, double &top)
    {
      ParticleArrays p;
      solid = 0.0;
      top = 0.0;
      for (unsigned int i = 0; i < all.n_local; ++i)
        if (all.type[i] == soil)
          {
            p.add(all.id[i], all.x[i], all.y[i], all.z[i], all.radius[i], 1.0,
                  all.type[i]);
            solid += 4.0 / 3.0 * M_PI * std::pow(all.radius[i], 3);
            top = std::max(top, all.z[i] + all.radius[i]);
          }
      return p;
    }

    /** Void ratio of the cylinder slab 0.2 H - 0.8 H, particles by centre. */
    double core_void_ratio(const ParticleArrays &p, const double area,
                           const double height)
    {
      double v = 0.0;
      for (unsigned int i = 0; i < p.size(); ++i)
        if (p.z[i] >= 0.2 * height && p.z[i] < 0.8 * height)
          v += 4.0 / 3.0 * M_PI * std::pow(p.radius[i], 3);
      return area * 0.6 * height / v - 1.0;
    }

    /** A flag per particle id: 1 where @p pick(i) holds. */
    template <typename Pick>
    std::vector<unsigned char> flag_by_id(const ParticleArrays &all,
                                          const std::size_t n_ids, Pick pick)
    {
      std::vector<unsigned char> flag(n_ids, 0);
      for (unsigned int i = 0; i < all.n_local; ++i)
        flag[all.id[i]] = pick(i);
      return flag;
    }

    /** Vertical contact force on the rigid body (motion group 1 from phase
     *  2 on), split into membrane and soil partners. */
    void add_cap_forces(const DemSolver &solver, const SpecimenBuilder &builder,
                        const std::vector<ContactRecord> &contacts,
                        const std::size_t n_ids, SpecimenSummary &s)
    {
      const auto &all = solver.particles();
      const auto &groups = solver.motion_groups();
      const auto in_body = flag_by_id(all, n_ids, [&](unsigned int i) {
        return all.group[i] > 0 &&
               groups[all.group[i] - 1].kind == MotionGroup::Kind::rigid_body;
      });
      const auto is_membrane = flag_by_id(all, n_ids, [&](unsigned int i) {
        return all.type[i] == builder.membrane_type();
      });
      for (const auto &c : contacts)
        {
          const bool bi = in_body[c.id_i], bj = in_body[c.id_j];
          if (bi == bj)
            continue;
          const double fz = bi ? c.fz : -c.fz; // on the body
          const std::uint64_t other = bi ? c.id_j : c.id_i;
          (is_membrane[other] ? s.cap_force_membrane : s.cap_force_soil) += fz;
        }
      // the FE membrane's contacts with the cap and band and its seal
      for (const auto &body : solver.coupled_bodies())
        s.cap_force_membrane += body->axial_force_on_group(1);
    }

    /** The confinement as the soil feels it: outward radial contact force
     *  on the tethered membrane spheres, split by partner. */
    void add_membrane_forces(const DemSolver &solver,
                             const SpecimenBuilder &builder,
                             const std::vector<ContactRecord> &contacts,
                             const std::vector<unsigned char> &is_soil,
                             SpecimenSummary &s)
    {
      std::vector<unsigned char> tethered(is_soil.size(), 0);
      std::size_t n_tethered = 0;
      for (const auto &g : solver.motion_groups())
        if (g.kind == MotionGroup::Kind::tethered)
          for (const auto id : g.member_ids)
            {
              tethered[id] = 1;
              ++n_tethered;
            }
      for (const auto &c : contacts)
        for (int side = 0; side < 2; ++side)
          {
            const std::uint64_t me = side == 0 ? c.id_i : c.id_j;
            const std::uint64_t other = side == 0 ? c.id_j : c.id_i;
            if (!tethered[me])
              continue;
            const double x = side == 0 ? c.xi : c.xj,
                         y = side == 0 ? c.yi : c.yj;
            const double h = std::hypot(x, y);
            if (h == 0.0)
              continue;
            const double sign = side == 0 ? 1.0 : -1.0; // force on me
            const double fr = sign * (c.fx * x + c.fy * y) / h;
            (is_soil[other] ? s.membrane_force_soil :
                              s.membrane_force_membrane) += fr;
          }
      if (n_tethered > 0)
        s.lateral_pressure = s.membrane_force_soil /
                             (builder.membrane_tributary_area() * n_tethered);
    }

    /** Love-Weber stress and void ratio per horizontal strip; the sums take
     *  every contact of a particle, walls (the base plane) included. */
    void add_strips(const DemSolver &solver, const ParticleArrays &p,
                    std::vector<ContactRecord> with_walls, const double radius,
                    const double slice, const unsigned int n_strips,
                    SpecimenSummary &s)
    {
      for (const auto &c : solver.wall_contact_forces())
        with_walls.push_back(c);
      const auto boxes = slice_strips(radius, slice, 0.0, s.height, n_strips);
      double sum = 0.0;
      for (const auto &b : boxes)
        {
          const auto sigma = local_stress(p, with_walls, b);
          s.strips.z_mid.push_back(0.5 * (b.lo[2] + b.hi[2]));
          s.strips.mean_stress.push_back(mean_stress(sigma));
          s.strips.sigma_xx.push_back(-sigma[0]);
          s.strips.sigma_zz.push_back(-sigma[8]);
          s.strips.void_ratio.push_back(void_ratio(p, b));
          unsigned int n = 0;
          for (unsigned int i = 0; i < p.size(); ++i)
            n += b.contains(p.x[i], p.y[i], p.z[i]);
          s.strips.n_particles.push_back(n);
          sum += s.strips.mean_stress.back();
        }
      s.strip_mean_stress = boxes.empty() ? 0.0 : sum / boxes.size();
    }
  } // namespace

  SpecimenSummary summarize_specimen(const DemSolver &solver,
                                     const SpecimenBuilder &builder,
                                     const double slice,
                                     const unsigned int n_strips)
  {
    const auto &all = solver.particles();
    const unsigned int soil = builder.soil_type();
    double solid = 0.0, top = 0.0;
    const ParticleArrays p = soil_only(all, soil, solid, top);
    SpecimenSummary s;
    s.n_soil = p.size();
    const double R = builder.radius(), area = M_PI * R * R;
    const double cap = builder.cap_bottom(all);
    s.height = cap < 1.0e299 ? cap : top;
    s.void_ratio = area * s.height / solid - 1.0;
    s.void_ratio_core = core_void_ratio(p, area, s.height);
    s.rms_speed = rms_speed(solver, escape_radius_factor * R);
    const auto contacts = solver.contact_forces();
    std::uint64_t max_id = 0;
    for (const auto id : all.id)
      max_id = std::max(max_id, id);
    const auto is_soil = flag_by_id(all, max_id + 1, [&](unsigned int i) {
      return all.type[i] == soil;
    });
    std::vector<ContactRecord> soil_soil;
    for (const auto &c : contacts)
      if (is_soil[c.id_i] && is_soil[c.id_j])
        soil_soil.push_back(c);
    s.coordination = coordination_number(soil_soil, s.n_soil);
    add_cap_forces(solver, builder, contacts, is_soil.size(), s);
    add_membrane_forces(solver, builder, contacts, is_soil, s);
    add_strips(solver, p, contacts, R, slice, n_strips, s);
    return s;
  }

  std::string strips_csv(const StripProfile &s)
  {
    std::ostringstream o;
    o.precision(6);
    o << "# strip,z_mid [m],mean_stress [Pa],sigma_xx [Pa],sigma_zz [Pa],"
         "void_ratio [-],particles [-]\n"
      << "strip,z_mid,mean_stress,sigma_xx,sigma_zz,void_ratio,particles\n";
    for (std::size_t k = 0; k < s.z_mid.size(); ++k)
      o << k << ',' << s.z_mid[k] << ',' << s.mean_stress[k] << ','
        << s.sigma_xx[k] << ',' << s.sigma_zz[k] << ',' << s.void_ratio[k]
        << ',' << s.n_particles[k] << '\n';
    return o.str();
  }
} // namespace torshear::dem
