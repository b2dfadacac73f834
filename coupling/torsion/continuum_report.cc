#include "coupling/torsion/continuum_report.h"

#include "common/version.h"
#include "coupling/analysis/hysteresis_loops.h"
#include "fem/torsion_solver.h"

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace torshear::coupling
{
  namespace
  {
    /**
     * At an amplitude's first peak: the height profile (its mid-height
     * strain is returned), the radial profiles and the VTU output.
     */
    double write_peak_profiles(const fem::TorsionSolver &solver,
                               const fem::FemParameters &p,
                               const std::string &dir, const std::size_t a,
                               std::ostream *out,
                               std::vector<std::pair<double, std::string>> &pvd)
    {
      const auto h = solver.height_profile(40);
      const double gamma_peak_local = h.gamma[20];
      if (out != nullptr)
        {
          std::ofstream f(dir + "/height_profile_" + std::to_string(a + 1) +
                          ".csv");
          f.precision(10);
          f << "# twist and shear strain at r = r_rep, amplitude " << a + 1
            << " at its first peak; m, rad, -\nz,twist,gamma\n";
          for (std::size_t q = 0; q < h.z.size(); ++q)
            f << h.z[q] << ',' << h.twist[q] << ',' << h.gamma[q] << '\n';
        }
      for (std::size_t zk = 0; zk < p.profile_heights.size(); ++zk)
        {
          const auto rp =
            solver.radial_profile(p.profile_heights[zk] * p.height, 100);
          if (out == nullptr)
            continue;
          std::ofstream f(dir + "/radial_profile_" + std::to_string(a + 1) +
                          "_z" + std::to_string(zk + 1) + ".csv");
          f.precision(10);
          f << "# tau_theta_z and cumulative torque at z/H = "
            << p.profile_heights[zk] << "; m, Pa, N m\nr,tau,torque\n";
          for (std::size_t q = 0; q < rp.r.size(); ++q)
            f << rp.r[q] << ',' << rp.tau[q] << ',' << rp.cumulative_torque[q]
              << '\n';
        }
      if (p.write_vtu)
        {
          const std::string name =
            solver.write_vtu(dir, static_cast<unsigned int>(a + 1));
          pvd.emplace_back(double(a + 1), name);
        }
      return gamma_peak_local;
    }
    // loops.csv and summary.csv with their headers
    void open_tables(const fem::FemParameters &p, const std::string &dir,
                     std::ofstream &loops, std::ofstream &summary)
    {
      loops.open(dir + "/loops.csv");
      loops << "# amplitude index, step time [-], twist [rad], torque [N m],"
               " gamma at r_rep [-], tau = r_rep T / J [Pa]\n"
               "amplitude,time,twist,torque,gamma,tau\n";
      loops.precision(12);
      summary.open(dir + "/summary.csv");
      summary << "# per amplitude: lab-way gamma, G, D from the loops "
                 "(gamma = theta r/H, tau = r T/J, r = "
              << p.representative_radius
              << " R); local: the law at r_rep, mid-height, with the local "
                 "strain; ratio = lab / local\n"
                 "amplitude,gamma_lab,G_lab_Pa,D_lab,gamma_local,G_local_Pa,"
                 "D_local,G_ratio,D_ratio\n";
      summary.precision(10);
    }

    // the ParaView index, the tables closed, the figures
    void finish_outputs(const std::string &dir,
                        const std::vector<std::pair<double, std::string>> &pvd,
                        std::ofstream &loops, std::ofstream &summary,
                        const std::string &script_directory, std::ostream &out)
    {
      namespace fs = std::filesystem;
      std::ofstream f(dir + "/continuum.pvd");
      dealii::DataOutBase::write_pvd_record(f, pvd);
      loops.close();
      summary.close();
      const std::string python =
        fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
      const std::string command = python + " \"" + script_directory +
                                  "/plot_continuum.py\" \"" + dir + "\"";
      if (std::system(command.c_str()) != 0)
        out << "warning: plotting failed: " << command << '\n';
      out << "output written to " << dir
          << "/ (summary.csv, loops.csv, height_profile_*.csv, "
             "radial_profile_*.csv, continuum.pvd, *.png)"
          << std::endl;
    }
    // progress with an ETA, once per cycle
    void log_progress(const std::chrono::steady_clock::time_point start,
                      const std::size_t done, const std::size_t total_steps,
                      const std::size_t a, const std::size_t n_amplitudes,
                      const unsigned int k, const unsigned int n,
                      std::ostream &out)
    {
      const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
      const double fraction = double(done + 1) / total_steps;
      out << "[continuum] amplitude " << a + 1 << "/" << n_amplitudes
          << ", step " << k << "/" << n << ", " << 100.0 * fraction
          << " %, ETA " << elapsed * (1.0 - fraction) / fraction << " s"
          << std::endl;
    }

    // one row of summary.csv: G and D the lab way beside the local law
    void write_summary_row(const fem::TorsionSolver &solver,
                           const fem::FemParameters &p,
                           const LoopSeries &series,
                           const double gamma_peak_local, const std::size_t a,
                           std::ofstream &summary)
    {
      const auto cycles = analyse_loops(series);
      const auto m = average_cycles(cycles, 1, 2); // as the study
      // local law at r_rep, mid-height, at the local strain amplitude
      const double g0 = solver.g0_at(0.5 * p.height);
      const double gl = std::abs(gamma_peak_local);
      const double g_local =
        solver.law().backbone(g0, gl) / std::max(gl, 1e-300);
      const double d_local = p.law == fem::ShearStressLaw::Kind::elastic ?
                               0.0 :
                               solver.law().masing_damping(g0, gl);
      summary << a + 1 << ',' << m.gamma_amplitude << ',' << m.secant_modulus
              << ',' << m.damping_ratio << ',' << gl << ',' << g_local << ','
              << d_local << ',' << m.secant_modulus / g_local << ','
              << (d_local > 0 ? m.damping_ratio / d_local : 0.0) << '\n';
    }
  } // namespace

  void run_continuum(const fem::FemParameters &p,
                     const dealii::ParameterHandler &prm,
                     const std::string &script_directory, std::ostream *out)
  {
    fem::TorsionSolver solver(p, MPI_COMM_WORLD); // validates, writes nothing
    namespace fs = std::filesystem;
    const std::string dir = p.output_directory;
    if (out != nullptr)
      {
        fs::create_directories(dir);
        std::ofstream used(dir + "/parameters_used.prm");
        used << "# "
             << provenance(1, dealii::Utilities::MPI::n_mpi_processes(
                                MPI_COMM_WORLD))
             << "\n";
        prm.print_parameters(used, dealii::ParameterHandler::PRM);
        *out << "torshear continuum: " << solver.n_dofs() << " dofs, law "
             << keyword_of(fem::ShearStressLaw::keywords, p.law) << ", "
             << p.amplitudes.size() << " amplitudes\n";
      }
    MPI_Barrier(MPI_COMM_WORLD);

    const double r_rep = p.representative_radius * p.radius;
    const double j = p.polar_moment();
    const bool torque_control = p.control == fem::TorsionControl::torque;
    std::ofstream loops, summary;
    if (out != nullptr)
      open_tables(p, dir, loops, summary);
    std::vector<std::pair<double, std::string>> pvd;
    const unsigned int steps = p.steps_per_cycle;
    const auto start = std::chrono::steady_clock::now();
    // cycles > 0: a lead-in cycle (virgin loading, not analysed), the
    // analysed cycles, and a quarter so the last up-crossing is detected
    const unsigned int n_per_amplitude =
      p.cycles == 0 ? steps : (p.cycles + 1) * steps + steps / 4;
    const std::size_t total_steps = p.amplitudes.size() * n_per_amplitude;
    std::size_t done = 0;
    for (std::size_t a = 0; a < p.amplitudes.size(); ++a)
      {
        const double amp = p.amplitudes[a];
        LoopSeries series;
        series.source = "amplitude " + std::to_string(a + 1);
        const unsigned int n = n_per_amplitude;
        double gamma_peak_local = 0.0;
        for (unsigned int k = 1; k <= n; ++k, ++done)
          {
            const double t = double(k) / steps;
            const double load =
              p.cycles == 0 ? amp * t : amp * std::sin(2.0 * M_PI * t);
            if (torque_control)
              solver.solve_torque(load, k);
            else
              solver.solve_twist(load, k);
            const double torque = solver.torque();
            const double gamma = r_rep * solver.twist() / p.height;
            const double tau = r_rep * torque / j;
            series.time.push_back(t);
            series.gamma.push_back(gamma);
            series.tau.push_back(tau);
            if (out != nullptr)
              loops << a + 1 << ',' << t << ',' << solver.twist() << ','
                    << torque << ',' << gamma << ',' << tau << '\n';
            const bool peak =
              (p.cycles == 0 && k == n) || (p.cycles > 0 && k == steps / 4);
            if (peak)
              gamma_peak_local =
                write_peak_profiles(solver, p, dir, a, out, pvd);
            if (out != nullptr && (k % steps == 0 || k == n) &&
                (p.cycles == 0 || k == n))
              log_progress(start, done, total_steps, a, p.amplitudes.size(), k,
                           n, *out);
          }
        if (p.cycles >= 1 && out != nullptr)
          write_summary_row(solver, p, series, gamma_peak_local, a, summary);
      }
    if (out != nullptr)
      finish_outputs(dir, pvd, loops, summary, script_directory, *out);
  }
} // namespace torshear::coupling
