#include "coupling/torsion/torsion_run.h"

#include "common/errors.h"
#include "coupling/exchange/specimen_membrane.h"
#include "coupling/torsion/continuum_alongside.h"
#include "coupling/torsion/fe_cap.h"
#include "coupling/torsion/profile_lockin.h"
#include "coupling/torsion/profile_report.h"
#include "coupling/torsion/settle_check.h"
#include "coupling/torsion/torsion_results.h"
#include "dem/dem_output.h"
#include "dem/dem_solver.h"
#include "dem/specimen/builder.h"
#include "dem/specimen/cached_inputs.h"
#include "dem/specimen/driver.h"
#include "dem/specimen/rest.h"
#include "dem/specimen/stage_record.h"
#include "dem/specimen/torsion_test.h"
#include "dem/stepping_loop.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

namespace torshear::coupling
{
  namespace
  {
    const std::string twist_remedy =
      "Run the twist again without --resume and --analyse, or change the "
      "entries back.";

    namespace fs = std::filesystem;

    /** The state a twist starts from and its schedule. */
    struct TwistStart
    {
      dem::ParticleArrays confined;
      double t_confined = 0.0, height = 0.0, bulk_density = 0.0, d_mean = 0.0;
      unsigned int n_soil = 0;
      std::vector<dem::TwistSegment> segments;
    };

    /**
     * PhysicsError (exit 3) if a stage of the specimen in `dir` ended
     * without coming to rest (its stage.csv), unless `accept`, which the
     * log then states.
     */
    void require_rested(const std::string &dir, const bool accept,
                        std::ostream &log)
    {
      const dem::SpecimenEnd e = dem::specimen_end(dir);
      if (!e.found || e.at_rest)
        return;
      std::ostringstream m;
      m << "the specimen in " << dir << " did not come to rest: its " << e.stage
        << " ended at t = " << e.time << " s with an rms speed of "
        << e.rms_speed << " m/s";
      if (accept)
        {
          log << "warning: " << m.str()
              << "; twisted anyway (--accept-not-at-rest)\n";
          return;
        }
      throw PhysicsError(m.str() +
                         ". A twist of a moving specimen is not the soil's "
                         "response. Build it again with more time for that "
                         "stage, or pass --accept-not-at-rest to twist it "
                         "anyway.");
    }

    /**
     * The specimen's end state, built once (a finished build is reused) or
     * the one of another case ('specimen from', same specimen section):
     * its directory and its end checkpoint.
     */
    std::pair<std::string, std::string>
    ensure_specimen(const dem::DemParameters &base,
                    const dem::SpecimenParameters &sp,
                    const dem::TorsionTestParameters &tp,
                    const std::string &parameters_text, std::ostream &log)
    {
      const std::string specimen_dir =
        tp.specimen_from.empty() ? base.output_directory : tp.specimen_from;
      const std::string specimen =
        specimen_dir + "/" +
        fs::path(dem::specimen_checkpoint(base)).filename().string();
      if (!tp.specimen_from.empty() && !fs::exists(specimen))
        throw InputError("'torsional test/specimen from' = '" +
                         tp.specimen_from + "': " + specimen +
                         " does not exist; build it with "
                         "torshear specimen or torshear run on its case.");
      if (!fs::exists(specimen))
        {
          dem::SpecimenRunOptions o;
          o.resume = true;
          o.parameters_text = parameters_text;
          o.accept_not_at_rest = tp.accept_not_at_rest;
          o.attach_membrane = specimen_membrane_model();
          dem::run_specimen(base, sp, o, log);
        }
      else if (tp.specimen_from.empty())
        {
          dem::require_same_inputs(
            specimen, dem::specimen_inputs_record(base, sp),
            "Rerun with --rebuild to build it again, or name its directory "
            "in 'torsional test/specimen from' to twist it as it is.");
          log << "specimen: " << specimen << " (built before from the same "
              << "inputs; --rebuild builds it again)\n";
        }
      else
        log << "specimen: " << specimen << " ('specimen from', reused as "
            << "it is)\n";
      require_rested(specimen_dir, tp.accept_not_at_rest, log);
      return {specimen_dir, specimen};
    }

