// The specimen's FE membrane on the DEM specimen (specimen_membrane.h).
#include "coupling/exchange/specimen_membrane.h"

#include "common/errors.h"
#include "fem/membrane/membrane_mesh.h"

#include <algorithm>
#include <cmath>

namespace torshear::coupling
{
  namespace
  {
    const char *const geometry_key = "fe membrane geometry";

    /** The DEM steps per membrane step: the input, or (0: adaptive, from
     * here on) half the most its stable step allows. */
    unsigned int membrane_substeps(const dem::FeMembraneInputs &in,
                                   const fem::ExplicitMembrane &m,
                                   const double dt)
    {
      if (in.substeps > 0)
        return in.substeps;
      return std::max(1u, static_cast<unsigned int>(
                            std::floor(0.5 * m.stable_time_step() / dt)));
    }

    fem::ExplicitMembrane make_membrane(const dem::FeMembraneInputs &in,
                                        const SpecimenMembraneGeometry &g,
                                        const double pressure,
                                        dealii::Triangulation<2, 3> &tria)
    {
      fem::CylinderSurface c;
      c.radius = g.radius;
      c.z_bottom = g.z_bottom;
      c.height = g.height;
      c.n_around = g.n_around;
      c.n_along = g.n_along;
      fem::make_cylinder_surface(c, tria);
      auto material =
        fem::SvkMembraneMaterial::from(in.young_modulus, in.poisson_ratio,
                                       in.thickness, in.density);
      material.wrinkling =
        in.wrinkling == dem::MembraneWrinkling::tension_field ?
          fem::Wrinkling::tension_field :
          fem::Wrinkling::none;
      fem::ExplicitMembrane m(fem::make_kernel_data(tria), material);
      const double row = g.height / g.n_along;
      const double base = g.z_bottom + 0.5 * row, seal = g.seal - 1e-9 * row;
      m.hold(0, fem::NodeHold::sealed, [=](double z) { return z < base; });
      m.hold(1, fem::NodeHold::sealed, [=](double z) { return z >= seal; });
      m.set_pressure(pressure);
      m.set_mass_damping(in.mass_damping);
      return m;
    }
    /** The node penalty's condition: no cell wider than the smallest
     * grain's radius (a grain slips between the four nodes of a cell of
     * width a stretched by lambda once a lambda / sqrt(2) > r). */
    void check_cells(const dem::SpecimenBuilder &b,
                     const SpecimenMembraneGeometry &g,
                     const dem::ParticleArrays &p)
    {
      double smallest = 1e300;
      for (unsigned int i = 0; i < p.size(); ++i)
        if (p.type[i] == b.soil_type())
          smallest = std::min(smallest, p.radius[i]);
      const double around = 2.0 * M_PI * g.radius / g.n_around;
      const double cell = std::max(around, g.height / g.n_along);
      if (cell <= smallest)
        return;
      const unsigned int least =
        static_cast<unsigned int>(std::ceil(2.0 * M_PI * g.radius / smallest));
      throw InputError(out_of_range_message(
        "specimen/phase 3/fe membrane/cells around", std::to_string(g.n_around),
        "-", "[" + std::to_string(least) + ", 4096]",
        "with 'contact' = node penalty no cell may be wider than the "
        "smallest grain's radius (" +
          std::to_string(smallest) +
          " m), or a grain could slip between "
          "nodes; the cells are " +
          std::to_string(cell) + " m wide."));
    }
  } // namespace

  SpecimenMembraneGeometry
  SpecimenMembraneGeometry::of(const dem::SpecimenBuilder &builder,
                               const dem::ParticleArrays &p)
  {
    SpecimenMembraneGeometry g;
    g.radius = builder.radius();
    double bottom = 1e300, top = -1e300;
    for (unsigned int i = 0; i < p.size(); ++i)
      {
        bottom = std::min(bottom, p.z[i] - p.radius[i]);
        if (p.group[i] == 1)
          top = std::max(top, p.z[i] + p.radius[i]);
      }
    if (top < bottom)
      throw InputError("the FE membrane needs the cap (group 1) in the state "
                       "it is put on: start from the end of phase 2.");
    g.z_bottom = std::max(0.0, bottom);
    g.height = top - g.z_bottom;
    g.seal = builder.cap_bottom(p);
    g.n_around = builder.specimen().fe_membrane.cells_around;
    const double cell = 2.0 * M_PI * g.radius / g.n_around;
    g.n_along =
      std::max(2u, static_cast<unsigned int>(std::lround(g.height / cell)));
    return g;
  }

