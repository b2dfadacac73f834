#include "dem/specimen/builder.h"

#include "common/errors.h"
#include "dem/specimen/geometry.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace torshear::dem
{
  namespace
  {
    std::string number(const double v)
    {
      std::ostringstream s;
      s.precision(6);
      s << v;
      return s.str();
    }

    unsigned int find_material(const DemParameters &p, const std::string &name)
    {
      for (unsigned int k = 0; k < p.materials.size(); ++k)
        if (p.materials[k].name == name)
          return k;
      throw InputError("'specimen/soil material' = '" + name +
                       "' is not a material of dem/materials.");
    }

    Centres cap_centres(const SpecimenParameters &s, const double z_bottom)
    {
      return cap_clump(s.cap_outer_radius, s.cap_inner_radius, s.cap_rings,
                       s.cap_discs, s.cap_sphere_diameter, s.cap_spacing,
                       z_bottom);
    }

    MembraneLayout membrane_layout(const SpecimenParameters &s, const double R)
    {
      // centres half a diameter outside the mould: the spheres touch r = R
      return membrane(R + 0.5 * s.membrane_diameter, s.membrane_height,
                      s.membrane_rings, s.membrane_per_ring,
                      s.membrane_diameter,
                      "specimen/phase 3/membrane spheres per ring");
    }

    std::uint64_t next_id(const ParticleArrays &p)
    {
      std::uint64_t m = 0;
      for (const auto id : p.id)
        m = std::max(m, id + 1);
      return m;
    }
  } // namespace

  const std::vector<std::string> &SpecimenBuilder::stage_names()
  {
    static const std::vector<std::string> names = {"phase1", "phase2_seating",
                                                   "phase2", "phase3"};
    return names;
  }

  unsigned int SpecimenBuilder::phase_of(const unsigned int stage)
  {
    return stage == 0 ? 1 : stage <= 2 ? 2 : 3;
  }

  unsigned int SpecimenBuilder::first_stage_of(const unsigned int phase)
  {
    return phase <= 1 ? 0 : phase == 2 ? 1 : 3;
  }

  SpecimenBuilder::SpecimenBuilder(const DemParameters &base,
                                   const SpecimenParameters &s)
    : base_(base)
    , s_(s)
  {
    if (base.cylinders.size() != 1)
      throw InputError(out_of_range_message(
        "dem/walls/number of cylinders", std::to_string(base.cylinders.size()),
        "-", "[1, 1]", "the specimen is prepared in one mould cylinder."));
    if (!base.motion_groups.empty())
      throw InputError(
        out_of_range_message("dem/motion/number of groups",
                             std::to_string(base.motion_groups.size()), "-",
                             "[0, 0]",
                             "the specimen driver sets the groups itself."));
    if (base.materials.size() + 2 > max_materials)
      throw InputError(out_of_range_message(
        "dem/materials/number of materials",
        std::to_string(base.materials.size()), "-",
        "[1, " + std::to_string(max_materials - 2) + "]",
        "the driver adds the cap and membrane materials."));
    radius_ = base.cylinders[0].wall.radius;
    soil_type_ = find_material(base, s.soil_material);
    if (base.particle_source == ParticleSource::insert &&
        base.insertion.material != s.soil_material)
      throw InputError(
        "'dem/particles/insertion/material' = '" + base.insertion.material +
        "' differs from 'specimen/soil material' = '" + s.soil_material + "'.");
    cap_type_ = base.materials.size();
    membrane_type_ = cap_type_ + 1;
    const double cap_reach = s.cap_outer_radius + 0.5 * s.cap_sphere_diameter;
    if (cap_reach >= radius_)
      throw InputError(out_of_range_message(
        "specimen/phase 2/cap outer radius", number(s.cap_outer_radius), "m",
        "(0, R - d/2) = (0, " + number(radius_ - 0.5 * s.cap_sphere_diameter) +
          ")",
        "the cap must fit inside the mould."));
    membrane_layout(s, radius_); // refuses overlapping membrane spheres
    s.validate();
  }

  double SpecimenBuilder::membrane_tributary_area() const
  {
    // the pressure acts on the soil surface r = R, not on the cylinder of
    // the sphere centres (docs/theory/specimen.md, eq. 9)
    return membrane_layout(s_, radius_).tributary_area * radius_ /
           (radius_ + 0.5 * s_.membrane_diameter);
  }

  double SpecimenBuilder::axial_load() const
  {
    return s_.confining_pressure * M_PI * radius_ * radius_;
  }

  double SpecimenBuilder::cap_bottom(const ParticleArrays &p) const
  {
    double z = 1.0e300;
    for (unsigned int i = 0; i < p.size(); ++i)
      if (p.type[i] == cap_type_)
        z = std::min(z, p.z[i] - p.radius[i]);
    return z;
  }

  DemParameters SpecimenBuilder::materials_for(const unsigned int stage) const
  {
    DemParameters p = base_;
    p.output_directory = base_.output_directory + "/" + stage_names()[stage];
    p.motion_groups.clear();
    if (stage == 0)
      return p;
    const Material soil = base_.materials[soil_type_];
    Material cap = soil;
    cap.name = "cap";
    const double d = s_.cap_sphere_diameter;
    const double n_cap = static_cast<double>(cap_centres(s_, 0.0).size());
    cap.density = s_.cap_mass / (n_cap * M_PI / 6.0 * d * d * d);
    // from the seating on: with frictionless soil the loaded cap keeps
    // sinking into a creeping packing and never comes to rest
    p.materials[soil_type_].friction = s_.test_friction;
    cap.friction = s_.test_friction;
    p.materials.push_back(cap);
    if (stage >= 3)
      {
        Material m = soil;
        m.name = "membrane";
        m.young_modulus = s_.membrane_young_modulus;
        m.density = s_.membrane_density;
        m.friction = 0.0;
        m.rolling_friction = 0.0;
        p.materials.push_back(m);
        p.cylinders.clear(); // the membrane takes over from the rigid wall
      }
    return p;
  }

  MotionGroup SpecimenBuilder::loaded_cap() const
  {
    MotionGroup g;
    g.kind = MotionGroup::Kind::rigid_body;
    g.translation_free = true;
    g.rotation_free = false;
    g.applied_force = -axial_load();
    return g;
  }

  SpecimenStage SpecimenBuilder::twist_stage(
    const ParticleArrays &confined,
    const std::vector<std::array<double, 3>> &schedule, const double end_time,
    const std::string &name) const
  {
    SpecimenStage st;
    st.parameters = materials_for(3); // materials and walls of phase 3
    st.name = name;
    st.title = "cyclic twist";
    st.initial = confined;
    st.parameters.output_directory = base_.output_directory + "/" + name;
    st.parameters.end_time = end_time;
    st.timing = {end_time, end_time};
    using Spec = DemParameters::MotionSpec;
    Spec body, base, membrane;
    body.motion = loaded_cap(); // the load is held
    body.motion.schedule = schedule;
    if (s_.cap_kind == CapKind::fe)
      {
        // the drive turns the clump through the elastic cap
        if (!(s_.fe_cap.torsional_stiffness > 0.0))
          throw InputError("'specimen/phase 2/cap' = fe: the FE cap's "
                           "torsional stiffness has not been solved "
                           "(coupling/torsion/fe_cap.h) before the twist.");
        body.motion.drive_stiffness = s_.fe_cap.torsional_stiffness;
      }
    base.motion.kind = MotionGroup::Kind::fixed;
    for (unsigned int i = 0; i < confined.size(); ++i)
      {
        if (confined.group[i] == 1)
          body.member_ids.push_back(confined.id[i]);
        else if (confined.group[i] == 2)
          base.member_ids.push_back(confined.id[i]);
        else if (confined.group[i] == 3)
          membrane.member_ids.push_back(confined.id[i]);
      }
    const bool fe = s_.membrane == MembraneKind::fe;
    if (body.member_ids.empty() || base.member_ids.empty() ||
        membrane.member_ids.empty() != fe)
      throw InputError(
        std::string("the state given to the twist is not a confined "
                    "specimen (cap, base and ") +
        (fe ? "no membrane spheres: 'membrane' = fe" :
              "membrane groups: 'membrane' = tethered") +
        "); start from the end checkpoint of phase 3 built with the same "
        "'specimen/phase 3/membrane'.");
    // the tether and servo of phase 3 (tethers referenced to the confined
    // positions); the FE membrane is the caller's coupled body
    membrane.motion.kind = MotionGroup::Kind::tethered;
    membrane.motion.tether_stiffness = s_.tether_stiffness;
    membrane.motion.radial_force =
      s_.confining_pressure * membrane_tributary_area();
    const double d = s_.membrane_diameter;
    const double m_sphere = s_.membrane_density * M_PI / 6.0 * d * d * d;
    membrane.motion.tether_damping = s_.membrane_damping_ratio * 2.0 *
                                     std::sqrt(s_.tether_stiffness * m_sphere);
    // the servo keeps running (holding it at its phase-3 value gave a
    // softer specimen and larger loops in the G1 run, docs/results.md); the
    // caller starts it from the value it reached in phase 3
    if (s_.membrane_servo_time > 0.0)
      {
        membrane.motion.target_contact_force =
          membrane.motion.radial_force *
          static_cast<double>(membrane.member_ids.size());
        membrane.motion.servo_time = s_.membrane_servo_time;
      }
    st.parameters.motion_groups = {body, base};
    if (!fe)
      st.parameters.motion_groups.push_back(membrane);
    return st;
  }

  SpecimenStage SpecimenBuilder::stage(const unsigned int k,
                                       const ParticleArrays &previous) const
  {
    SpecimenStage st;
    st.name = stage_names()[k];
    st.parameters = materials_for(k);
    if (k == 0)
      {
        st.title = "phase 1: deposition";
        st.timing = s_.deposition;
      }
    else if (k == 1)
      add_seating_cap(st, previous);
    else if (k == 2)
      add_glued_bands(st, previous);
    else
      add_membrane(st, previous);
    st.parameters.end_time = st.timing.max_time;
    return st;
  }

  void SpecimenBuilder::add_seating_cap(SpecimenStage &st,
                                        const ParticleArrays &previous) const
  {
    st.title = "phase 2: cap seating under the axial load";
    st.timing = s_.seating;
    st.initial = previous;
    double top = 0.0;
    for (unsigned int i = 0; i < previous.size(); ++i)
      top = std::max(top, previous.z[i] + previous.radius[i]);
    const auto c = cap_centres(s_, top + 0.1 * s_.cap_sphere_diameter);
    const std::uint64_t first = next_id(previous);
    const double rho = st.parameters.materials[cap_type_].density;
    for (std::size_t m = 0; m < c.size(); ++m)
      st.initial.add(first + m, c[m][0], c[m][1], c[m][2],
                     0.5 * s_.cap_sphere_diameter, rho,
                     static_cast<std::uint16_t>(cap_type_));
    DemParameters::MotionSpec cap;
    cap.motion.kind = MotionGroup::Kind::rigid_body;
    cap.motion.translation_free = true;
    cap.motion.rotation_free = false;
    cap.motion.applied_force = -axial_load();
    cap.motion.force_ramp_time = s_.load_ramp_time;
    cap.id_min = first;
    cap.id_max = first + c.size() - 1;
    st.parameters.motion_groups.push_back(cap);
  }

  void SpecimenBuilder::add_glued_bands(SpecimenStage &st,
                                        const ParticleArrays &previous) const
  {
    st.title = "phase 2: glued band under the axial load";
    st.timing = s_.gluing;
    st.initial = previous;
    const double h = cap_bottom(previous);
    DemParameters::MotionSpec body, base;
    body.motion = loaded_cap();
    base.motion.kind = MotionGroup::Kind::fixed;
    for (unsigned int i = 0; i < previous.size(); ++i)
      if (previous.type[i] == cap_type_ ||
          (previous.type[i] == soil_type_ &&
           previous.z[i] > (1.0 - s_.band_fraction) * h))
        body.member_ids.push_back(previous.id[i]);
      else if (previous.type[i] == soil_type_ &&
               previous.z[i] < s_.base_band_fraction * h)
        base.member_ids.push_back(previous.id[i]);
    st.parameters.motion_groups.push_back(body);
    if (!base.member_ids.empty())
      st.parameters.motion_groups.push_back(base);
  }

  double SpecimenBuilder::largest_soil_radius(const ParticleArrays &p) const
  {
    double r_soil = 0.0;
    for (unsigned int i = 0; i < p.size(); ++i)
      if (p.type[i] == soil_type_)
        r_soil = std::max(r_soil, p.radius[i]);
    return r_soil;
  }

  Centres
  SpecimenBuilder::wrapped_membrane(const ParticleArrays &previous) const
  {
    // placed on the specimen surface: inwards until touching, at most to
    // where the tether balances the inward force, and never deeper than the
    // largest soil radius (a pore)
    auto layout = membrane_layout(s_, radius_);
    Centres others;
    std::vector<double> radii;
    for (unsigned int i = 0; i < previous.size(); ++i)
      {
        others.push_back({{previous.x[i], previous.y[i], previous.z[i]}});
        radii.push_back(previous.radius[i]);
      }
    const double r_soil = largest_soil_radius(previous);
    const double f = s_.confining_pressure * membrane_tributary_area();
    const double limit = s_.tether_stiffness > 0.0 ?
                           std::min(f / s_.tether_stiffness, r_soil) :
                           r_soil;
    wrap_membrane(layout.centres, 0.5 * s_.membrane_diameter, others, radii,
                  limit);
    return layout.centres;
  }

  MotionGroup
  SpecimenBuilder::membrane_tether(const std::size_t n_tethered) const
  {
    MotionGroup tether;
    if (s_.membrane_servo_time > 0.0)
      {
        tether.target_contact_force =
          s_.confining_pressure * membrane_tributary_area() * n_tethered;
        tether.servo_time = s_.membrane_servo_time;
      }
    tether.kind = MotionGroup::Kind::tethered;
    tether.tether_stiffness = s_.tether_stiffness;
    tether.radial_force = s_.confining_pressure * membrane_tributary_area();
    const double d = s_.membrane_diameter;
    const double m_sphere = s_.membrane_density * M_PI / 6.0 * d * d * d;
    tether.tether_damping = s_.membrane_damping_ratio * 2.0 *
                            std::sqrt(s_.tether_stiffness * m_sphere);
    if (s_.tether_reference == TetherReference::cylinder)
      tether.tether_reference_radius = radius_ + 0.5 * d;
    return tether;
  }

  void SpecimenBuilder::add_membrane(SpecimenStage &st,
                                     const ParticleArrays &previous) const
  {
    st.title = "phase 3: membrane confinement, rigid wall removed";
    st.timing = s_.confinement;
    st.initial = previous;
    DemParameters::MotionSpec body, base, membrane;
    body.motion = loaded_cap();
    base.motion.kind = MotionGroup::Kind::fixed;
    for (unsigned int i = 0; i < previous.size(); ++i)
      if (previous.group[i] == 1)
        body.member_ids.push_back(previous.id[i]);
      else if (previous.group[i] == 2)
        base.member_ids.push_back(previous.id[i]);
    if (body.member_ids.empty())
      throw InputError("the state given to phase 3 has no cap (group 1); "
                       "start from the end checkpoint of phase 2.");
    if (s_.membrane == MembraneKind::fe)
      {
        // the FE membrane is a coupled body, attached by the driver's
        // caller (SpecimenRunOptions::attach_membrane)
        st.title = "phase 3: FE membrane confinement, rigid wall removed";
        st.parameters.motion_groups.push_back(body);
        if (!base.member_ids.empty())
          st.parameters.motion_groups.push_back(base);
        return;
      }
    const Centres centres = wrapped_membrane(previous);
    const std::uint64_t first = next_id(previous);
    for (std::size_t m = 0; m < centres.size(); ++m)
      st.initial.add(first + m, centres[m][0], centres[m][1], centres[m][2],
                     0.5 * s_.membrane_diameter, s_.membrane_density,
                     static_cast<std::uint16_t>(membrane_type_));
    // the membrane is sealed to the cap (the O-ring of the lab): the
    // spheres beside the cap move with it ('membrane seal' = cap), or also
    // those beside the glued band (= band, from the reach of the largest
    // soil sphere below the band limit, so that band spheres never drag
    // tethered membrane spheres down, at the price of no confinement beside
    // the band); the rest is tethered, also beside the fixed base band
    const double h = cap_bottom(previous);
    const double reach = largest_soil_radius(previous);
    const double seal = s_.membrane_seal == MembraneSeal::band ?
                          (1.0 - s_.band_fraction) * h - reach :
                          h;
    for (std::size_t m = 0; m < centres.size(); ++m)
      (centres[m][2] > seal ? body : membrane).member_ids.push_back(first + m);
    membrane.motion = membrane_tether(membrane.member_ids.size());
    st.parameters.motion_groups.push_back(body);
    if (!base.member_ids.empty())
      st.parameters.motion_groups.push_back(base);
    st.parameters.motion_groups.push_back(membrane);
  }
} // namespace torshear::dem