    /**
     * The schedule from the geometry of the state the test starts from; the
     * test continues the specimen's clock (its contact history, loads and
     * servo are taken over from the checkpoint): times are shifted by the
     * end time of phase 3 (or of the rest).
     */
    TwistStart twist_start(const std::string &state,
                           const dem::SpecimenBuilder &builder,
                           const dem::SpecimenParameters &sp,
                           const dem::TorsionTestParameters &tp)
    {
      TwistStart t;
      const double R = builder.radius();
      dem::read_checkpoint_particles(state, t.confined, t.t_confined);
      const auto &confined = t.confined;
      t.height = builder.cap_bottom(confined);
      const double H = t.height;
      double m_soil = 0.0, d_sum = 0.0;
      for (unsigned int i = 0; i < confined.size(); ++i)
        if (confined.type[i] == builder.soil_type())
          {
            m_soil += confined.mass[i];
            d_sum += 2.0 * confined.radius[i];
            ++t.n_soil;
          }
      t.bulk_density = m_soil / (M_PI * R * R * H);
      t.d_mean = d_sum / t.n_soil;
      t.segments = dem::twist_schedule(tp, H, R, t.bulk_density, t.d_mean,
                                       sp.confining_pressure);
      for (auto &s : t.segments)
        {
          s.t_start += t.t_confined;
          s.drive_start += t.t_confined;
        }
      return t;
    }

    /** The rest until the specimen is still ('rest max time'): its end. */
    std::string rest_before_test(const dem::SpecimenBuilder &builder,
                                 const std::string &specimen,
                                 const dem::TorsionTestParameters &tp,
                                 const TwistStart &start,
                                 const std::string &out,
                                 const TorsionRunMode mode,
                                 const InputsRecord &record, std::ostream &log)
    {
      dem::RestSettings rs;
      rs.window = start.segments.front().period;
      rs.drift_limit = tp.rest_drift_tolerance * start.segments.front().theta0;
      rs.max_time = tp.rest_max_time;
      rs.strips = tp.profile_strips;
      rs.record_interval = tp.record_interval;
      rs.lagrangian_strips = tp.strip_membership == dem::StripMembership::start;
      rs.strip_outlier_cut = tp.strip_outlier_cut;
      rs.membrane_tangential_drag = tp.membrane_tangential_drag;
      rs.attach_membrane = specimen_membrane_model();
      if (rs.max_time < rs.window)
        throw InputError("'torsional test/rest max time' = " +
                         std::to_string(tp.rest_max_time) +
                         " s is shorter than one period of the first "
                         "amplitude (" +
                         std::to_string(rs.window) +
                         " s), the rest's window: allowed 0 (no rest) or "
                         "[" +
                         std::to_string(rs.window) + ", 10] s.");
      if (mode != TorsionRunMode::analyse)
        return dem::run_rest_stage(builder, specimen, rs,
                                   mode == TorsionRunMode::resume, record, log);
      const std::string state = out + "/rest.h5";
      if (!fs::exists(state))
        throw InputError("--analyse: " + state +
                         " does not exist; the rest before the test "
                         "has not finished (run without --analyse, "
                         "or --resume).");
      dem::require_same_inputs(state, record, twist_remedy);
      return state;
    }

    void log_schedule(const TwistStart &t, const unsigned int cycles,
                      const double end, std::ostream &log)
    {
      log << "cyclic twist: H = " << t.height << " m, bulk density "
          << t.bulk_density << " kg/m^3, " << t.segments.size()
          << " amplitudes, " << cycles << " cycles each, " << end - t.t_confined
          << " s simulated from t = " << t.t_confined << " s\n"
          << "  amplitude [%]  theta0 [rad]  period [s]  transit [s]  "
             "inertial number\n";
      for (const auto &s : t.segments)
        log << "  " << s.amplitude_percent << "  " << s.theta0 << "  "
            << s.period << "  " << s.transit_time << "  " << s.inertial_number
            << "\n";
    }

