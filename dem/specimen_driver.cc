#include "dem/specimen_driver.h"

#include "dem/dem_output.h"
#include "dem/dem_solver.h"
#include "dem/errors.h"
#include "dem/specimen_builder.h"
#include "dem/stepping_loop.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace torshear::dem
{
  namespace
  {
    namespace fs = std::filesystem;
    

    /** One line of stage.csv: what the report tabulates. */
    std::string stage_row(const SpecimenStage &st,
                          const DemSolver &solver,
                          const SpecimenSummary &s, const double seconds,
                          const bool at_rest)
    {
      std::ostringstream o;
      o.precision(6);
      o << st.name << ',' << solver.time() << ',' << solver.n_steps() << ','
        << seconds << ',' << (at_rest ? 1 : 0) << ',' << s.rms_speed << ','
        << solver.particles().n_local << ',' << s.n_soil << ',' << s.height
        << ',' << s.void_ratio << ',' << s.void_ratio_core << ','
        << s.coordination << ',' << s.strip_mean_stress << ','
        << s.cap_force_soil << ',' << s.cap_force_membrane << ','
        << s.membrane_force_soil << ',' << s.membrane_force_membrane << ','
        << s.lateral_pressure;
      return o.str();
    }

    const char *stage_header =
      "# stage,simulated time [s],steps [-],wall-clock of the stepping [s],"
      "at rest [-],rms speed [m/s],particles [-],soil particles [-],height "
      "H [m],void ratio pi R^2 H / V_s - 1 [-],core void ratio 0.2-0.8 H "
      "[-],soil coordination [-],strip-averaged mean stress [Pa],upward "
      "force on cap and band from the soil [N],from the membrane [N],outward "
      "force on the tethered membrane from the soil [N],from membrane "
      "spheres [N],lateral pressure of the soil on the membrane [Pa]\n"
      "stage,time,steps,wall_seconds,at_rest,rms_speed,particles,soil,height,"
      "void_ratio,void_ratio_core,coordination,strip_mean_stress,"
      "cap_force_soil,cap_force_membrane,membrane_force_soil,"
      "membrane_force_membrane,lateral_pressure\n";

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
    void write_report(const std::string &out, const SpecimenBuilder &b)
    {
      std::ostringstream r;
      r.precision(4);
      r << "# Specimen report\n\n"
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
          std::ifstream f(out + "/" + name + "/stage.csv");
          std::string line, last;
          while (std::getline(f, line))
            if (!line.empty() && line[0] != '#' && line.rfind("stage,", 0) != 0)
              last = line;
          if (last.empty())
            continue;
          std::vector<std::string> v;
          std::stringstream ss(last);
          for (std::string x; std::getline(ss, x, ',');)
            v.push_back(x);
          if (v.size() < 13)
            continue;
          wall += std::stod(v[3]);
          r << "| " << v[0] << " | " << v[1] << " | " << v[2] << " | "
            << std::stod(v[3]) << " | " << (v[4] == "1" ? "yes" : "no")
            << " | " << std::stod(v[5]) << " | " << v[6] << " | "
            << 1e3 * std::stod(v[8]) << " | " << std::stod(v[9]) << " | "
            << std::stod(v[10]) << " | " << std::stod(v[11]) << " | "
            << 1e-3 * std::stod(v[12]) << " | "
            << (v.size() > 17 && v[0] == "phase3"
                  ? std::to_string(1e-3 * std::stod(v[17])).substr(0, 6)
                  : std::string("-"))
            << " |\n";
        }
      r << "\nStepping wall-clock of the stages present: " << wall
        << " s.\n\n## Strips at the end of each stage\n";
      for (const auto &name : SpecimenBuilder::stage_names())
        {
          std::ifstream f(out + "/" + name + "/strips.csv");
          if (!f)
            continue;
          r << "\n### " << name << "\n\n| z [mm] | p [kPa] | sigma_xx [kPa] | "
               "sigma_zz [kPa] | e | particles |\n|---|---|---|---|---|---|\n";
          std::string line;
          while (std::getline(f, line))
            {
              if (line.empty() || line[0] == '#' || line.rfind("strip,", 0) == 0)
                continue;
              std::vector<std::string> v;
              std::stringstream ss(line);
              for (std::string x; std::getline(ss, x, ',');)
                v.push_back(x);
              r << "| " << 1e3 * std::stod(v[1]) << " | "
                << 1e-3 * std::stod(v[2]) << " | " << 1e-3 * std::stod(v[3])
                << " | " << 1e-3 * std::stod(v[4]) << " | " << std::stod(v[5])
                << " | " << v[6] << " |\n";
            }
        }
      write_text(out + "/specimen_report.md", r.str());
    }

  } // namespace

  std::string specimen_checkpoint(const DemParameters &base)
  {
    return base.output_directory + "/" +
           SpecimenBuilder::stage_names().back() + ".h5";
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
    const auto &names = SpecimenBuilder::stage_names();
    const std::string out = base.output_directory;
    auto end_file = [&](unsigned int k) { return out + "/" + names[k] + ".h5"; };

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
            log << "specimen complete: " << end_file(start - 1) << "\n";
            write_report(out, builder);
            return results;
          }
        restart_running =
          fs::exists(out + "/" + names[start] + "/checkpoint.h5");
      }
    ParticleArrays previous;
    if (start > 0)
      {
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
      used << o.parameters_text;
    }

    for (unsigned int k = start; k < SpecimenBuilder::n_stages; ++k)
      {
        const SpecimenStage st = builder.stage(k, previous);
        DemSolver solver(st.parameters, k == 0 ? nullptr : &st.initial);
        const bool restart = k == start && restart_running;
        const std::string running = st.parameters.output_directory +
                                    "/checkpoint.h5";
        if (restart)
          solver.load_checkpoint(running);
        log << "== " << st.title << " (" << st.name << "): "
                  << solver.particles().n_local << " particles, at most "
                  << st.timing.max_time << " s ==\n"
                  << solver.header();
        if (restart)
          log << "resumed from " << running << " at t = "
                    << solver.time() << " s\n";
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
          at_rest = rms_speed(s) < sp.rest_speed &&
                    rigid_body_imbalance(s) < 0.02 &&
                    membrane_servo_error(s) < sp.membrane_servo_tolerance;
          return at_rest;
        };
        const double seconds =
          run_stepping_loop(solver, st.parameters, output, loop, log);
        solver.save_checkpoint(end_file(k));
        output.write_final(solver);
        const auto summary = summarize_specimen(solver, builder);
        write_text(st.parameters.output_directory + "/strips.csv",
                   strips_csv(summary.strips));
        write_text(st.parameters.output_directory + "/stage.csv",
                   std::string(stage_header) +
                     stage_row(st, solver, summary, seconds, at_rest) + "\n");
        log << "[" << st.name << "] " << (at_rest ? "at rest" : "NOT at rest")
                  << " (rms speed " << summary.rms_speed << " m/s) at t = "
                  << solver.time() << " s; H = " << summary.height
                  << " m, e = " << summary.void_ratio
                  << ", e core = " << summary.void_ratio_core
                  << ", strip-averaged p = " << summary.strip_mean_stress
                  << " Pa; cap carried by soil " << summary.cap_force_soil
                  << " N, by membrane " << summary.cap_force_membrane
                  << " N (load " << builder.axial_load()
                  << " N); lateral pressure on the membrane "
                  << summary.lateral_pressure << " Pa (membrane-membrane "
                  << summary.membrane_force_membrane << " N); checkpoint "
                  << end_file(k) << std::endl;
        write_report(out, builder);
        results.push_back({st.name, solver.time(), solver.n_steps(), seconds,
                           at_rest, summary});
        previous = solver.particles();
      }
    return results;
  }
} // namespace torshear::dem
