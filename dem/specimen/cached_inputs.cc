#include "dem/specimen/cached_inputs.h"

#include "common/errors.h"
#include "common/version.h"
#include "dem/dem_inputs_record.h"
#include "dem/dem_solver.h"

namespace torshear::dem
{
  namespace
  {
    void add_timing(InputsRecord &r, const std::string &path,
                    const StageTiming &t)
    {
      r.add(path + "/min time", t.min_time);
      r.add(path + "/max time", t.max_time);
    }

    void add_phase2(InputsRecord &r, const SpecimenParameters &s)
    {
      const std::string p = "specimen/phase 2/";
      r.add("specimen/confining pressure", s.confining_pressure);
      r.add("specimen/test friction", s.test_friction);
      r.add(p + "cap", keyword_of(cap_kind_keywords, s.cap_kind));
      if (s.cap_kind == CapKind::fe)
        {
          r.add(p + "fe cap/height", s.fe_cap.height);
          r.add(p + "fe cap/young modulus", s.fe_cap.young_modulus);
          r.add(p + "fe cap/poisson ratio", s.fe_cap.poisson_ratio);
          r.add(p + "fe cap/degree", s.fe_cap.degree);
          r.add(p + "fe cap/refinements", s.fe_cap.refinements);
        }
      r.add(p + "cap mass", s.cap_mass);
      r.add(p + "cap sphere diameter", s.cap_sphere_diameter);
      r.add(p + "cap outer radius", s.cap_outer_radius);
      r.add(p + "cap inner radius", s.cap_inner_radius);
      r.add(p + "cap rings", s.cap_rings);
      r.add(p + "cap discs", s.cap_discs);
      r.add(p + "cap spacing", s.cap_spacing);
      r.add(p + "load ramp time", s.load_ramp_time);
      r.add(p + "band fraction", s.band_fraction);
      r.add(p + "base band fraction", s.base_band_fraction);
      add_timing(r, p + "seating", s.seating);
      add_timing(r, p + "gluing", s.gluing);
    }

    /** The FE membrane's entries, recorded only when it is the membrane
     * (a tethered specimen does not depend on them). */
    void add_fe_membrane(InputsRecord &r, const FeMembraneInputs &m)
    {
      const std::string p = "specimen/phase 3/fe membrane/";
      r.add(p + "thickness", m.thickness);
      r.add(p + "young modulus", m.young_modulus);
      r.add(p + "poisson ratio", m.poisson_ratio);
      r.add(p + "density", m.density);
      r.add(p + "cells around", m.cells_around);
      r.add(p + "mass damping", m.mass_damping);
      r.add(p + "restitution", m.restitution);
      r.add(p + "substeps", m.substeps);
      r.add(p + "wrinkling",
            keyword_of(membrane_wrinkling_keywords, m.wrinkling));
      r.add(p + "contact", keyword_of(membrane_contact_keywords, m.contact));
    }

    void add_phase3(InputsRecord &r, const SpecimenParameters &s)
    {
      const std::string p = "specimen/phase 3/";
      r.add(p + "membrane rings", s.membrane_rings);
      r.add(p + "membrane spheres per ring", s.membrane_per_ring);
      r.add(p + "membrane sphere diameter", s.membrane_diameter);
      r.add(p + "membrane height", s.membrane_height);
      r.add(p + "membrane density", s.membrane_density);
      r.add(p + "membrane young modulus", s.membrane_young_modulus);
      r.add(p + "tether stiffness", s.tether_stiffness);
      r.add(p + "membrane damping ratio", s.membrane_damping_ratio);
      r.add(p + "tether reference",
            keyword_of(tether_reference_keywords, s.tether_reference));
      r.add(p + "membrane seal",
            keyword_of(membrane_seal_keywords, s.membrane_seal));
      r.add(p + "membrane servo time", s.membrane_servo_time);
      r.add(p + "membrane servo tolerance", s.membrane_servo_tolerance);
      // the kind only when it is not the study's tethered membrane, so that
      // a tethered specimen cached before the FE membrane existed is reused
      if (s.membrane == MembraneKind::fe)
        {
          r.add(p + "membrane", keyword_of(membrane_kind_keywords, s.membrane));
          add_fe_membrane(r, s.fe_membrane);
        }
      add_timing(r, p + "confinement", s.confinement);
    }
  } // namespace

  InputsRecord specimen_inputs_record(const DemParameters &dem,
                                      const SpecimenParameters &s,
                                      const unsigned int phase)
  {
    InputsRecord r = dem_inputs_record(dem);
    r.add("torshear/version", version());
    r.add("specimen/soil material", s.soil_material);
    r.add("specimen/rest speed", s.rest_speed);
    r.add("specimen/rest check interval", s.rest_check_interval);
    add_timing(r, "specimen/phase 1", s.deposition);
    if (phase >= 2)
      add_phase2(r, s);
    if (phase >= 3)
      add_phase3(r, s);
    return r;
  }

  InputsRecord twist_inputs_record(const DemParameters &dem,
                                   const SpecimenParameters &s,
                                   const TorsionTestParameters &t,
                                   const std::string &reused_specimen_record)
  {
    InputsRecord r;
    if (t.specimen_from.empty())
      r = specimen_inputs_record(dem, s, 3);
    else
      {
        r = dem_inputs_record(dem);
        r.add("torshear/version", version());
        r.add("torsional test/specimen from", t.specimen_from);
        r.add("torsional test/specimen from (inputs hash)",
              text_hash(reused_specimen_record));
      }
    const std::string p = "torsional test/";
    r.add(p + "amplitudes", t.amplitudes_percent);
    r.add(p + "cycles", t.cycles);
    r.add(p + "settle time", t.settle_time);
    r.add(p + "conditioning cycles", t.conditioning_cycles);
    r.add(p + "rest max time", t.rest_max_time);
    r.add(p + "rest drift tolerance", t.rest_drift_tolerance);
    r.add(p + "loading", keyword_of(loading_rule_keywords, t.loading));
    r.add(p + "period factor", t.period_factor);
    r.add(p + "G0 estimate", t.g0_estimate);
    r.add(p + "reference strain", t.reference_strain_percent);
    r.add(p + "study frequency", t.study_frequency);
    r.add(p + "representative radius", t.representative_radius);
    r.add(p + "record interval", t.record_interval);
    r.add(p + "torque samples per record", t.torque_samples);
    r.add(p + "profile strips", t.profile_strips);
    r.add(p + "strip membership",
          keyword_of(strip_membership_keywords, t.strip_membership));
    r.add(p + "strip outlier cut", t.strip_outlier_cut);
    r.add(p + "membrane tangential drag", t.membrane_tangential_drag);
    return r;
  }

  void require_same_inputs(const std::string &file,
                           const InputsRecord &requested,
                           const std::string &remedy)
  {
    const std::string text = read_checkpoint_inputs(file);
    if (text.empty())
      throw InputError("'" + file +
                       "' has no record of the inputs it was made from (an "
                       "earlier version wrote it), so its reuse cannot be "
                       "checked. " +
                       remedy);
    const auto d = differences(InputsRecord::parse(text, file), requested);
    if (!d.empty())
      throw InputError("'" + file + "' was made from other inputs; " +
                       std::to_string(d.size()) + " entr" +
                       (d.size() == 1 ? "y differs" : "ies differ") +
                       " (cached -> requested):\n" + describe(d) + remedy);
  }
} // namespace torshear::dem