    /**
     * The twist, continuing the confined specimen as it was: tangential
     * springs, membrane servo, cap state and the clock (a rebuilt state
     * would lose the springs and ramp the cap load again: a shock the soil
     * takes milliseconds to forget); or its checkpoint after a kill.
     */
    void run_twist(const dem::SpecimenStage &st, const std::string &start_state,
                   const dem::SpecimenBuilder &builder,
                   const dem::TorsionTestParameters &tp, const TwistStart &t,
                   const double end, const std::string &out, const bool resume,
                   const InputsRecord &record, std::ostream &log)
    {
      dem::DemSolver solver(st.parameters, &st.initial);
      solver.set_inputs_record(record.text());
      const std::string running =
        st.parameters.output_directory + "/checkpoint.h5";
      const bool restart = resume && fs::exists(running);
      if (restart)
        {
          dem::require_same_inputs(running, record, twist_remedy);
          solver.load_checkpoint(running);
          log << "resumed from " << running << " at t = " << solver.time()
              << " s\n";
        }
      else
        solver.load_checkpoint(start_state);
      attach_specimen_membrane(builder, st.initial, solver);
      log << solver.header();
      dem::DemOutput output(solver, st.parameters.output_directory, restart);
      dem::TwistRecorder recorder(st.parameters.output_directory, t.segments,
                                  tp, t.height, builder.radius(), t.confined,
                                  restart ? solver.time() : 0.0,
                                  builder.soil_type(), t.t_confined);
      if (restart)
        recorder.set_state(solver.loaded_state("twist recorder"));
      solver.attach_state("twist recorder", [&] { return recorder.state(); });
      dem::SteppingLoop loop;
      loop.phase = "twist";
      loop.end_time = end;
      loop.checkpoint_file = running;
      loop.restart = restart;
      loop.stop = [&](const dem::DemSolver &s) {
        recorder.observe(s);
        return false;
      };
      dem::run_stepping_loop(solver, st.parameters, output, loop, log);
      solver.save_checkpoint(out + "/twist.h5");
      output.write_final(solver);
    }
  } // namespace

  CyclicTwist run_cyclic_twist(const dem::DemParameters &base,
                               const dem::SpecimenParameters &requested,
                               const dem::TorsionTestParameters &tp,
                               const std::string &parameters_text,
                               const TorsionRunMode mode, std::ostream &log)
  {
    const bool analyse_only = mode == TorsionRunMode::analyse;
    // validates, writes nothing; the FE cap's stiffness solved (once)
    const dem::SpecimenParameters sp =
      with_fe_cap(requested, dem::SpecimenBuilder(base, requested).radius(),
                  log);
    const dem::SpecimenBuilder builder(base, sp);
    const std::string out = base.output_directory;
    const std::string lab_csv =
      (fs::path(base.input_directory) / tp.lab_data).string();
    if (!fs::exists(lab_csv))
      throw InputError("'torsional test/lab data' = '" + tp.lab_data +
                       "': " + lab_csv + " does not exist.");
    // 1. the specimen; 2. the schedule from the state the test starts from
    const auto [specimen_dir, specimen] =
      ensure_specimen(base, sp, tp, parameters_text, log);
    const InputsRecord record =
      dem::twist_inputs_record(base, sp, tp,
                               tp.specimen_from.empty() ?
                                 std::string() :
                                 dem::read_checkpoint_inputs(specimen));
    TwistStart start = twist_start(specimen, builder, sp, tp);
    // 2b. the rest until the specimen is still (optional), and the
    // schedule again from the rested state
    std::string start_state = specimen, rest_csv;
    if (tp.rest_max_time > 0.0)
      {
        rest_csv = out + "/rest/rest.csv";
        start_state = rest_before_test(builder, specimen, tp, start, out, mode,
                                       record, log);
        start = twist_start(start_state, builder, sp, tp);
      }
    const auto &segments = start.segments;
    const double end =
      segments.back().t_start + tp.cycles * segments.back().period;
    log_schedule(start, tp.cycles, end, log);
    // 3. the twist
    auto st = builder.twist_stage(start.confined,
                                  dem::motion_schedule(segments), end, "twist");
    if (st.parameters.motion_groups.size() > 2) // the tethered membrane
      st.parameters.motion_groups[2].motion.tether_tangential_drag =
        tp.membrane_tangential_drag;
    if (analyse_only && !fs::exists(out + "/twist.h5"))
      throw InputError("--analyse: " + out +
                       "/twist.h5 does not exist; the "
                       "twist has not finished (run without --analyse, or "
                       "--resume).");
    if (analyse_only)
      dem::require_same_inputs(out + "/twist.h5", record, twist_remedy);
    else
      run_twist(st, start_state, builder, tp, start, end, out,
                mode == TorsionRunMode::resume, record, log);
    CyclicTwist c;
    c.specimen_directory = specimen_dir;
    c.twist_directory = st.parameters.output_directory;
    c.segments = segments;
    c.height = start.height;
    c.radius = builder.radius();
    c.bulk_density = start.bulk_density;
    c.n_soil = start.n_soil;
    c.n_particles = start.confined.size();
    c.start_time = start.t_confined;
    c.rest_csv = rest_csv;
    return c;
  }

