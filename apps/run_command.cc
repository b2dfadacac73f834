// torshear run CASE.prm [--resume]: the cyclic torsional shear test end to
// end: the specimen (built once, then taken from its phase-3 checkpoint),
// the cyclic twist of the cap and glued band, G and D per amplitude against
// the lab, profiles along the height, a report with figures.
#include "apps/commands.h"
#include "coupling/torsion_results.h"
#include "dem/dem_output.h"
#include "dem/dem_parameters.h"
#include "dem/dem_solver.h"
#include "dem/errors.h"
#include "dem/specimen_builder.h"
#include "dem/specimen_driver.h"
#include "dem/specimen_parameters.h"
#include "dem/stepping_loop.h"
#include "dem/torsion_test.h"
#include "dem/torsion_test_parameters.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace torshear::apps
{
  int run_command(const std::vector<std::string> &args)
  {
    namespace fs = std::filesystem;
    const std::string usage = "usage: torshear run CASE.prm [--resume]";
    if (args.empty() || args.size() > 2 ||
        (args.size() == 2 && args[1] != "--resume"))
      throw InputError(usage);
    const bool resume = args.size() == 2;
    dealii::ParameterHandler prm;
    dem::SpecimenParameters sp;
    dem::TorsionTestParameters tp;
    const dem::DemParameters base = load_specimen_case(args[0], prm, sp, tp);
    const dem::SpecimenBuilder builder(base, sp); // validates, writes nothing
    const std::string out = base.output_directory;
    const std::string lab_csv =
      (fs::path(base.input_directory) / tp.lab_data).string();
    if (!fs::exists(lab_csv))
      throw InputError("'torsional test/lab data' = '" + tp.lab_data +
                       "': " + lab_csv + " does not exist.");

    // 1. the specimen, built once (a finished build is reused)
    const std::string specimen = dem::specimen_checkpoint(base);
    if (!fs::exists(specimen))
      {
        std::ostringstream text;
        prm.print_parameters(text, dealii::ParameterHandler::PRM);
        dem::SpecimenRunOptions o;
        o.resume = true;
        o.parameters_text = text.str();
        dem::run_specimen(base, sp, o, std::cout);
      }
    else
      std::cout << "specimen: " << specimen << " (built before; delete it "
                << "to rebuild)\n";
    dem::ParticleArrays confined;
    double t_confined = 0.0;
    dem::read_checkpoint_particles(specimen, confined, t_confined);
    const auto states = dem::read_checkpoint_motion_states(specimen);

    // 2. the schedule from the specimen's geometry
    const double H = builder.cap_bottom(confined), R = builder.radius();
    double m_soil = 0.0, d_sum = 0.0;
    unsigned int n_soil = 0;
    for (unsigned int i = 0; i < confined.size(); ++i)
      if (confined.type[i] == builder.soil_type())
        {
          m_soil += confined.mass[i];
          d_sum += 2.0 * confined.radius[i];
          ++n_soil;
        }
    const double rho = m_soil / (M_PI * R * R * H);
    const auto segments = dem::twist_schedule(
      tp, H, R, rho, d_sum / n_soil, sp.confining_pressure);
    const double end =
      segments.back().t_start + tp.cycles * segments.back().period;
    std::cout << "cyclic twist: H = " << H << " m, bulk density " << rho
              << " kg/m^3, " << segments.size() << " amplitudes, "
              << tp.cycles << " cycles each, " << end << " s simulated\n"
              << "  amplitude [%]  theta0 [rad]  period [s]  transit [s]  "
                 "inertial number\n";
    for (const auto &s : segments)
      std::cout << "  " << s.amplitude_percent << "  " << s.theta0 << "  "
                << s.period << "  " << s.transit_time << "  "
                << s.inertial_number << "\n";

    // 3. the twist
    auto st = builder.twist_stage(confined, dem::motion_schedule(segments),
                                  end, "twist");
    if (states.size() >= 3 && states[2].size() >= 10)
      st.parameters.motion_groups[2].motion.servo_scale = states[2][8];
    dem::DemSolver solver(st.parameters, &st.initial);
    const std::string running = st.parameters.output_directory +
                                "/checkpoint.h5";
    const bool restart = resume && fs::exists(running);
    if (restart)
      {
        solver.load_checkpoint(running);
        std::cout << "resumed from " << running << " at t = " << solver.time()
                  << " s\n";
      }
    std::cout << solver.header();
    dem::DemOutput output(solver, st.parameters.output_directory, restart);
    dem::TwistRecorder recorder(st.parameters.output_directory, segments, tp, H,
                                R, confined, restart ? solver.time() : 0.0,
                                builder.soil_type());
    dem::SteppingLoop loop;
    loop.phase = "twist";
    loop.end_time = end;
    loop.checkpoint_file = running;
    loop.restart = restart;
    loop.stop = [&](const dem::DemSolver &s) {
      recorder.observe(s);
      return false;
    };
    dem::run_stepping_loop(solver, st.parameters, output, loop, std::cout);
    solver.save_checkpoint(out + "/twist.h5");
    output.write_final(solver);

    // 4. G and D, the lab comparison, the report
    const auto results = coupling::analyse_twist_series(
      st.parameters.output_directory + "/series.csv", segments, tp.cycles,
      tp.loop_harmonics);
    // the effective-medium bracket at the specimen's state (phase-3 stage.csv)
    double e_core = NAN, z_soil = NAN, p_strips = NAN;
    {
      std::ifstream f(out + "/phase3/stage.csv");
      std::string line, last;
      while (std::getline(f, line))
        if (line.rfind("phase3,", 0) == 0)
          last = line;
      std::vector<double> v;
      std::stringstream ss(last);
      for (std::string x; std::getline(ss, x, ',');)
        v.push_back(x == "phase3" ? 0.0 : std::stod(x));
      if (v.size() >= 13)
        {
          e_core = v[10];
          z_soil = v[11];
          p_strips = v[12];
        }
    }
    const auto &soil = base.materials[builder.soil_type()];
    const double gs = soil.young_modulus / (2.0 * (1.0 + soil.poisson_ratio));
    const double phi = 1.0 / (1.0 + e_core);
    const double g_smooth = coupling::emt_shear_modulus(
      phi, z_soil, gs, soil.poisson_ratio, p_strips, false);
    const double g_rough = coupling::emt_shear_modulus(
      phi, z_soil, gs, soil.poisson_ratio, p_strips, true);
    {
      std::ofstream f(st.parameters.output_directory + "/emt.csv");
      f << "# effective-medium small-strain G (Walton 1987) at the core solid "
           "fraction, soil coordination and strip-averaged mean stress\n"
           "phi,coordination,pressure,G_smooth,G_rough\n"
        << phi << ',' << z_soil << ',' << p_strips << ',' << g_smooth << ','
        << g_rough << '\n';
    }
    std::ostringstream summary;
    summary << "Specimen: " << n_soil << " soil spheres, " << confined.size()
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
    coupling::write_twist_report(st.parameters.output_directory, results, tp,
                                 lab_csv, summary.str(),
                                 TORSHEAR_SCRIPT_DIR);
    std::cout << "report: " << st.parameters.output_directory << "/report.md"
              << std::endl;
    return 0;
  }
} // namespace torshear::apps
