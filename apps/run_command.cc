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
    dem::DemParameters::declare(prm);
    dem::SpecimenParameters::declare(prm);
    dem::TorsionTestParameters::declare(prm);
    dem::read_parameter_file(args[0], prm);
    dem::DemParameters base;
    base.parse(prm);
    base.input_directory = directory_of(args[0]);
    base.validate();
    dem::SpecimenParameters sp;
    sp.parse(prm);
    dem::TorsionTestParameters tp;
    tp.parse(prm);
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
      st.parameters.output_directory + "/series.csv", segments, tp.cycles);
    std::ostringstream summary;
    summary << "Specimen: " << n_soil << " soil spheres, " << confined.size()
            << " spheres in all, H = " << H << " m, R = " << R
            << " m, bulk density " << rho << " kg/m^3, confining pressure "
            << sp.confining_pressure << " Pa (its preparation: "
            << "specimen_report.md).";
    coupling::write_twist_report(st.parameters.output_directory, results,
                                 segments, tp, lab_csv, summary.str(),
                                 TORSHEAR_SCRIPT_DIR);
    std::cout << "report: " << st.parameters.output_directory << "/report.md"
              << std::endl;
    return 0;
  }
} // namespace torshear::apps