  namespace
  {
    /**
     * The specimen's paragraph of the report with the effective-medium
     * bracket at its state (phase-3 stage.csv); writes emt.csv.
     */
    std::string specimen_summary(const CyclicTwist &c,
                                 const dem::DemParameters &base,
                                 const dem::SpecimenParameters &sp,
                                 const dem::SpecimenBuilder &builder)
    {
      const std::string &specimen_dir = c.specimen_directory;
      const double H = c.height, R = c.radius, rho = c.bulk_density;
      const unsigned int n_soil = c.n_soil;
      // the effective-medium bracket at the specimen's state (phase-3 stage.csv)
      double e_core = NAN, z_soil = NAN, p_strips = NAN;
      const std::string stage_csv = specimen_dir + "/phase3/stage.csv";
      if (std::filesystem::exists(stage_csv))
        {
          const dem::StageRecord stage = dem::read_stage_record(stage_csv);
          e_core = stage.void_ratio_core;
          z_soil = stage.coordination;
          p_strips = stage.strip_mean_stress;
        }
      const auto &soil = base.materials[builder.soil_type()];
      const double gs = soil.young_modulus / (2.0 * (1.0 + soil.poisson_ratio));
      const double phi = 1.0 / (1.0 + e_core);
      const double g_smooth =
        emt_shear_modulus(phi, z_soil, gs, soil.poisson_ratio, p_strips, false);
      const double g_rough =
        emt_shear_modulus(phi, z_soil, gs, soil.poisson_ratio, p_strips, true);
      {
        std::ofstream f(c.twist_directory + "/emt.csv");
        f << "# effective-medium small-strain G (Walton 1987) at the core solid "
             "fraction, soil coordination and strip-averaged mean stress\n"
             "phi,coordination,pressure,G_smooth,G_rough\n"
          << phi << ',' << z_soil << ',' << p_strips << ',' << g_smooth << ','
          << g_rough << '\n';
      }
      std::ostringstream summary;
      summary << "Specimen: " << n_soil << " soil spheres, " << c.n_particles
              << " spheres in all, H = " << H << " m, R = " << R
              << " m, bulk density " << rho << " kg/m^3, confining pressure "
              << sp.confining_pressure << " Pa (its preparation: "
              << "specimen_report.md). Effective-medium small-strain G at its "
                 "core solid fraction "
              << phi << ", soil coordination " << z_soil
              << " and strip-averaged mean stress " << p_strips
              << " Pa: smooth contacts " << 1e-6 * g_smooth
              << " MPa, rough (no-slip) contacts " << 1e-6 * g_rough
              << " MPa (Walton 1987; simulated packs lie between).";
      return summary.str();
    }

