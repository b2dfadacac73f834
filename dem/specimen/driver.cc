#include "dem/specimen/driver.h"

#include "common/csv_table.h"
#include "common/errors.h"
#include "common/version.h"
#include "dem/dem_output.h"
#include "dem/dem_solver.h"
#include "dem/specimen/builder.h"
#include "dem/specimen/cached_inputs.h"
#include "dem/specimen/stage_record.h"
#include "dem/stepping_loop.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace torshear::dem
{
  namespace
  {
    const std::string resume_remedy =
      "Build the specimen again from the start (torshear specimen without "
      "--resume and --from-phase, or torshear run --rebuild), or change the "
      "entries back.";
  } // namespace

  namespace
  {
    namespace fs = std::filesystem;


    /** The record of a stage that ended now: what the report tabulates. */
    StageRecord stage_record(const SpecimenStage &st, const DemSolver &solver,
                             const SpecimenSummary &s, const double seconds,
                             const bool at_rest)
    {
      StageRecord r;
      r.stage = st.name;
      r.time = solver.time();
      r.steps = solver.n_steps();
      r.wall_seconds = seconds;
      r.at_rest = at_rest;
      r.rms_speed = s.rms_speed;
      r.particles = solver.particles().n_local;
      r.soil = s.n_soil;
      r.height = s.height;
      r.void_ratio = s.void_ratio;
      r.void_ratio_core = s.void_ratio_core;
      r.coordination = s.coordination;
      r.strip_mean_stress = s.strip_mean_stress;
      r.cap_force_soil = s.cap_force_soil;
      r.cap_force_membrane = s.cap_force_membrane;
      r.membrane_force_soil = s.membrane_force_soil;
      r.membrane_force_membrane = s.membrane_force_membrane;
      r.lateral_pressure = s.lateral_pressure;
      return r;
    }

    void write_text(const std::string &file, const std::string &text)
    {
      const std::string tmp = file + ".tmp";
      {
        std::ofstream f(tmp);
        f << text;
      }
      fs::rename(tmp, file);
    }

    /** specimen_report.md from the stage.csv and strips.csv of each stage. */
    void write_report(const std::string &out, const SpecimenBuilder &b,
                      const unsigned int threads)
    {
      std::ostringstream r;
      r.precision(4);
      r << "# Specimen report\n\n"
        << "Made by " << provenance(threads)
        << " (the numbers do not depend on the threads).\n\n"
        << "Confining pressure " << b.specimen().confining_pressure
        << " Pa, mould radius R = " << b.radius()
        << " m. H is the height of the cap's lower face (phase 1: the top "
           "of the highest bead); the void ratio is pi R^2 H / V_s - 1, the "
           "core value counts the centres in 0.2-0.8 H. The strips are the "
           "study's: a slice 6 mm thick through the axis, 10 strips over H, "
           "Love-Weber stress of the soil particles with the porosity "
           "correction (docs/theory/specimen.md).\n\n"
        << "| stage | simulated [s] | steps | wall [s] | at rest | rms speed "
           "[m/s] | particles | H [mm] | e | e core | coordination | strip "
           "mean p [kPa] | lateral p on the membrane [kPa] |\n"
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
      double wall = 0.0;
      for (const auto &name : SpecimenBuilder::stage_names())
        {
          const std::string file = out + "/" + name + "/stage.csv";
          if (!fs::exists(file))
            continue;
          const StageRecord v = read_stage_record(file);
          std::ostringstream as_written; // the record's own digits
          as_written.precision(6);
          as_written << v.time;
          wall += v.wall_seconds;
          r << "| " << v.stage << " | " << as_written.str() << " | " << v.steps
            << " | " << v.wall_seconds << " | " << (v.at_rest ? "yes" : "no")
            << " | " << v.rms_speed << " | " << v.particles << " | "
            << 1e3 * v.height << " | " << v.void_ratio << " | "
            << v.void_ratio_core << " | " << v.coordination << " | "
            << 1e-3 * v.strip_mean_stress << " | "
            << (v.stage == "phase3" && !std::isnan(v.lateral_pressure) ?
                  std::to_string(1e-3 * v.lateral_pressure).substr(0, 6) :
                  std::string("-"))
            << " |\n";
        }
      r << "\nStepping wall-clock of the stages present: " << wall
        << " s.\n\n## Strips at the end of each stage\n";
      for (const auto &name : SpecimenBuilder::stage_names())
        {
          const std::string file = out + "/" + name + "/strips.csv";
          if (!fs::exists(file))
            continue;
          const CsvTable strips = CsvTable::read(file);
          r << "\n### " << name
            << "\n\n| z [mm] | p [kPa] | sigma_xx [kPa] | "
               "sigma_zz [kPa] | e | particles |\n|---|---|---|---|---|---|\n";
          for (std::size_t k = 0; k < strips.n_rows(); ++k)
            r << "| " << 1e3 * strips.number(k, "z_mid") << " | "
              << 1e-3 * strips.number(k, "mean_stress") << " | "
              << 1e-3 * strips.number(k, "sigma_xx") << " | "
              << 1e-3 * strips.number(k, "sigma_zz") << " | "
              << strips.number(k, "void_ratio") << " | "
              << strips.text(k, "particles") << " |\n";
        }
      write_text(out + "/specimen_report.md", r.str());
    }

    /** The rest test of a preparation stage (docs/theory/specimen.md). */
    bool is_at_rest(const DemSolver &s, const SpecimenParameters &sp,
                    const double radius)
    {
      const double escape = escape_radius_factor * radius;
      return rms_speed(s, escape) < sp.rest_speed &&
             rigid_body_imbalance(s) < 0.02 &&
             membrane_servo_error(s) < sp.membrane_servo_tolerance &&
             escaped_grains(s, escape).fraction() <= max_escaped_fraction;
    }

    /** Why a stage that ended at its max time is not at rest, with the
     * numbers of each rest criterion and the remedies. */
    std::string not_at_rest_message(const SpecimenStage &st,
                                    const DemSolver &solver,
                                    const SpecimenParameters &sp,
                                    const double radius,
                                    const std::string &kept)
    {
      const double escape = escape_radius_factor * radius;
      const auto lost = escaped_grains(solver, escape);
      std::ostringstream m;
      m.precision(4);
      m << "the specimen's " << st.name << " (" << st.title
        << ") ended at its max time t = " << solver.time()
        << " s without coming to rest: rms speed " << rms_speed(solver, escape)
        << " m/s (at rest below 'specimen/rest speed' = " << sp.rest_speed
        << " m/s), cap load imbalance " << rigid_body_imbalance(solver)
        << " (below 0.02), membrane servo error "
        << membrane_servo_error(solver) << " (below 'specimen/phase 3/"
        << "membrane servo tolerance' = " << sp.membrane_servo_tolerance
        << "), grains escaped through the membrane " << lost.count << " of "
        << lost.of << " (at most " << 100.0 * max_escaped_fraction
        << " %). A specimen still moving is not the soil's response: it was "
           "not taken as built. Its end state is kept in "
        << kept
        << " for inspection. Give the stage more time (its 'max time'), or "
           "pass --accept-not-at-rest to build on it anyway.";
      return m.str();
    }

    /**
     * One preparation stage from the previous one's end state (`previous`,
     * replaced by this stage's): stepped until at rest or its max time, its
     * end checkpoint, strips.csv and stage.csv written.
     */
    SpecimenStageResult
    run_stage(const SpecimenBuilder &builder, const SpecimenParameters &sp,
              const unsigned int k, const bool restart,
              const std::string &end_file, const InputsRecord &record,
              const bool accept_not_at_rest, const AttachMembrane &attach,
              ParticleArrays &previous, std::ostream &log)
    {
      const SpecimenStage st = builder.stage(k, previous);
      DemSolver solver(st.parameters, k == 0 ? nullptr : &st.initial);
      solver.set_inputs_record(record.text());
      const std::string running =
        st.parameters.output_directory + "/checkpoint.h5";
      if (restart)
        {
          require_same_inputs(running, record, resume_remedy);
          solver.load_checkpoint(running);
        }
      if (SpecimenBuilder::phase_of(k) == 3 && attach)
        attach(builder, st.initial, solver);
      log << "== " << st.title << " (" << st.name
          << "): " << solver.particles().n_local << " particles, at most "
          << st.timing.max_time << " s ==\n"
          << solver.header();
      if (restart)
        log << "resumed from " << running << " at t = " << solver.time()
            << " s\n";
      DemOutput output(solver, st.parameters.output_directory, restart);

      // the rest test at multiples of the check interval after min time
      const double dt_check = sp.rest_check_interval;
      double next_check =
        (std::floor(std::max(solver.time(), st.timing.min_time) / dt_check *
                    (1.0 + 1e-12)) +
         1.0) *
        dt_check;
      bool at_rest = false;
      SteppingLoop loop;
      loop.phase = st.name;
      loop.end_time = st.timing.max_time;
      loop.checkpoint_file = running;
      loop.restart = restart;
      loop.stop = [&](const DemSolver &s) {
        if (s.time() < next_check * (1.0 - 1e-12))
          return false;
        next_check += dt_check;
        at_rest = is_at_rest(s, sp, builder.radius());
        return at_rest;
      };
      const double seconds =
        run_stepping_loop(solver, st.parameters, output, loop, log);
      // the state at the max time is checked too (a stage resumed at its
      // end takes no step, so the loop's check never ran)
      if (!at_rest && solver.time() >= st.timing.min_time * (1.0 - 1e-12))
        at_rest = is_at_rest(solver, sp, builder.radius());
      const bool taken = at_rest || accept_not_at_rest;
      const std::string kept =
        taken ? end_file :
                end_file.substr(0, end_file.size() - 3) + "_not_at_rest.h5";
      solver.save_checkpoint(kept);
      output.write_final(solver);
      const auto summary = summarize_specimen(solver, builder);
      write_text(st.parameters.output_directory + "/strips.csv",
                 strips_csv(summary.strips));
      write_text(st.parameters.output_directory + "/stage.csv",
                 stage_record_csv(
                   stage_record(st, solver, summary, seconds, at_rest)));
      const auto lost =
        escaped_grains(solver, escape_radius_factor * builder.radius());
      if (lost.count > 0)
        log << "[" << st.name << "] " << lost.count << " of " << lost.of
            << " free grains escaped the specimen through the membrane "
               "(centre beyond "
            << escape_radius_factor << " R; the first: id " << lost.first_id
            << "): left out of the rest test; more than "
            << 100.0 * max_escaped_fraction << " % fails the build"
            << std::endl;
      log << "[" << st.name << "] " << (at_rest ? "at rest" : "NOT at rest")
          << " (rms speed " << summary.rms_speed
          << " m/s) at t = " << solver.time() << " s; H = " << summary.height
          << " m, e = " << summary.void_ratio
          << ", e core = " << summary.void_ratio_core
          << ", strip-averaged p = " << summary.strip_mean_stress
          << " Pa; cap carried by soil " << summary.cap_force_soil
          << " N, by membrane " << summary.cap_force_membrane << " N (load "
          << builder.axial_load() << " N); lateral pressure on the membrane "
          << summary.lateral_pressure << " Pa (membrane-membrane "
          << summary.membrane_force_membrane << " N); checkpoint " << kept
          << (at_rest || !taken ? "" : " (accepted: --accept-not-at-rest)")
          << std::endl;
      for (const auto &body : solver.coupled_bodies())
        if (const auto line = body->summary(); !line.empty())
          log << "[" << st.name << "] " << line << std::endl;
      if (!taken)
        throw PhysicsError(
          not_at_rest_message(st, solver, sp, builder.radius(), kept));
      previous = solver.particles();
      return {st.name, solver.time(), solver.n_steps(),
              seconds, at_rest,       summary};
    }
  } // namespace

  std::string specimen_checkpoint(const DemParameters &base)
  {
    return base.output_directory + "/" + SpecimenBuilder::stage_names().back() +
           ".h5";
  }

  std::vector<SpecimenStageResult> run_specimen(const DemParameters &base,
                                                const SpecimenParameters &sp,
                                                const SpecimenRunOptions &o,
                                                std::ostream &log)
  {
    const unsigned int from_phase = o.from_phase;
    const bool resume = o.resume;
    std::vector<SpecimenStageResult> results;
    const SpecimenBuilder builder(base, sp); // validates, writes nothing
    require_membrane_model(builder, o.attach_membrane);
    const auto &names = SpecimenBuilder::stage_names();
    const std::string out = base.output_directory;
    auto end_file = [&](unsigned int k) {
      return out + "/" + names[k] + ".h5";
    };
    const auto record = [&](const unsigned int stage) {
      return specimen_inputs_record(base, sp, SpecimenBuilder::phase_of(stage));
    };

    unsigned int start = SpecimenBuilder::first_stage_of(from_phase);
    bool restart_running = false;
    if (resume)
      {
        // after the last stage that has its end checkpoint (an earlier
        // stage may have been run elsewhere: --from-phase)
        start = 0;
        for (unsigned int k = 0; k < SpecimenBuilder::n_stages; ++k)
          if (fs::exists(end_file(k)))
            start = k + 1;
        if (start == SpecimenBuilder::n_stages)
          {
            require_same_inputs(end_file(start - 1), record(start - 1),
                                resume_remedy);
            log << "specimen complete: " << end_file(start - 1) << "\n";
            write_report(out, builder, base.n_threads);
            return results;
          }
        restart_running =
          fs::exists(out + "/" + names[start] + "/checkpoint.h5");
      }
    ParticleArrays previous;
    if (start > 0)
      {
        // the end state taken over was made from the same inputs
        require_same_inputs(end_file(start - 1), record(start - 1),
                            resume_remedy);
        double t = 0.0;
        read_checkpoint_particles(end_file(start - 1), previous, t);
      }
    // a fresh start of a stage invalidates the end states after it
    if (!restart_running)
      for (unsigned int k = start; k < SpecimenBuilder::n_stages; ++k)
        fs::remove(end_file(k));
    fs::create_directories(out);
    {
      std::ofstream used(out + "/parameters_used.prm");
      used << "# " << provenance(base.n_threads) << "\n" << o.parameters_text;
    }

    for (unsigned int k = start; k < SpecimenBuilder::n_stages; ++k)
      {
        const bool restart = k == start && restart_running;
        try
          {
            results.push_back(run_stage(builder, sp, k, restart, end_file(k),
                                        record(k), o.accept_not_at_rest,
                                        o.attach_membrane, previous, log));
          }
        catch (const PhysicsError &)
          {
            write_report(out, builder, base.n_threads); // up to the failure
            throw;
          }
        write_report(out, builder, base.n_threads);
      }
    return results;
  }
} // namespace torshear::dem