  std::vector<double> SpecimenMembraneGeometry::to_state() const
  {
    return {radius, z_bottom, height, seal, double(n_around), double(n_along)};
  }

  SpecimenMembraneGeometry
  SpecimenMembraneGeometry::from_state(const std::vector<double> &s)
  {
    if (s.size() != 6 || !(s[0] > 0.0 && s[2] > 0.0 && s[4] >= 3.0 &&
                           s[4] <= 4096.0 && s[5] >= 1.0 && s[5] <= 1e5))
      throw InputError("the FE membrane geometry in the checkpoint is not one "
                       "(6 numbers: R > 0, z, H > 0, seal, cells around in "
                       "[3, 4096], along in [1, 1e5]): a damaged checkpoint.");
    SpecimenMembraneGeometry g;
    g.radius = s[0];
    g.z_bottom = s[1];
    g.height = s[2];
    g.seal = s[3];
    g.n_around = static_cast<unsigned int>(s[4]);
    g.n_along = static_cast<unsigned int>(s[5]);
    return g;
  }

  std::shared_ptr<FeMembraneBody>
  attach_specimen_membrane(const dem::SpecimenBuilder &builder,
                           const dem::ParticleArrays &start,
                           dem::DemSolver &solver)
  {
    const auto &sp = builder.specimen();
    if (sp.membrane != dem::MembraneKind::fe)
      return nullptr;
    const auto saved = solver.loaded_state(geometry_key);
    const auto g = saved.empty() ?
                     SpecimenMembraneGeometry::of(builder, start) :
                     SpecimenMembraneGeometry::from_state(saved);
    dealii::Triangulation<2, 3> mesh;
    auto m = make_membrane(sp.fe_membrane, g, sp.confining_pressure, mesh);
    const unsigned int substeps =
      membrane_substeps(sp.fe_membrane, m, solver.time_step());
    const bool node_penalty =
      sp.fe_membrane.contact == dem::MembraneContactLaw::node_penalty;
    if (node_penalty)
      check_cells(builder, g, start);
    const auto &soil = solver.parameters().materials[builder.soil_type()];
    auto body = std::make_shared<FeMembraneBody>(
      std::move(m),
      membrane_contact_modulus(soil.young_modulus, soil.poisson_ratio,
                               sp.fe_membrane.young_modulus,
                               sp.fe_membrane.poisson_ratio),
      solver.parameters().skin, sp.fe_membrane.restitution, substeps);
    if (node_penalty)
      {
        // k_a = E_m / t; A_n = m_n / (rho t)
        const auto &in = sp.fe_membrane;
        std::vector<double> area(body->membrane().mass());
        for (auto &a : area)
          a /= in.density * in.thickness;
        body->contact().use_node_penalty(in.young_modulus / in.thickness,
                                         std::move(area), 0.5 * in.thickness);
      }
    const dem::DemSolver *s = &solver;
    body->follow_cap([s](double) {
      const auto &cap = s->motion_groups()[0];
      fem::RingMotion r;
      r.angle = cap.body_angle;
      r.shift = {{0.0, 0.0, cap.z_offset}};
      return r;
    });
    body->react_on_group(1);
    body->adapt_substeps(sp.fe_membrane.substeps == 0);
    body->enable_snapshots(mesh);
    solver.attach(body); // (its state from the checkpoint, if loaded)
    solver.attach_state(geometry_key, [g] { return g.to_state(); });
    return body;
  }

  dem::AttachMembrane specimen_membrane_model()
  {
    return [](const dem::SpecimenBuilder &b, const dem::ParticleArrays &start,
              dem::DemSolver &solver) {
      attach_specimen_membrane(b, start, solver);
    };
  }
} // namespace torshear::coupling