    /** The continuum reference run from the DEM's own G0 (none if no G0). */
    std::vector<ContinuumProfile>
    continuum_reference(const CyclicTwist &c, const dem::DemParameters &base,
                        const dem::SpecimenParameters &sp,
                        const dem::TorsionTestParameters &tp,
                        const std::vector<AmplitudeResult> &results,
                        std::ostream &log, ContinuumAlongsideInput &ci)
    {
      const double H = c.height, R = c.radius, rho = c.bulk_density;
      const auto &segments = c.segments;
      ci.radius = R;
      ci.height = H;
      ci.band_fraction = sp.band_fraction;
      ci.base_fraction = sp.base_band_fraction;
      ci.confining_pressure = sp.confining_pressure;
      ci.unit_weight = rho * std::abs(base.gravity[2]);
      ci.pressure_exponent = tp.continuum_pressure_exponent;
      ci.representative_radius = tp.representative_radius;
      ci.refinements = tp.continuum_refinements;
      std::vector<ContinuumProfile> continuum;
      if (!results.empty() && std::isfinite(results.front().modulus) &&
          results.front().modulus > 0.0)
        {
          ci.shear_modulus = results.front().modulus;
          std::vector<double> g, ratio;
          for (const auto &a : results)
            {
              g.push_back(1e-2 * a.gamma_percent);
              ratio.push_back(a.modulus / ci.shear_modulus);
            }
          ci.reference_strain = fit_reference_strain(g, ratio, 5e-4);
          for (const auto &s : segments)
            ci.theta.push_back(s.theta0);
          log << "continuum reference: G_DEM0 = " << ci.shear_modulus
              << " Pa, gamma_r = " << ci.reference_strain << std::endl;
          try
            {
              continuum = run_continuum_alongside(ci);
            }
          catch (const std::exception &e)
            {
              // the DEM's report does not depend on it: say so and go on
              log << "continuum reference failed (the report is written "
                     "without it): "
                  << e.what() << std::endl;
            }
        }
      return continuum;
    }
  } // namespace

  std::string run_torsion_test(const dem::DemParameters &base,
                               const dem::SpecimenParameters &sp,
                               const dem::TorsionTestParameters &tp,
                               const std::string &parameters_text,
                               const TorsionRunMode mode,
                               const std::string &script_directory,
                               std::ostream &log)
  {
    const std::string lab_csv =
      (std::filesystem::path(base.input_directory) / tp.lab_data).string();
    const dem::SpecimenBuilder builder(base, sp);
    const CyclicTwist c =
      run_cyclic_twist(base, sp, tp, parameters_text, mode, log);
    const auto &segments = c.segments;
    const double H = c.height, R = c.radius;

    // 4. G and D, the profiles, the lab comparison, the report
    write_lockin_profiles(c.twist_directory, segments, tp.cycles, H, R,
                          tp.representative_radius);
    const auto results =
      analyse_twist_series(c.twist_directory + "/series.csv", segments,
                           tp.cycles, tp.loop_harmonics);
    std::ostringstream summary;
    summary << specimen_summary(c, base, sp, builder);
    summary << "\n\n"
            << settle_summary(settle_check(c.twist_directory, segments,
                                           c.start_time, tp.cycles),
                              c.rest_csv);
    // 5. the continuum reference alongside, from the DEM's own G0, and the
    // profiles against it and the study
    ContinuumAlongsideInput ci;
    const std::vector<ContinuumProfile> continuum =
      continuum_reference(c, base, sp, tp, results, log, ci);
    const std::string profiles =
      write_profile_section(c.twist_directory, results, ci, continuum);
    write_twist_report(c.twist_directory, results, tp, lab_csv, summary.str(),
                       script_directory, profiles, base.n_threads);
    return c.twist_directory + "/report.md";
  }
} // namespace torshear::coupling
